#include "stream_format.h"

#include <cmath>
#include <cstring>

namespace lodkit::capi {

namespace {

template <typename T>
T loadUnaligned(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

template <typename T>
void storeUnaligned(T value, unsigned char* bytes) {
  std::memcpy(bytes, &value, sizeof(T));
}

// Clamps to [low, high] and rounds half away from zero (std::lround's rule), so a value read from an
// integer type and written back to it is unchanged.
long roundClamped(float value, float low, float high) {
  float clamped = value < low ? low : (value > high ? high : value);
  return std::lround(clamped);
}

}  // namespace

size_t componentSize(int type) {
  switch (type) {
    case LODKIT_COMPONENT_FLOAT32:
      return 4;
    case LODKIT_COMPONENT_UNORM8:
    case LODKIT_COMPONENT_SNORM8:
    case LODKIT_COMPONENT_UINT8:
      return 1;
    case LODKIT_COMPONENT_UNORM16:
    case LODKIT_COMPONENT_SNORM16:
    case LODKIT_COMPONENT_UINT16:
      return 2;
  }
  return 0;
}

const char* semanticName(int semantic) {
  switch (semantic) {
    case LODKIT_SEMANTIC_POSITION:
      return "POSITION";
    case LODKIT_SEMANTIC_NORMAL:
      return "NORMAL";
    case LODKIT_SEMANTIC_TANGENT:
      return "TANGENT";
    case LODKIT_SEMANTIC_TEXCOORD:
      return "TEXCOORD";
    case LODKIT_SEMANTIC_COLOR:
      return "COLOR";
    case LODKIT_SEMANTIC_JOINTS:
      return "JOINTS";
    case LODKIT_SEMANTIC_WEIGHTS:
      return "WEIGHTS";
    case LODKIT_SEMANTIC_GENERIC:
      return "GENERIC";
    case LODKIT_SEMANTIC_MORPH_POSITION:
      return "MORPH_POSITION";
    case LODKIT_SEMANTIC_MORPH_NORMAL:
      return "MORPH_NORMAL";
    case LODKIT_SEMANTIC_MORPH_TANGENT:
      return "MORPH_TANGENT";
  }
  return "unknown";
}

void readComponents(const void* source, lodkit_component_type type, uint32_t count, float* values) {
  const unsigned char* bytes = static_cast<const unsigned char*>(source);
  for (uint32_t c = 0; c < count; ++c) {
    switch (type) {
      case LODKIT_COMPONENT_FLOAT32:
        values[c] = loadUnaligned<float>(bytes + 4 * c);
        break;
      case LODKIT_COMPONENT_UNORM8:
        values[c] = float(bytes[c]) / 255.0f;
        break;
      case LODKIT_COMPONENT_UNORM16:
        values[c] = float(loadUnaligned<uint16_t>(bytes + 2 * c)) / 65535.0f;
        break;
      case LODKIT_COMPONENT_SNORM8: {
        float v = float(loadUnaligned<int8_t>(bytes + c)) / 127.0f;
        values[c] = v < -1.0f ? -1.0f : v;
        break;
      }
      case LODKIT_COMPONENT_SNORM16: {
        float v = float(loadUnaligned<int16_t>(bytes + 2 * c)) / 32767.0f;
        values[c] = v < -1.0f ? -1.0f : v;
        break;
      }
      case LODKIT_COMPONENT_UINT8:
        values[c] = float(bytes[c]);
        break;
      case LODKIT_COMPONENT_UINT16:
        values[c] = float(loadUnaligned<uint16_t>(bytes + 2 * c));
        break;
    }
  }
}

void writeComponents(const float* values, uint32_t count, lodkit_component_type type, void* destination) {
  unsigned char* bytes = static_cast<unsigned char*>(destination);
  for (uint32_t c = 0; c < count; ++c) {
    float v = values[c];
    switch (type) {
      case LODKIT_COMPONENT_FLOAT32:
        storeUnaligned<float>(v, bytes + 4 * c);
        break;
      case LODKIT_COMPONENT_UNORM8:
        bytes[c] = uint8_t(roundClamped(v * 255.0f, 0.0f, 255.0f));
        break;
      case LODKIT_COMPONENT_UNORM16:
        storeUnaligned<uint16_t>(uint16_t(roundClamped(v * 65535.0f, 0.0f, 65535.0f)), bytes + 2 * c);
        break;
      case LODKIT_COMPONENT_SNORM8:
        storeUnaligned<int8_t>(int8_t(roundClamped(v * 127.0f, -127.0f, 127.0f)), bytes + c);
        break;
      case LODKIT_COMPONENT_SNORM16:
        storeUnaligned<int16_t>(int16_t(roundClamped(v * 32767.0f, -32767.0f, 32767.0f)), bytes + 2 * c);
        break;
      case LODKIT_COMPONENT_UINT8:
        bytes[c] = uint8_t(roundClamped(v, 0.0f, 255.0f));
        break;
      case LODKIT_COMPONENT_UINT16:
        storeUnaligned<uint16_t>(uint16_t(roundClamped(v, 0.0f, 65535.0f)), bytes + 2 * c);
        break;
    }
  }
}

}  // namespace lodkit::capi
