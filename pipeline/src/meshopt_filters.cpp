// The EXT_meshopt_compression filters, written from the specification's Appendix B (see the header).
// Each decoder below follows the specification's pseudocode step by step, in the same order of
// operations, so that the only roundings are those of single-precision + - * / sqrt.
#include "meshopt_filters.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lodkit {
namespace {

// glTF buffers are little-endian (glTF 2.0, section 3.6.2.1); reading byte by byte keeps the decoders
// independent of the host's byte order.
int32_t loadInt16(const uint8_t* bytes) {
  int32_t value = int32_t(bytes[0]) | (int32_t(bytes[1]) << 8);
  return value >= 0x8000 ? value - 0x10000 : value;
}

void storeInt16(uint8_t* bytes, int32_t value) {
  uint32_t bits = uint32_t(value) & 0xFFFFu;
  bytes[0] = uint8_t(bits);
  bytes[1] = uint8_t(bits >> 8);
}

int32_t loadInt8(const uint8_t* bytes) {
  return bytes[0] >= 0x80 ? int32_t(bytes[0]) - 0x100 : int32_t(bytes[0]);
}

void storeInt8(uint8_t* bytes, int32_t value) {
  bytes[0] = uint8_t(uint32_t(value) & 0xFFu);
}

uint32_t loadUint32(const uint8_t* bytes) {
  return uint32_t(bytes[0]) | (uint32_t(bytes[1]) << 8) | (uint32_t(bytes[2]) << 16) |
         (uint32_t(bytes[3]) << 24);
}

void storeUint32(uint8_t* bytes, uint32_t value) {
  for (int k = 0; k < 4; ++k) bytes[k] = uint8_t(value >> (8 * k));
}

// The specification's round(): to the nearest integer, halfway cases away from zero (C99 round). A
// float-to-int conversion of NaN or of a value out of range is undefined in C++, and such values only
// arise from inputs the specification leaves unspecified, so they are mapped to 0 and to ±maximum.
int32_t roundToNormalized(float value, int32_t maximum) {
  if (std::isnan(value)) return 0;
  float rounded = std::round(value);
  if (rounded >= float(maximum)) return maximum;
  if (rounded <= -float(maximum)) return -maximum;
  return int32_t(rounded);
}

// Appendix B, filter 1, for one element whose four components have been read as integers.
void decodeOctahedral(const int32_t input[4], int32_t maximum, int32_t output[4]) {
  // input[2] encodes 1.0 in the element's K bits, so the division maps X and Y to [-1, 1].
  float one = float(input[2]);
  float x = float(input[0]) / one;
  float y = float(input[1]) / one;
  float z = 1.0f - std::fabs(x) - std::fabs(y);
  // Octahedral fix-up for the negative hemisphere: a point outside the |x| + |y| <= 1 diamond is the
  // lower half folded over the diamond's edges; moving x and y back towards the axes by |z| unfolds it.
  float t = std::min(z, 0.0f);
  x -= std::copysign(t, x);
  y -= std::copysign(t, y);
  float length = std::sqrt(x * x + y * y + z * z);
  x /= length;
  y /= length;
  z /= length;
  output[0] = roundToNormalized(x * float(maximum), maximum);
  output[1] = roundToNormalized(y * float(maximum), maximum);
  output[2] = roundToNormalized(z * float(maximum), maximum);
  output[3] = input[3];
}

}  // namespace

bool decodeOctahedralFilter(uint8_t* data, size_t count, size_t stride) {
  if (stride != 4 && stride != 8) return false;
  int32_t input[4], output[4];
  for (size_t i = 0; i < count; ++i) {
    uint8_t* element = data + i * stride;
    if (stride == 4) {
      for (int c = 0; c < 4; ++c) input[c] = loadInt8(element + c);
      decodeOctahedral(input, 127, output);
      for (int c = 0; c < 4; ++c) storeInt8(element + c, output[c]);
    } else {
      for (int c = 0; c < 4; ++c) input[c] = loadInt16(element + 2 * c);
      decodeOctahedral(input, 32767, output);
      for (int c = 0; c < 4; ++c) storeInt16(element + 2 * c, output[c]);
    }
  }
  return true;
}

bool decodeQuaternionFilter(uint8_t* data, size_t count, size_t stride) {
  if (stride != 8) return false;
  // The three stored components are at most 1/sqrt(2) in magnitude (the largest one is left out), so
  // the encoder scaled them by sqrt(2); the specification's range is 1/sqrt(2) rounded to float.
  const float range = float(1.0 / std::sqrt(2.0));
  for (size_t i = 0; i < count; ++i) {
    uint8_t* element = data + i * stride;
    int32_t last = loadInt16(element + 6);
    // 1.0 in K bits is odd and at least 7, so its two low bits are 1: OR-ing 3 back recovers it.
    float one = float(last | 3);
    float x = float(loadInt16(element + 0)) / one * range;
    float y = float(loadInt16(element + 2)) / one * range;
    float z = float(loadInt16(element + 4)) / one * range;
    // The left-out component is non-negative (q and -q are the same rotation); clamping at 0 keeps
    // rounding in the stored components from asking for the root of a tiny negative number.
    float w = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y - z * z));
    int32_t largest = last & 3;
    storeInt16(element + 2 * ((largest + 1) % 4), roundToNormalized(x * 32767.0f, 32767));
    storeInt16(element + 2 * ((largest + 2) % 4), roundToNormalized(y * 32767.0f, 32767));
    storeInt16(element + 2 * ((largest + 3) % 4), roundToNormalized(z * 32767.0f, 32767));
    storeInt16(element + 2 * ((largest + 0) % 4), roundToNormalized(w * 32767.0f, 32767));
  }
  return true;
}

bool decodeExponentialFilter(uint8_t* data, size_t count, size_t stride) {
  if (stride == 0 || stride % 4 != 0) return false;
  size_t words = count * (stride / 4);
  for (size_t i = 0; i < words; ++i) {
    uint8_t* word = data + 4 * i;
    uint32_t input = loadUint32(word);
    // The specification's `input >> 24` and `(input << 8) >> 8` as arithmetic shifts of a two's
    // complement int32: the signed top byte and the sign-extended low 24 bits.
    int exponent = int(input >> 24);
    if (exponent >= 0x80) exponent -= 0x100;
    int32_t mantissa = int32_t(input & 0xFFFFFFu);
    if (mantissa >= 0x800000) mantissa -= 0x1000000;
    // ldexp scales by 2^exponent exactly (it only rounds a result below the normal range, which e in
    // [-100, 100] cannot reach: the smallest non-zero magnitude is 2^-100).
    float value = std::ldexp(float(mantissa), exponent);
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    storeUint32(word, bits);
  }
  return true;
}

}  // namespace lodkit
