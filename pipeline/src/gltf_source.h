// gltf_source.h — a parsed glTF document with every buffer loaded and every bufferView decoded
// (internal to lodkit_pipeline; the glTF reader fills it, the glTF writer reads it).
//
// Every byte range is checked when the source is built, overflow-safely (64-bit sums of values that
// are each checked against 2^53 first), so later readers may index views without further checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/resources.h"
#include "lodkit/status.h"

namespace lodkit {

using Json = nlohmann::json;

struct ByteSpan {
  const uint8_t* data = nullptr;
  size_t size = 0;
};

struct GltfSource {
  std::string name;  // file name for messages
  Json document;
  std::vector<std::vector<uint8_t>> buffers;       // buffer i's bytes (empty for a meshopt fallback)
  std::vector<std::vector<uint8_t>> decodedViews;  // EXT_meshopt_compression views, decoded
  std::vector<ByteSpan> views;                     // bytes of bufferView i (into buffers or decodedViews)
  std::vector<int64_t> viewStrides;                // byteStride of bufferView i, 0 when absent
  std::vector<std::vector<uint8_t>> imageBytes;    // encoded bytes of image i (empty: unavailable)
  std::vector<std::string> imageMimeTypes;         // "image/png", ... by the bytes; "" when not embeddable
  std::vector<std::string> imageFiles;             // image i's side-file name (sideFileName), "" if none
  // ReadLimits::maxDecodedBytes (0 before loading: loadGltfSource sets the default), and what has been
  // decoded so far — every accessor read and compressed view counts (chargeDecoded).
  uint64_t decodeBudget = 0;
  mutable uint64_t decodedBytes = 0;
};

// Counts `bytes` more decoded bytes against the source's budget; fails, naming `pointer` and the
// budget, when they would exceed it (before anything is allocated).
Status chargeDecoded(const GltfSource& source, uint64_t bytes, const std::string& pointer);

// Component types of glTF 2.0, section 3.6.2.2.
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

// A dense copy of one accessor's elements, sparse substitution applied. Element size includes the
// column padding of byte/short matrices (glTF 2.0, section 3.6.2.4).
struct AccessorData {
  int componentType = kFloat;
  bool normalized = false;
  uint32_t components = 0;  // 1 SCALAR, 2 VEC2, ..., 16 MAT4
  size_t elementSize = 0;   // bytes per element in `bytes`
  size_t count = 0;
  std::vector<uint8_t> bytes;
};

// "<file>: <pointer>: <what>", the one-line form of every glTF error.
Status gltfError(const std::string& file, const std::string& pointer, const std::string& what);

// Parses JSON text after checking that arrays/objects nest at most kMaxJsonDepth deep (nlohmann and
// any recursive consumer would otherwise overflow the stack on hostile input).
constexpr int kMaxJsonDepth = 128;
Status parseJson(const std::string& file, const uint8_t* text, size_t size, Json* out);

// Builds a source from the bytes of a .gltf or .glb: container, JSON, buffers (data: URIs, side files
// through `resources`, the GLB BIN chunk), bufferViews (EXT_meshopt_compression decoded), images' bytes.
Status loadGltfSource(const std::string& file, const std::vector<uint8_t>& bytes,
                      const ResourceProvider* resources, GltfSource* source,
                      std::vector<std::string>* warnings);

// Reads accessor `index` into *out, checking its every field and byte range (messages name
// /accessors/<index>/...). Float components must be finite.
Status readAccessor(const GltfSource& source, int64_t index, AccessorData* out);

// Converts an accessor to floats (normalized integers per glTF 2.0 section 3.11, others as values).
std::vector<float> accessorFloats(const AccessorData& data);
// Reads an unsigned integer accessor (indices, joints) element by element.
std::vector<uint32_t> accessorUnsigned(const AccessorData& data);

// Fetches an integer property; absent → *out untouched and false; present but not a non-negative
// integer below 2^53 → *status set.
bool getIndex(const Json& object, const char* key, int64_t* out, const std::string& file,
              const std::string& pointer, Status* status);

}  // namespace lodkit
