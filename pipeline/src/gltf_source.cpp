// Loading a glTF's container, JSON, buffers and bufferViews with every range checked.
//
// tinygltf 2.7.0 (Debian's) was tried first and set aside for this layer: it rejects a GLB whose buffer
// is an EXT_meshopt_compression fallback (no uri and no BIN bytes — the shared pirate asset), reads an
// image's bufferView before any range check, and recurses without bound on deep JSON. nlohmann::json,
// which tinygltf itself parses with, is used directly, without exceptions (JSON_NOEXCEPTION).
#include "gltf_source.h"

#include <meshoptimizer.h>

#include <cctype>
#include <cmath>
#include <cstring>

#include "image_convert.h"
#include "lodkit/asset.h"
#include "meshopt_filters.h"

namespace lodkit {
namespace {

constexpr int64_t kMaxSafeInteger = (int64_t(1) << 53) - 1;

// Records the first syntax error with its byte offset (nlohmann's default handler would throw).
struct DomBuilder : nlohmann::detail::json_sax_dom_parser<Json> {
  explicit DomBuilder(Json& root) : nlohmann::detail::json_sax_dom_parser<Json>(root, false) {}
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& error) {
    errorPosition = position;
    errorText = error.what();
    return false;
  }
  size_t errorPosition = 0;
  std::string errorText;
};

uint32_t readLittle32(const uint8_t* bytes) {
  return uint32_t(bytes[0]) | uint32_t(bytes[1]) << 8 | uint32_t(bytes[2]) << 16 | uint32_t(bytes[3]) << 24;
}

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

// Decodes "data:<mime>;base64,<payload>"; returns false on any other form or a bad character.
bool decodeDataUri(const std::string& uri, std::string* mime, std::vector<uint8_t>* out) {
  size_t comma = uri.find(',');
  if (uri.compare(0, 5, "data:") != 0 || comma == std::string::npos) return false;
  std::string header = uri.substr(5, comma - 5);
  const std::string base64Tag = ";base64";
  if (header.size() < base64Tag.size() ||
      header.compare(header.size() - base64Tag.size(), base64Tag.size(), base64Tag) != 0) {
    return false;
  }
  *mime = header.substr(0, header.size() - base64Tag.size());
  out->clear();
  out->reserve((uri.size() - comma) * 3 / 4);
  uint32_t accumulator = 0;
  int bits = 0;
  for (size_t i = comma + 1; i < uri.size(); ++i) {
    if (uri[i] == '=') break;
    int value = base64Value(uri[i]);
    if (value < 0) return false;
    accumulator = (accumulator << 6) | uint32_t(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out->push_back(uint8_t(accumulator >> bits));
    }
  }
  return true;
}

std::string at(const std::string& array, size_t index) {
  return "/" + array + "/" + std::to_string(index);
}

// Reads a data: URI, or a side file named by a relative URI (sideFileName: percent-decoded, '\' read as
// '/', then confined to the asset's folder); *name is the side file's name, "" for a data: URI.
Status loadUri(const std::string& file, const std::string& pointer, const std::string& uri,
               const ResourceProvider* resources, std::string* name, std::vector<uint8_t>* out) {
  name->clear();
  if (uri.compare(0, 5, "data:") == 0) {
    std::string mime;
    if (!decodeDataUri(uri, &mime, out)) return gltfError(file, pointer, "not a base64 data: URI");
    return Status::success();
  }
  *name = sideFileName(uri);
  std::string problem = uriConfinementProblem(*name);
  if (!problem.empty()) return gltfError(file, pointer, "refused URI '" + uri + "': " + problem);
  if (!resources) return gltfError(file, pointer, "external URI '" + uri + "' but no side files available");
  Status status = resources->read(*name, kMaxResourceBytes, out);
  if (!status.ok()) return gltfError(file, pointer, status.message);
  return Status::success();
}

Status decodeMeshoptView(const std::string& file, const std::string& pointer, const Json& extension,
                         const GltfSource& source, int64_t viewByteLength, std::vector<uint8_t>* out) {
  Status status;
  int64_t buffer = -1, offset = 0, length = -1, stride = -1, count = -1;
  std::string ext = pointer + "/extensions/EXT_meshopt_compression";
  getIndex(extension, "buffer", &buffer, file, ext + "/buffer", &status);
  getIndex(extension, "byteOffset", &offset, file, ext + "/byteOffset", &status);
  getIndex(extension, "byteLength", &length, file, ext + "/byteLength", &status);
  getIndex(extension, "byteStride", &stride, file, ext + "/byteStride", &status);
  getIndex(extension, "count", &count, file, ext + "/count", &status);
  if (!status.ok()) return status;
  if (buffer < 0 || size_t(buffer) >= source.buffers.size())
    return gltfError(file, ext + "/buffer", "no such buffer");
  if (length < 0 || stride <= 0 || count < 0)
    return gltfError(file, ext, "byteLength, byteStride and count are required");
  const std::vector<uint8_t>& bytes = source.buffers[size_t(buffer)];
  if (uint64_t(offset) + uint64_t(length) > bytes.size()) {
    return gltfError(file, ext + "/byteLength",
                     "range " + std::to_string(offset) + "+" + std::to_string(length) + " exceeds buffer " +
                         std::to_string(buffer) + " (" + std::to_string(bytes.size()) + " bytes)");
  }
  if (stride > 256 || uint64_t(count) * uint64_t(stride) > kMaxResourceBytes) {
    return gltfError(file, ext + "/count", "decoded size too large");
  }
  // The decoded data is count × byteStride bytes, and only that much is allocated: the view's own
  // byteLength is the file's claim, checked against it in 64 bits before any narrowing (a 2^52 claim in
  // a 24 KB file, or 2^32 + 64 where size_t has 32 bits, must not size the buffer). Up to 3 bytes more
  // are allowed (4-byte alignment) and read as zeros.
  const uint64_t decoded = uint64_t(count) * uint64_t(stride);
  status = chargeDecoded(source, decoded, ext);
  if (!status.ok()) return status;
  if (decoded > uint64_t(viewByteLength)) {
    return gltfError(file, pointer + "/byteLength", "smaller than the decoded count × byteStride");
  }
  if (uint64_t(viewByteLength) > decoded + 3) {
    return gltfError(file, pointer + "/byteLength",
                     std::to_string(viewByteLength) + " is larger than the decoded count × byteStride (" +
                         std::to_string(decoded) + " bytes)");
  }
  std::string mode =
      extension.contains("mode") && extension["mode"].is_string() ? extension["mode"].get<std::string>() : "";
  std::string filter = extension.contains("filter") && extension["filter"].is_string()
                           ? extension["filter"].get<std::string>()
                           : "NONE";
  out->assign(size_t(viewByteLength), 0);
  const uint8_t* compressed = bytes.data() + offset;
  int result = -1;
  if (mode == "ATTRIBUTES") {
    if (stride % 4 != 0)
      return gltfError(file, ext + "/byteStride", "must be a multiple of 4 for ATTRIBUTES");
    result =
        meshopt_decodeVertexBuffer(out->data(), size_t(count), size_t(stride), compressed, size_t(length));
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (stride != 2 && stride != 4) return gltfError(file, ext + "/byteStride", "must be 2 or 4 for indices");
    if (mode == "TRIANGLES" && count % 3 != 0) return gltfError(file, ext + "/count", "not a multiple of 3");
    if (filter != "NONE")
      return gltfError(file, ext + "/filter", "must be NONE for " + mode + " (filters apply to ATTRIBUTES)");
    result = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out->data(), size_t(count), size_t(stride),
                                                             compressed, size_t(length))
                                 : meshopt_decodeIndexSequence(out->data(), size_t(count), size_t(stride),
                                                               compressed, size_t(length));
  } else {
    return gltfError(file, ext + "/mode", "unknown mode '" + mode + "'");
  }
  if (result != 0)
    return gltfError(file, ext, "meshopt decoding failed (code " + std::to_string(result) + ")");
  // The filters are ours (meshopt_filters.h), not meshopt_decodeFilter*: its native SSE path rounds
  // differently from its WASM path, and native must decode the same bits as WASM.
  if (filter == "OCTAHEDRAL") {
    if (!decodeOctahedralFilter(out->data(), size_t(count), size_t(stride)))
      return gltfError(file, ext + "/byteStride", "OCTAHEDRAL needs 4 or 8");
  } else if (filter == "QUATERNION") {
    if (!decodeQuaternionFilter(out->data(), size_t(count), size_t(stride)))
      return gltfError(file, ext + "/byteStride", "QUATERNION needs 8");
  } else if (filter == "EXPONENTIAL") {
    if (!decodeExponentialFilter(out->data(), size_t(count), size_t(stride)))
      return gltfError(file, ext + "/byteStride", "EXPONENTIAL needs a multiple of 4");
  } else if (filter != "NONE") {
    return gltfError(file, ext + "/filter", "unknown filter '" + filter + "'");
  }
  return Status::success();
}

Status loadBuffers(const std::string& file, const ByteSpan& binChunk, bool isGlb,
                   const ResourceProvider* resources, GltfSource* source) {
  const Json& document = source->document;
  if (!document.contains("buffers")) return Status::success();
  const Json& buffers = document["buffers"];
  if (!buffers.is_array()) return gltfError(file, "/buffers", "not an array");
  source->buffers.resize(buffers.size());
  for (size_t i = 0; i < buffers.size(); ++i) {
    const Json& buffer = buffers[i];
    std::string pointer = at("buffers", i);
    if (!buffer.is_object()) return gltfError(file, pointer, "not an object");
    Status status;
    int64_t byteLength = -1;
    getIndex(buffer, "byteLength", &byteLength, file, pointer + "/byteLength", &status);
    if (!status.ok()) return status;
    if (byteLength < 1) return gltfError(file, pointer + "/byteLength", "missing or less than 1");
    if (uint64_t(byteLength) > kMaxResourceBytes)
      return gltfError(file, pointer + "/byteLength", "too large");
    std::vector<uint8_t>& bytes = source->buffers[i];
    if (buffer.contains("uri")) {
      if (!buffer["uri"].is_string()) return gltfError(file, pointer + "/uri", "not a string");
      std::string name;
      status = loadUri(file, pointer + "/uri", buffer["uri"].get<std::string>(), resources, &name, &bytes);
      if (!status.ok()) return status;
    } else if (isGlb && i == 0 && binChunk.data) {
      bytes.assign(binChunk.data, binChunk.data + binChunk.size);
    } else if (buffer.contains("extensions") && buffer["extensions"].contains("EXT_meshopt_compression")) {
      bytes.clear();  // a fallback: only decoded views refer to it
      continue;
    } else {
      return gltfError(file, pointer + "/uri",
                       isGlb && i == 0 ? "no uri and the GLB has no BIN chunk" : "missing");
    }
    if (bytes.size() < uint64_t(byteLength)) {
      return gltfError(
          file, pointer + "/byteLength",
          std::to_string(byteLength) + " but the data has only " + std::to_string(bytes.size()) + " bytes");
    }
    bytes.resize(size_t(byteLength));
  }
  return Status::success();
}

Status loadViews(const std::string& file, GltfSource* source) {
  const Json& document = source->document;
  if (!document.contains("bufferViews")) return Status::success();
  const Json& views = document["bufferViews"];
  if (!views.is_array()) return gltfError(file, "/bufferViews", "not an array");
  source->views.resize(views.size());
  source->viewStrides.assign(views.size(), 0);
  source->decodedViews.resize(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    const Json& view = views[i];
    std::string pointer = at("bufferViews", i);
    if (!view.is_object()) return gltfError(file, pointer, "not an object");
    Status status;
    int64_t buffer = -1, offset = 0, length = -1, stride = 0;
    getIndex(view, "buffer", &buffer, file, pointer + "/buffer", &status);
    getIndex(view, "byteOffset", &offset, file, pointer + "/byteOffset", &status);
    getIndex(view, "byteLength", &length, file, pointer + "/byteLength", &status);
    getIndex(view, "byteStride", &stride, file, pointer + "/byteStride", &status);
    if (!status.ok()) return status;
    if (buffer < 0 || size_t(buffer) >= source->buffers.size()) {
      return gltfError(file, pointer + "/buffer", "no such buffer");
    }
    if (length < 1) return gltfError(file, pointer + "/byteLength", "missing or less than 1");
    if (view.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4 != 0)) {
      return gltfError(file, pointer + "/byteStride", "must be a multiple of 4 in 4..252");
    }
    source->viewStrides[i] = stride;
    if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression")) {
      status = decodeMeshoptView(file, pointer, view["extensions"]["EXT_meshopt_compression"], *source,
                                 length, &source->decodedViews[i]);
      if (!status.ok()) return status;
      source->views[i] = {source->decodedViews[i].data(), source->decodedViews[i].size()};
      continue;
    }
    const std::vector<uint8_t>& bytes = source->buffers[size_t(buffer)];
    // Both values are below 2^53, so the 64-bit sum cannot wrap.
    if (uint64_t(offset) + uint64_t(length) > bytes.size()) {
      return gltfError(file, pointer + "/byteLength",
                       "range " + std::to_string(offset) + "+" + std::to_string(length) + " exceeds buffer " +
                           std::to_string(buffer) + " (" + std::to_string(bytes.size()) + " bytes)");
    }
    source->views[i] = {bytes.data() + offset, size_t(length)};
  }
  return Status::success();
}

Status loadImages(const std::string& file, const ResourceProvider* resources, GltfSource* source,
                  std::vector<std::string>* warnings) {
  const Json& document = source->document;
  if (!document.contains("images")) return Status::success();
  const Json& images = document["images"];
  if (!images.is_array()) return gltfError(file, "/images", "not an array");
  source->imageBytes.resize(images.size());
  source->imageMimeTypes.resize(images.size());
  source->imageFiles.resize(images.size());
  for (size_t i = 0; i < images.size(); ++i) {
    const Json& image = images[i];
    std::string pointer = at("images", i);
    if (!image.is_object()) return gltfError(file, pointer, "not an object");
    Status status;
    int64_t view = -1;
    getIndex(image, "bufferView", &view, file, pointer + "/bufferView", &status);
    if (!status.ok()) return status;
    if (view >= 0) {
      if (size_t(view) >= source->views.size())
        return gltfError(file, pointer + "/bufferView", "no such bufferView");
      const ByteSpan& span = source->views[size_t(view)];
      source->imageBytes[i].assign(span.data, span.data + span.size);
    } else if (image.contains("uri") && image["uri"].is_string()) {
      status = loadUri(file, pointer + "/uri", image["uri"].get<std::string>(), resources,
                       &source->imageFiles[i], &source->imageBytes[i]);
      if (!status.ok()) {
        // Images are passed through: a missing one costs the texture, not the geometry.
        warnings->push_back(status.message + " (image " + std::to_string(i) +
                            " is left out of the output, with the textures that use it)");
        source->imageBytes[i].clear();
        source->imageFiles[i].clear();
      }
    } else {
      return gltfError(file, pointer, "neither uri nor bufferView");
    }
    // The bytes decide, not a URI's extension or a declared mimeType (a JPEG named without an extension
    // was written as image/png); bytes of no embeddable type leave the type unknown.
    source->imageMimeTypes[i] = embeddableMimeType(imageFormatOf(source->imageBytes[i]));
  }
  return Status::success();
}

Status checkDepth(const std::string& file, const uint8_t* text, size_t size) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < size; ++i) {
    uint8_t c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return gltfError(file, "byte " + std::to_string(i),
                         "JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return Status::success();
}

Status checkRequiredExtensions(const std::string& file, const Json& document,
                               std::vector<std::string>* warnings) {
  static const char* const kUnderstood[] = {"KHR_mesh_quantization", "EXT_meshopt_compression"};
  static const char* const kGeometryUntouched[] = {"KHR_materials_", "KHR_texture_", "EXT_texture_",
                                                   "KHR_lights_punctual", "KHR_mesh_quantization"};
  if (!document.contains("extensionsRequired") || !document["extensionsRequired"].is_array())
    return Status::success();
  const Json& required = document["extensionsRequired"];
  for (size_t i = 0; i < required.size(); ++i) {
    if (!required[i].is_string()) continue;
    std::string name = required[i].get<std::string>();
    if (name == "KHR_draco_mesh_compression") {
      return gltfError(file, "/extensionsRequired/" + std::to_string(i),
                       "KHR_draco_mesh_compression is not supported (decompress the asset first, e.g. "
                       "gltf-transform copy)");
    }
    bool known = false;
    for (const char* understood : kUnderstood) known = known || name == understood;
    for (const char* prefix : kGeometryUntouched)
      known = known || name.compare(0, std::strlen(prefix), prefix) == 0;
    if (!known)
      warnings->push_back(file + ": /extensionsRequired/" + std::to_string(i) + ": '" + name +
                          "' is not understood; passed through unchanged");
  }
  return Status::success();
}

}  // namespace

Status gltfError(const std::string& file, const std::string& pointer, const std::string& what) {
  return Status::failure(StatusCode::InvalidArgument, file + ": " + pointer + ": " + what);
}

bool getIndex(const Json& object, const char* key, int64_t* out, const std::string& file,
              const std::string& pointer, Status* status) {
  auto found = object.find(key);
  if (found == object.end()) return false;
  double value = -1.0;
  if (found->is_number_unsigned()) {
    uint64_t raw = found->get<uint64_t>();
    value = raw > uint64_t(kMaxSafeInteger) ? -1.0 : double(raw);
  } else if (found->is_number()) {
    value = found->get<double>();
  }
  if (!(value >= 0.0 && value <= double(kMaxSafeInteger) && std::floor(value) == value)) {
    if (status->ok()) *status = gltfError(file, pointer, "not a non-negative integer below 2^53");
    return false;
  }
  *out = int64_t(value);
  return true;
}

Status parseJson(const std::string& file, const uint8_t* text, size_t size, Json* out) {
  Status status = checkDepth(file, text, size);
  if (!status.ok()) return status;
  DomBuilder builder(*out);
  bool parsed = Json::sax_parse(text, text + size, &builder, nlohmann::detail::input_format_t::json, true);
  if (!parsed || builder.is_errored()) {
    *out = Json();
    return gltfError(
        file, "byte " + std::to_string(builder.errorPosition),
        "invalid JSON" + (builder.errorText.empty() ? std::string() : " (" + builder.errorText + ")"));
  }
  return Status::success();
}

Status chargeDecoded(const GltfSource& source, uint64_t bytes, const std::string& pointer) {
  if (bytes > source.decodeBudget - std::min(source.decodeBudget, source.decodedBytes)) {
    return gltfError(source.name, pointer,
                     "decoding " + std::to_string(bytes) + " more bytes would exceed the decode budget of " +
                         std::to_string(source.decodeBudget) + " bytes (" +
                         std::to_string(source.decodedBytes) +
                         " decoded so far; ReadLimits::maxDecodedBytes, lodkit --max-decoded-mb)");
  }
  source.decodedBytes += bytes;
  return Status::success();
}

Status loadGltfSource(const std::string& file, const std::vector<uint8_t>& bytes,
                      const ResourceProvider* resources, GltfSource* source,
                      std::vector<std::string>* warnings) {
  source->name = file;
  ByteSpan jsonText{bytes.data(), bytes.size()};
  ByteSpan binChunk;
  bool isGlb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (isGlb) {
    // GLB layout (glTF 2.0, section 4.4): 12-byte header, then chunks of (length, type, data).
    if (bytes.size() < 20)
      return gltfError(file, "GLB header", "truncated: only " + std::to_string(bytes.size()) + " bytes");
    uint32_t version = readLittle32(bytes.data() + 4), length = readLittle32(bytes.data() + 8);
    if (version != 2)
      return gltfError(file, "GLB header", "version " + std::to_string(version) + ", expected 2");
    if (length != bytes.size()) {
      return gltfError(file, "GLB header",
                       "declares " + std::to_string(length) + " bytes but the file has " +
                           std::to_string(bytes.size()) + (length > bytes.size() ? " (truncated)" : ""));
    }
    uint64_t offset = 12;
    int chunkIndex = 0;
    jsonText = {};
    while (offset < bytes.size()) {
      if (offset + 8 > bytes.size())
        return gltfError(file, "GLB chunk " + std::to_string(chunkIndex), "truncated chunk header");
      uint32_t chunkLength = readLittle32(bytes.data() + offset),
               chunkType = readLittle32(bytes.data() + offset + 4);
      if (offset + 8 + uint64_t(chunkLength) > bytes.size()) {
        return gltfError(file, "GLB chunk " + std::to_string(chunkIndex),
                         "length " + std::to_string(chunkLength) + " runs past the end of the file");
      }
      ByteSpan data{bytes.data() + offset + 8, chunkLength};
      if (chunkIndex == 0 && chunkType != 0x4E4F534Au)
        return gltfError(file, "GLB chunk 0", "first chunk is not JSON");
      if (chunkIndex == 0)
        jsonText = data;
      else if (chunkType == 0x004E4942u && !binChunk.data)
        binChunk = data;
      offset += 8 + uint64_t(chunkLength);
      ++chunkIndex;
    }
    if (!jsonText.data) return gltfError(file, "GLB chunk 0", "missing JSON chunk");
  }
  Status status = parseJson(file, jsonText.data, jsonText.size, &source->document);
  if (!status.ok()) return status;
  const Json& document = source->document;
  if (!document.is_object()) return gltfError(file, "", "the document is not a JSON object");
  if (!document.contains("asset") || !document["asset"].is_object() ||
      !document["asset"].contains("version") || !document["asset"]["version"].is_string()) {
    return gltfError(file, "/asset/version", "missing");
  }
  std::string version = document["asset"]["version"].get<std::string>();
  if (version.compare(0, 2, "2.") != 0)
    return gltfError(file, "/asset/version", "'" + version + "' is not glTF 2.x");
  status = checkRequiredExtensions(file, document, warnings);
  if (!status.ok()) return status;
  status = loadBuffers(file, binChunk, isGlb, resources, source);
  if (!status.ok()) return status;
  if (source->decodeBudget == 0) {
    uint64_t input = bytes.size();
    for (const std::vector<uint8_t>& buffer : source->buffers) input += buffer.size();
    source->decodeBudget = std::min(kMaxDecodedBytes, std::max(uint64_t(64) << 20, 64 * input));
  }
  status = loadViews(file, source);
  if (!status.ok()) return status;
  return loadImages(file, resources, source, warnings);
}

}  // namespace lodkit
