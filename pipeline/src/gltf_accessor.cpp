// Accessors: every field and byte range checked before a byte is read (tinygltf 2.7.0 checks none).
#include <cmath>
#include <cstring>

#include "gltf_source.h"

namespace lodkit {
namespace {

size_t componentSize(int componentType) {
  switch (componentType) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
  }
  return 0;
}

uint32_t componentsOf(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// Matrix columns start on 4-byte boundaries (glTF 2.0, section 3.6.2.4): MAT2/MAT3 of bytes and MAT3
// of shorts carry padding.
size_t elementSizeOf(const std::string& type, size_t component) {
  uint32_t components = componentsOf(type);
  if (type == "MAT2" || type == "MAT3" || type == "MAT4") {
    size_t rows = type == "MAT2" ? 2 : type == "MAT3" ? 3 : 4;
    size_t column = (rows * component + 3) / 4 * 4;
    return column * rows;
  }
  return components * component;
}

// Copies `count` elements of `elementSize` bytes from a view at `offset` with `stride`, after checking
// that the last element ends inside the view (all values < 2^53, so the products cannot wrap in
// 64 bits once count and stride are bounded by the view's size).
Status copyElements(const std::string& file, const std::string& pointer, const ByteSpan& view, int64_t offset,
                    size_t stride, size_t elementSize, size_t count, uint8_t* out) {
  if (count == 0) return Status::success();
  uint64_t last = uint64_t(offset) + uint64_t(stride) * (uint64_t(count) - 1) + elementSize;
  if (uint64_t(offset) > view.size || uint64_t(count) > view.size || stride > view.size + elementSize ||
      last > view.size) {
    return gltfError(
        file, pointer,
        "elements run past the end of their bufferView (" + std::to_string(view.size) + " bytes)");
  }
  if (stride == elementSize) {  // tightly packed: one copy
    std::memcpy(out, view.data + offset, count * elementSize);
    return Status::success();
  }
  for (size_t i = 0; i < count; ++i)
    std::memcpy(out + i * elementSize, view.data + offset + i * stride, elementSize);
  return Status::success();
}

Status viewOf(const GltfSource& source, const Json& object, const std::string& pointer, ByteSpan* view,
              int64_t* stride) {
  Status status;
  int64_t index = -1;
  getIndex(object, "bufferView", &index, source.name, pointer + "/bufferView", &status);
  if (!status.ok()) return status;
  if (index < 0 || size_t(index) >= source.views.size()) {
    return gltfError(source.name, pointer + "/bufferView", "no such bufferView");
  }
  *view = source.views[size_t(index)];
  if (stride) *stride = source.viewStrides[size_t(index)];
  if (!view->data && view->size) return gltfError(source.name, pointer + "/bufferView", "has no data");
  return Status::success();
}

Status applySparse(const GltfSource& source, const Json& sparse, const std::string& pointer,
                   AccessorData* out) {
  const std::string& file = source.name;
  Status status;
  int64_t count = -1;
  getIndex(sparse, "count", &count, file, pointer + "/count", &status);
  if (!status.ok()) return status;
  if (count < 1 || size_t(count) > out->count)
    return gltfError(file, pointer + "/count", "must be in 1..accessor count");
  if (!sparse.contains("indices") || !sparse["indices"].is_object() || !sparse.contains("values") ||
      !sparse["values"].is_object()) {
    return gltfError(file, pointer, "needs indices and values objects");
  }
  const Json& indices = sparse["indices"];
  const Json& values = sparse["values"];
  int64_t indexType = -1, indexOffset = 0, valueOffset = 0;
  getIndex(indices, "componentType", &indexType, file, pointer + "/indices/componentType", &status);
  getIndex(indices, "byteOffset", &indexOffset, file, pointer + "/indices/byteOffset", &status);
  getIndex(values, "byteOffset", &valueOffset, file, pointer + "/values/byteOffset", &status);
  if (!status.ok()) return status;
  if (indexType != kUnsignedByte && indexType != kUnsignedShort && indexType != kUnsignedInt) {
    return gltfError(file, pointer + "/indices/componentType", "must be an unsigned integer type");
  }
  ByteSpan indexView, valueView;
  status = viewOf(source, indices, pointer + "/indices", &indexView, nullptr);
  if (!status.ok()) return status;
  status = viewOf(source, values, pointer + "/values", &valueView, nullptr);
  if (!status.ok()) return status;
  size_t indexSize = componentSize(int(indexType));
  std::vector<uint8_t> rawIndices(size_t(count) * indexSize);
  status = copyElements(file, pointer + "/indices/byteOffset", indexView, indexOffset, indexSize, indexSize,
                        size_t(count), rawIndices.data());
  if (!status.ok()) return status;
  std::vector<uint8_t> rawValues(size_t(count) * out->elementSize);
  status = copyElements(file, pointer + "/values/byteOffset", valueView, valueOffset, out->elementSize,
                        out->elementSize, size_t(count), rawValues.data());
  if (!status.ok()) return status;
  int64_t previous = -1;
  for (size_t i = 0; i < size_t(count); ++i) {
    uint32_t index = 0;
    if (indexSize == 1)
      index = rawIndices[i];
    else if (indexSize == 2) {
      uint16_t v;
      std::memcpy(&v, &rawIndices[i * 2], 2);
      index = v;
    } else
      std::memcpy(&index, &rawIndices[i * 4], 4);
    if (index >= out->count || int64_t(index) <= previous) {
      return gltfError(file, pointer + "/indices",
                       "index " + std::to_string(i) + " = " + std::to_string(index) +
                           " is out of range or not increasing");
    }
    previous = index;
    std::memcpy(&out->bytes[size_t(index) * out->elementSize], &rawValues[i * out->elementSize],
                out->elementSize);
  }
  return Status::success();
}

}  // namespace

Status readAccessor(const GltfSource& source, int64_t index, AccessorData* out) {
  const std::string& file = source.name;
  const Json& document = source.document;
  std::string pointer = "/accessors/" + std::to_string(index);
  if (!document.contains("accessors") || !document["accessors"].is_array() || index < 0 ||
      size_t(index) >= document["accessors"].size()) {
    return gltfError(file, pointer, "no such accessor");
  }
  const Json& accessor = document["accessors"][size_t(index)];
  if (!accessor.is_object()) return gltfError(file, pointer, "not an object");
  Status status;
  int64_t componentType = -1, count = -1, byteOffset = 0;
  getIndex(accessor, "componentType", &componentType, file, pointer + "/componentType", &status);
  getIndex(accessor, "count", &count, file, pointer + "/count", &status);
  getIndex(accessor, "byteOffset", &byteOffset, file, pointer + "/byteOffset", &status);
  if (!status.ok()) return status;
  size_t component = componentSize(int(componentType));
  if (component == 0) return gltfError(file, pointer + "/componentType", "not a glTF component type");
  if (count < 1) return gltfError(file, pointer + "/count", "missing or less than 1");
  std::string type =
      accessor.contains("type") && accessor["type"].is_string() ? accessor["type"].get<std::string>() : "";
  if (componentsOf(type) == 0) return gltfError(file, pointer + "/type", "missing or unknown '" + type + "'");
  if (byteOffset % int64_t(component) != 0) {
    return gltfError(file, pointer + "/byteOffset", "not a multiple of the component size");
  }
  out->componentType = int(componentType);
  out->normalized = accessor.contains("normalized") && accessor["normalized"].is_boolean() &&
                    accessor["normalized"].get<bool>();
  out->components = componentsOf(type);
  out->elementSize = elementSizeOf(type, component);
  out->count = size_t(count);
  if (uint64_t(count) * out->elementSize > kMaxResourceBytes)
    return gltfError(file, pointer + "/count", "too large");
  status = chargeDecoded(source, uint64_t(count) * out->elementSize, pointer + "/count");
  if (!status.ok()) return status;
  out->bytes.assign(out->count * out->elementSize, 0);
  if (accessor.contains("bufferView")) {
    ByteSpan view;
    int64_t stride = 0;
    status = viewOf(source, accessor, pointer, &view, &stride);
    if (!status.ok()) return status;
    size_t step = stride > 0 ? size_t(stride) : out->elementSize;
    if (step < out->elementSize)
      return gltfError(file, pointer, "bufferView byteStride is smaller than one element");
    status = copyElements(file, pointer + "/byteOffset", view, byteOffset, step, out->elementSize, out->count,
                          out->bytes.data());
    if (!status.ok()) return status;
  }
  if (accessor.contains("sparse")) {
    if (!accessor["sparse"].is_object()) return gltfError(file, pointer + "/sparse", "not an object");
    status = applySparse(source, accessor["sparse"], pointer + "/sparse", out);
    if (!status.ok()) return status;
  }
  if (out->componentType == kFloat) {
    size_t floats = out->bytes.size() / 4;
    for (size_t i = 0; i < floats; ++i) {
      float value;
      std::memcpy(&value, &out->bytes[i * 4], 4);
      if (!std::isfinite(value)) {
        return gltfError(file, pointer,
                         "element " + std::to_string(i / out->components) + " component " +
                             std::to_string(i % out->components) + " is " +
                             (std::isnan(value) ? "NaN"
                              : value > 0       ? "+infinity"
                                                : "-infinity"));
      }
    }
  }
  return Status::success();
}

std::vector<float> accessorFloats(const AccessorData& data) {
  std::vector<float> values(data.count * data.components);
  size_t component = componentSize(data.componentType);
  if (data.componentType == kFloat && data.elementSize == data.components * sizeof(float)) {  // as stored
    if (!values.empty()) std::memcpy(values.data(), data.bytes.data(), values.size() * sizeof(float));
    return values;
  }
  for (size_t e = 0; e < data.count; ++e) {
    const uint8_t* element = &data.bytes[e * data.elementSize];
    for (uint32_t c = 0; c < data.components; ++c) {
      const uint8_t* p = element + c * component;
      float value = 0.0f;
      // Normalized integers → float, glTF 2.0 section 3.11 (signed: max(c / (2^(n-1) - 1), -1)).
      switch (data.componentType) {
        case kByte: {
          int8_t v;
          std::memcpy(&v, p, 1);
          value = data.normalized ? std::max(v / 127.0f, -1.0f) : v;
          break;
        }
        case kUnsignedByte:
          value = data.normalized ? *p / 255.0f : *p;
          break;
        case kShort: {
          int16_t v;
          std::memcpy(&v, p, 2);
          value = data.normalized ? std::max(v / 32767.0f, -1.0f) : v;
          break;
        }
        case kUnsignedShort: {
          uint16_t v;
          std::memcpy(&v, p, 2);
          value = data.normalized ? v / 65535.0f : v;
          break;
        }
        case kUnsignedInt: {
          uint32_t v;
          std::memcpy(&v, p, 4);
          value = float(v);
          break;
        }
        default:
          std::memcpy(&value, p, 4);
          break;
      }
      values[e * data.components + c] = value;
    }
  }
  return values;
}

std::vector<uint32_t> accessorUnsigned(const AccessorData& data) {
  std::vector<uint32_t> values(data.count * data.components);
  size_t component = componentSize(data.componentType);
  if (component == 4 && data.elementSize == data.components * sizeof(uint32_t)) {  // as stored
    if (!values.empty()) std::memcpy(values.data(), data.bytes.data(), values.size() * sizeof(uint32_t));
    return values;
  }
  for (size_t e = 0; e < data.count; ++e) {
    for (uint32_t c = 0; c < data.components; ++c) {
      const uint8_t* p = &data.bytes[e * data.elementSize + c * component];
      uint32_t value = 0;
      if (component == 1)
        value = *p;
      else if (component == 2) {
        uint16_t v;
        std::memcpy(&v, p, 2);
        value = v;
      } else
        std::memcpy(&value, p, 4);
      values[e * data.components + c] = value;
    }
  }
  return values;
}

}  // namespace lodkit
