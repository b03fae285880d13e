// EXT_meshopt_compression filters (pipeline/src/meshopt_filters.h): exact results on crafted elements,
// the specification's exact value on random elements, agreement with meshoptimizer's decoders within
// the specification's tolerance, and the reader's errors for strides and modes a filter does not allow.
#include "meshopt_filters.h"

#include <doctest/doctest.h>
#include <meshoptimizer.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "gltf_builder.h"
#include "lodkit/asset.h"
#include "shared_data.h"

using lodkit::decodeExponentialFilter;
using lodkit::decodeOctahedralFilter;
using lodkit::decodeQuaternionFilter;

namespace {

// splitmix64 (Steele, Lea, Flood 2014): a tiny deterministic generator, the same on every platform.
struct Random {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform integer in [lo, hi].
  int32_t range(int32_t lo, int32_t hi) { return lo + int32_t(next() % uint64_t(int64_t(hi) - lo + 1)); }
  // Uniform in [-1, 1).
  double signedUnit() { return double(next() >> 11) * 0x1.0p-52 - 1.0; }
};

std::vector<uint8_t> int8Bytes(const std::vector<int>& values) {
  std::vector<uint8_t> bytes;
  for (int value : values) bytes.push_back(uint8_t(value & 0xFF));
  return bytes;
}

std::vector<uint8_t> int16Bytes(const std::vector<int>& values) {
  std::vector<uint8_t> bytes;
  for (int value : values) {
    bytes.push_back(uint8_t(value & 0xFF));
    bytes.push_back(uint8_t((value >> 8) & 0xFF));
  }
  return bytes;
}

std::vector<int> int8Values(const std::vector<uint8_t>& bytes) {
  std::vector<int> values;
  for (uint8_t byte : bytes) values.push_back(int(int8_t(byte)));
  return values;
}

std::vector<int> int16Values(const std::vector<uint8_t>& bytes) {
  std::vector<int> values;
  for (size_t i = 0; i + 1 < bytes.size(); i += 2)
    values.push_back(int(int16_t(uint16_t(bytes[i] | bytes[i + 1] << 8))));
  return values;
}

std::vector<int> decodeOct8(const std::vector<int>& input) {
  std::vector<uint8_t> bytes = int8Bytes(input);
  REQUIRE(decodeOctahedralFilter(bytes.data(), bytes.size() / 4, 4));
  return int8Values(bytes);
}

std::vector<int> decodeOct16(const std::vector<int>& input) {
  std::vector<uint8_t> bytes = int16Bytes(input);
  REQUIRE(decodeOctahedralFilter(bytes.data(), bytes.size() / 8, 8));
  return int16Values(bytes);
}

std::vector<int> decodeQuat(const std::vector<int>& input) {
  std::vector<uint8_t> bytes = int16Bytes(input);
  REQUIRE(decodeQuaternionFilter(bytes.data(), bytes.size() / 8, 8));
  return int16Values(bytes);
}

// One 32-bit exponential-filter word: exponent e in the top byte, mantissa m in the low 24 bits.
uint32_t exponentialWord(int exponent, int mantissa) {
  return (uint32_t(exponent) << 24) | (uint32_t(mantissa) & 0xFFFFFFu);
}

float decodedFloat(const std::vector<uint8_t>& bytes, size_t word) {
  float value;
  std::memcpy(&value, bytes.data() + 4 * word, 4);
  return value;
}

// The specification's round() of an exact (double) value, and whether that value lies so close to a
// halfway point that single-precision rounding on the way may legitimately pick the other neighbour.
// The float pipeline's relative error is a few 2^-24; at a scale of 32767 that is below 0.01 units.
long roundHalfAway(double value) {
  return std::lround(value);
}
bool nearHalfway(double value) {
  return std::fabs(std::fabs(value - std::trunc(value)) - 0.5) < 0.01;
}

// Appendix B's octahedral decoder evaluated in double precision: the exact value before rounding.
void exactOctahedral(int x0, int y0, int one, double maximum, double out[3]) {
  double x = double(x0) / one, y = double(y0) / one;
  double z = 1.0 - std::fabs(x) - std::fabs(y);
  double t = std::min(z, 0.0);
  x -= std::copysign(t, x);
  y -= std::copysign(t, y);
  double length = std::sqrt(x * x + y * y + z * z);
  out[0] = x / length * maximum;
  out[1] = y / length * maximum;
  out[2] = z / length * maximum;
}

// A glTF whose bufferView 1 is EXT_meshopt_compression ATTRIBUTES data (count elements of `stride`
// bytes, encoded by meshoptimizer) with the given filter, and the reader's status on it.
lodkit::Status readFilteredView(const std::string& filter, size_t stride,
                                const std::string& mode = "ATTRIBUTES", uint64_t viewByteLength = 0) {
  const size_t count = 16;
  std::vector<uint8_t> raw(count * stride, 0);
  std::vector<uint8_t> compressed(meshopt_encodeVertexBufferBound(count, stride));
  compressed.resize(
      meshopt_encodeVertexBuffer(compressed.data(), compressed.size(), raw.data(), count, stride));
  lodkit::test::GltfBuilder builder;
  builder.addView(compressed.data(), compressed.size());
  builder.bin.resize(std::max(builder.bin.size(), raw.size()), 0);
  builder.document["bufferViews"].push_back({{"buffer", 0},
                                             {"byteLength", viewByteLength ? viewByteLength : raw.size()},
                                             {"extensions",
                                              {{"EXT_meshopt_compression",
                                                {{"buffer", 0},
                                                 {"byteLength", compressed.size()},
                                                 {"byteStride", stride},
                                                 {"mode", mode},
                                                 {"filter", filter},
                                                 {"count", count}}}}}});
  builder.document["extensionsUsed"] = {"EXT_meshopt_compression"};
  lodkit::Asset asset;
  return lodkit::readAsset("filtered.glb", builder.glb(), nullptr, &asset);
}

}  // namespace

TEST_CASE("a compressed view's byteLength is checked against its decoded size before anything is allocated") {
  // Issue 15, defect 1: 2^52 aborted the reader (bad_alloc); 2^32 + 64 truncated to 64 bytes under a 32-bit
  // size_t, and the decoder overran them. Both are refused by name; the exact size and up to 3 bytes of
  // alignment more are read.
  for (uint64_t claimed : {uint64_t(1) << 52, (uint64_t(1) << 32) + 64, uint64_t(16 * 8 + 4)}) {
    CAPTURE(claimed);
    const lodkit::Status status = readFilteredView("NONE", 8, "ATTRIBUTES", claimed);
    CHECK(!status.ok());
    CHECK(status.message.find("bufferViews/1/byteLength") != std::string::npos);
    CHECK(status.message.find("larger than the decoded count") != std::string::npos);
  }
  CHECK(readFilteredView("NONE", 8, "ATTRIBUTES", 16 * 8).ok());
  CHECK(readFilteredView("NONE", 8, "ATTRIBUTES", 16 * 8 + 3).ok());
}

TEST_CASE("octahedral filter: axis normals decode exactly, for 8- and 16-bit components and K = 4..16") {
  // Component 2 encodes 1.0 in K bits: 127 (K = 8), 7 (K = 4); 32767 (K = 16), 2047 (K = 12). The
  // last component passes through untouched.
  CHECK(decodeOct8({127, 0, 127, 5}) == std::vector<int>{127, 0, 0, 5});
  CHECK(decodeOct8({0, -127, 127, -3}) == std::vector<int>{0, -127, 0, -3});
  CHECK(decodeOct8({0, 0, 127, 0}) == std::vector<int>{0, 0, 127, 0});
  CHECK(decodeOct8({-7, 0, 7, 1}) == std::vector<int>{-127, 0, 0, 1});
  CHECK(decodeOct16({32767, 0, 32767, 1234}) == std::vector<int>{32767, 0, 0, 1234});
  CHECK(decodeOct16({0, -2047, 2047, -32768}) == std::vector<int>{0, -32767, 0, -32768});
  CHECK(decodeOct16({0, 0, 2047, 0}) == std::vector<int>{0, 0, 32767, 0});
  // The pole z = -1 is the diamond's corner (1, 1), folded over.
  CHECK(decodeOct8({127, 127, 127, 0}) == std::vector<int>{0, 0, -127, 0});
  CHECK(decodeOct16({-32767, 32767, 32767, 0}) == std::vector<int>{0, 0, -32767, 0});
}

TEST_CASE("octahedral filter: the 3-4-5 direction in both hemispheres decodes to its rounded components") {
  // K = 4 (one = 7). Upper hemisphere: (3/7, 0, 4/7) has length 5/7, so the unit vector is (0.6, 0, 0.8):
  // 127 × (0.6, 0.8) = (76.2, 101.6) → (76, 102); 32767 × (0.6, 0.8) = (19660.2, 26213.6) → (19660, 26214).
  CHECK(decodeOct8({3, 0, 7, 0}) == std::vector<int>{76, 0, 102, 0});
  CHECK(decodeOct16({3, 0, 7, 0}) == std::vector<int>{19660, 0, 26214, 0});
  // Lower hemisphere: (±1, 4/7) lies outside the diamond, z = 1 - 1 - 4/7 = -4/7, and the fix-up moves
  // x by 4/7 towards 0 and y by 4/7 towards 0: (±3/7, 0, -4/7) → (±0.6, 0, -0.8).
  CHECK(decodeOct8({7, 4, 7, 0}) == std::vector<int>{76, 0, -102, 0});
  CHECK(decodeOct8({-7, 4, 7, 0}) == std::vector<int>{-76, 0, -102, 0});
  CHECK(decodeOct16({-7, -4, 7, 9}) == std::vector<int>{-19660, 0, -26214, 9});
}

TEST_CASE("quaternion filter: identity, half turns and a quarter turn decode exactly, rotated by the index") {
  // K = 16: 1.0 is 32767, whose two low bits (3) are replaced by the index of the omitted component.
  const int oneWith = 32767 & ~3;
  // Identity (x, y, z, w) = (0, 0, 0, 1): w (index 3) omitted, stored x, y, z all 0.
  CHECK(decodeQuat({0, 0, 0, oneWith | 3}) == std::vector<int>{0, 0, 0, 32767});
  // Half turn about X, (1, 0, 0, 0): x (index 0) omitted; the stored components are y, z, w.
  CHECK(decodeQuat({0, 0, 0, oneWith | 0}) == std::vector<int>{32767, 0, 0, 0});
  // Half turn about Z, (0, 0, 1, 0): index 2; stored are w, x, y (the cyclic order after z).
  CHECK(decodeQuat({0, 0, 0, oneWith | 2}) == std::vector<int>{0, 0, 32767, 0});
  // Quarter turn about Z, (0, 0, 1/√2, 1/√2): w omitted, z stored as 1/√2 × √2 = 1.0 = 32767. Decoded
  // z = float(1/√2) = 0.70710677 and w = sqrt(1 - z²) = 0.7071068; × 32767 both round to 23170.
  CHECK(decodeQuat({0, 0, 32767, oneWith | 3}) == std::vector<int>{0, 0, 23170, 23170});
  // The same with K = 12 (1.0 = 2047) and a negative stored component.
  CHECK(decodeQuat({0, 0, -2047, (2047 & ~3) | 3}) == std::vector<int>{0, 0, -23170, 23170});
}

TEST_CASE("exponential filter: exponent and mantissa cases decode to exactly m × 2^e") {
  std::vector<uint32_t> words = {
      exponentialWord(0, 1),           exponentialWord(-1, 3),   exponentialWord(10, -5),
      exponentialWord(0, -8388608),    exponentialWord(-100, 1), exponentialWord(100, 8388607),
      exponentialWord(-24, 8388607),   exponentialWord(0, 0),    exponentialWord(5, -1),
      exponentialWord(-100, -8388608),
  };
  std::vector<uint8_t> bytes(words.size() * 4);
  for (size_t i = 0; i < words.size(); ++i)
    for (int k = 0; k < 4; ++k) bytes[4 * i + size_t(k)] = uint8_t(words[i] >> (8 * k));
  // Stride 8: two words per element, both decoded.
  REQUIRE(decodeExponentialFilter(bytes.data(), words.size() / 2, 8));
  CHECK(decodedFloat(bytes, 0) == 1.0f);
  CHECK(decodedFloat(bytes, 1) == 1.5f);
  CHECK(decodedFloat(bytes, 2) == -5120.0f);
  CHECK(decodedFloat(bytes, 3) == -8388608.0f);
  CHECK(decodedFloat(bytes, 4) == 0x1.0p-100f);
  CHECK(decodedFloat(bytes, 5) == 8388607.0f * 0x1.0p100f);
  CHECK(decodedFloat(bytes, 6) == 0x1.fffffcp-2f);  // (2^23 - 1) × 2^-24, just below 0.5
  CHECK(decodedFloat(bytes, 7) == 0.0f);
  CHECK_FALSE(std::signbit(decodedFloat(bytes, 7)));
  CHECK(decodedFloat(bytes, 8) == -32.0f);
  CHECK(decodedFloat(bytes, 9) == -0x1.0p-77f);
}

TEST_CASE("filters refuse the strides the specification does not allow and leave the data untouched") {
  std::vector<uint8_t> bytes(48, 0x5A);
  const std::vector<uint8_t> original = bytes;
  CHECK_FALSE(decodeOctahedralFilter(bytes.data(), 4, 12));
  CHECK_FALSE(decodeOctahedralFilter(bytes.data(), 8, 6));
  CHECK_FALSE(decodeQuaternionFilter(bytes.data(), 12, 4));
  CHECK_FALSE(decodeQuaternionFilter(bytes.data(), 3, 16));
  CHECK_FALSE(decodeExponentialFilter(bytes.data(), 8, 6));
  CHECK_FALSE(decodeExponentialFilter(bytes.data(), 8, 0));
  CHECK(bytes == original);
}

TEST_CASE(
    "octahedral filter: random elements get the specification's exact value, rounded, and meshoptimizer's "
    "within 1") {
  // Tolerance against meshopt_decodeFilterOct: the specification defines the filters' results only to
  // one unit in the last place (Appendix B), and Debian's native libmeshoptimizer uses it: its SSE path
  // scales 8-bit normals by _mm_rsqrt_ps (relative error up to 1.5 × 2^-12, i.e. 0.05 units at 127) and
  // rounds with cvtps (halfway cases to even, not away from zero). Both results lie within 0.55 units
  // of the exact value, so the two integers differ by at most 1. Component 3 passes through in both.
  Random random{20261213};
  for (size_t stride : {size_t(4), size_t(8)}) {
    const int maxBits = stride == 4 ? 8 : 16;
    const double maximum = stride == 4 ? 127.0 : 32767.0;
    const size_t count = 4099;  // not a multiple of 4: meshoptimizer's SIMD tail is exercised too
    std::vector<int> input;
    for (size_t i = 0; i < count; ++i) {
      const int one = (1 << (random.range(4, maxBits) - 1)) - 1;
      input.insert(input.end(), {random.range(-one, one), random.range(-one, one), one,
                                 random.range(-int(maximum) - 1, int(maximum))});
    }
    std::vector<int> ours = stride == 4 ? decodeOct8(input) : decodeOct16(input);
    std::vector<uint8_t> bytes = stride == 4 ? int8Bytes(input) : int16Bytes(input);
    meshopt_decodeFilterOct(bytes.data(), count, stride);
    std::vector<int> theirs = stride == 4 ? int8Values(bytes) : int16Values(bytes);
    size_t differing = 0, nearTies = 0;
    for (size_t i = 0; i < count; ++i) {
      double exact[3];
      exactOctahedral(input[4 * i], input[4 * i + 1], input[4 * i + 2], maximum, exact);
      for (size_t c = 0; c < 3; ++c) {
        int value = ours[4 * i + c];
        CHECK(std::fabs(value - exact[c]) <= 0.5 + 0.01);
        if (nearHalfway(exact[c]))
          ++nearTies;
        else
          CHECK(value == roundHalfAway(exact[c]));
        CHECK(std::abs(value - theirs[4 * i + c]) <= 1);
        differing += value != theirs[4 * i + c];
      }
      CHECK(ours[4 * i + 3] == input[4 * i + 3]);
      CHECK(theirs[4 * i + 3] == input[4 * i + 3]);
    }
    MESSAGE("stride " << stride << ": " << differing << " of " << 3 * count
                      << " components differ by one from meshopt_decodeFilterOct; " << nearTies
                      << " exact values within 0.01 of a halfway point");
  }
}

TEST_CASE("octahedral filter: unit vectors encoded by meshopt_encodeFilterOct come back within one unit") {
  Random random{7};
  for (size_t stride : {size_t(4), size_t(8)}) {
    const size_t count = 2001;
    const double maximum = stride == 4 ? 127.0 : 32767.0;
    std::vector<float> vectors;
    for (size_t i = 0; i < count; ++i) {
      double v[3] = {random.signedUnit(), random.signedUnit(), random.signedUnit()};
      double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (length < 1e-3) v[2] = length = 1.0;
      vectors.insert(vectors.end(), {float(v[0] / length), float(v[1] / length), float(v[2] / length), 0.0f});
    }
    std::vector<uint8_t> ours(count * stride), theirs;
    meshopt_encodeFilterOct(ours.data(), count, stride, stride == 4 ? 8 : 16, vectors.data());
    theirs = ours;
    REQUIRE(decodeOctahedralFilter(ours.data(), count, stride));
    meshopt_decodeFilterOct(theirs.data(), count, stride);
    std::vector<int> a = stride == 4 ? int8Values(ours) : int16Values(ours);
    std::vector<int> b = stride == 4 ? int8Values(theirs) : int16Values(theirs);
    for (size_t i = 0; i < count; ++i) {
      double length = 0;
      for (size_t c = 0; c < 3; ++c) {
        CHECK(std::abs(a[4 * i + c] - b[4 * i + c]) <= 1);
        length += double(a[4 * i + c]) * a[4 * i + c];
      }
      // Three roundings of at most half a unit each: the decoded vector's length is 1 within √3/2 units.
      CHECK(std::fabs(std::sqrt(length) - maximum) <= 0.87);
    }
  }
}

TEST_CASE(
    "quaternion filter: random elements get the specification's exact value, rounded, and meshoptimizer's "
    "within 1") {
  // Tolerance as for the octahedral filter: one unit in the last place (Appendix B). meshoptimizer's
  // scalar and SSE paths multiply by scale / one instead of dividing by one and then scaling, and SSE
  // rounds halfway cases to even: a last-bit difference that may move a result across .5.
  Random random{99};
  const size_t count = 4099;
  const double range = 1.0 / std::sqrt(2.0);
  std::vector<int> input;
  for (size_t i = 0; i < count; ++i) {
    const int one = (1 << (random.range(4, 16) - 1)) - 1;
    // Stored components are at most 1/√2 in magnitude before the √2 scaling, so within ±one; keeping
    // their squared sum ≤ 1 (after scaling back) makes the omitted component real.
    int stored[3];
    double sum;
    do {
      sum = 0;
      for (int& s : stored) {
        s = random.range(-one, one);
        sum += (double(s) / one * range) * (double(s) / one * range);
      }
    } while (sum > 1.0);
    input.insert(input.end(), {stored[0], stored[1], stored[2], (one & ~3) | random.range(0, 3)});
  }
  std::vector<int> ours = decodeQuat(input);
  std::vector<uint8_t> bytes = int16Bytes(input);
  meshopt_decodeFilterQuat(bytes.data(), count, 8);
  std::vector<int> theirs = int16Values(bytes);
  size_t differing = 0;
  for (size_t i = 0; i < count; ++i) {
    const int one = input[4 * i + 3] | 3, largest = input[4 * i + 3] & 3;
    double exact[4];
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      exact[c] = double(input[4 * i + size_t(c)]) / one * range;
      sum += exact[c] * exact[c];
    }
    exact[3] = std::sqrt(std::max(0.0, 1.0 - sum));
    for (int c = 0; c < 4; ++c) {
      const size_t slot = 4 * i + size_t((largest + 1 + c) % 4);
      const double value = exact[c] * 32767.0;
      // w = sqrt(1 - s) is ill-conditioned when s is close to 1 (a float error of 2^-24 in s moves
      // sqrt(1 - s) by 2^-24 / (2 sqrt(1 - s))): there ours is checked against meshoptimizer only.
      const bool wellConditioned = c < 3 || exact[3] > 0.01;
      if (wellConditioned && !nearHalfway(value)) CHECK(ours[slot] == roundHalfAway(value));
      CHECK(std::abs(ours[slot] - theirs[slot]) <= 1);
      differing += ours[slot] != theirs[slot];
    }
  }
  MESSAGE(differing << " of " << 4 * count << " components differ by one from meshopt_decodeFilterQuat");
}

TEST_CASE("exponential filter: random words equal meshopt_decodeFilterExp bit for bit") {
  // m × 2^e is exact in single precision for e in [-100, 100], so there is no tolerance.
  Random random{5};
  const size_t count = 1027;
  const size_t stride = 12;
  std::vector<uint8_t> ours(count * stride);
  for (size_t i = 0; i < ours.size(); i += 4) {
    uint32_t word = exponentialWord(random.range(-100, 100), random.range(-8388608, 8388607));
    for (int k = 0; k < 4; ++k) ours[i + size_t(k)] = uint8_t(word >> (8 * k));
  }
  std::vector<uint8_t> theirs = ours;
  REQUIRE(decodeExponentialFilter(ours.data(), count, stride));
  meshopt_decodeFilterExp(theirs.data(), count, stride);
  CHECK(ours == theirs);
}

TEST_CASE("filters: arbitrary bytes (inputs the specification leaves unspecified) decode to defined values") {
  // A third component of 0 or a negative one, values beyond ±one, exponents beyond ±100: the results
  // are unspecified, but a file may hold them, so they must not reach an undefined float-to-int
  // conversion (NaN or out of range); every rounded component is clamped into ±32767 / ±127.
  Random random{31337};
  std::vector<uint8_t> bytes(8 * 4096);
  for (uint8_t& byte : bytes) byte = uint8_t(random.next());
  bytes[0] = bytes[1] = bytes[2] = 0;  // element 0 of the 4-byte view: x = y = one = 0, so 0 / 0
  std::vector<uint8_t> oct4 = bytes, oct8 = bytes, quat = bytes, exp = bytes;
  REQUIRE(decodeOctahedralFilter(oct4.data(), bytes.size() / 4, 4));
  REQUIRE(decodeOctahedralFilter(oct8.data(), bytes.size() / 8, 8));
  REQUIRE(decodeQuaternionFilter(quat.data(), bytes.size() / 8, 8));
  REQUIRE(decodeExponentialFilter(exp.data(), bytes.size() / 4, 4));
  std::vector<int> oct4Values = int8Values(oct4), oct8Values = int16Values(oct8),
                   quatValues = int16Values(quat);
  CHECK(oct4Values[0] == 0);  // NaN → 0
  for (size_t i = 0; i < oct4Values.size(); ++i)
    if (i % 4 != 3) CHECK(std::abs(oct4Values[i]) <= 127);
  for (size_t i = 0; i < oct8Values.size(); ++i)
    if (i % 4 != 3) CHECK(std::abs(oct8Values[i]) <= 32767);
  for (int value : quatValues) CHECK(std::abs(value) <= 32767);
  // Deterministic: the same bytes decode the same way again.
  std::vector<uint8_t> again = bytes;
  REQUIRE(decodeQuaternionFilter(again.data(), bytes.size() / 8, 8));
  CHECK(again == quat);
}

TEST_CASE(
    "EXT_meshopt_compression: a filter on a stride or mode it does not allow is refused, naming the view") {
  const std::string where = "filtered.glb: /bufferViews/1/extensions/EXT_meshopt_compression";
  lodkit::Status status = readFilteredView("OCTAHEDRAL", 12);
  CHECK(status.message == where + "/byteStride: OCTAHEDRAL needs 4 or 8");
  status = readFilteredView("QUATERNION", 4);
  CHECK(status.message == where + "/byteStride: QUATERNION needs 8");
  status = readFilteredView("OCTAHEDRAL", 4, "INDICES");
  CHECK(status.message == where + "/filter: must be NONE for INDICES (filters apply to ATTRIBUTES)");
  status = readFilteredView("SPIRAL", 4);
  CHECK(status.message == where + "/filter: unknown filter 'SPIRAL'");
  // The same views with an allowed stride load (the view is not used by any mesh).
  CHECK(readFilteredView("OCTAHEDRAL", 8).ok());
  CHECK(readFilteredView("QUATERNION", 8).ok());
  CHECK(readFilteredView("EXPONENTIAL", 12).ok());
}

TEST_CASE(
    "EXT_meshopt_compression: the shared pirate's octahedral normals are unit vectors within rounding") {
  std::string path = lodkit::test::sharedData("gltf/pirate-meshopt-compressed.glb");
  if (path.empty()) return;
  lodkit::Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  const lodkit::VertexStream* normals = asset.meshes[0].primitives[0].findStream("NORMAL");
  REQUIRE(normals != nullptr);
  REQUIRE(normals->values.size() == 2887 * 3);
  for (size_t i = 0; i < normals->values.size(); i += 3) {
    const float* n = &normals->values[i];
    // int8 normalized by 127, each component rounded by at most half a unit: √3/2 / 127 ≈ 0.0069.
    CHECK(std::fabs(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0f) <= 0.0069f);
  }
}
