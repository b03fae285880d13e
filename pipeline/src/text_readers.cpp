// OBJ and OFF → the neutral asset model. Polygons are fan-triangulated; OBJ texture coordinates are
// flipped to glTF's convention (v down: v_gltf = 1 − v_obj) so every writer sees one convention.
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include "lodkit/asset.h"
#include "mesh_repair.h"

namespace lodkit {
namespace {

Status lineError(const std::string& file, size_t line, const std::string& what) {
  return Status::failure(StatusCode::InvalidArgument, file + ": line " + std::to_string(line) + ": " + what);
}

// Splits the text into lines and whitespace-separated tokens, one line at a time.
class LineScanner {
 public:
  explicit LineScanner(const std::vector<uint8_t>& bytes)
      : text_(reinterpret_cast<const char*>(bytes.data())), size_(bytes.size()) {}
  bool next(std::vector<std::string>* tokens) {
    tokens->clear();
    if (position_ >= size_) return false;
    ++line_;
    size_t end = position_;
    while (end < size_ && text_[end] != '\n') ++end;
    std::string current;
    for (size_t i = position_; i < end; ++i) {
      char c = text_[i];
      if (c == '#') break;
      if (c == ' ' || c == '\t' || c == '\r') {
        if (!current.empty()) tokens->push_back(std::move(current)), current.clear();
      } else {
        current.push_back(c);
      }
    }
    if (!current.empty()) tokens->push_back(std::move(current));
    position_ = end + 1;
    return true;
  }
  size_t line() const { return line_; }

 private:
  const char* text_;
  size_t size_;
  size_t position_ = 0;
  size_t line_ = 0;
};

bool parseFloat(const std::string& token, float* out) {
  char* end = nullptr;
  double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || !std::isfinite(value)) return false;
  *out = float(value);
  return std::isfinite(*out);
}

bool parseInteger(const std::string& token, long long* out) {
  if (token.empty()) return false;
  char* end = nullptr;
  *out = std::strtoll(token.c_str(), &end, 10);
  return *end == '\0';
}

// The corner of an OBJ face: indices into v, vt, vn (-1 = absent).
using ObjCorner = std::array<long long, 3>;

struct ObjBuilder {
  std::vector<float> positions, colors, texcoords, normals;
  bool anyColor = false;
  std::vector<Primitive> primitives;                      // by material id
  std::vector<std::map<ObjCorner, uint32_t>> cornerMaps;  // by material id
  std::vector<std::string> materialNames;
  std::map<std::string, int> materialIds;
  int material = -1;

  int useMaterial(const std::string& name) {
    auto found = materialIds.find(name);
    if (found != materialIds.end()) return found->second;
    int id = int(materialNames.size());
    materialNames.push_back(name);
    materialIds[name] = id;
    return id;
  }
};

Status readObj(const std::string& file, const std::vector<uint8_t>& bytes, Asset* asset) {
  ObjBuilder obj;
  LineScanner scanner(bytes);
  std::vector<std::string> tokens;
  std::vector<ObjCorner> face;
  bool anyTexcoord = false, anyNormal = false;
  size_t missingTexcoord = 0, missingNormal = 0;
  while (scanner.next(&tokens)) {
    if (tokens.empty()) continue;
    const std::string& keyword = tokens[0];
    size_t line = scanner.line();
    if (keyword == "v" || keyword == "vn" || keyword == "vt") {
      size_t needed = keyword == "vt" ? 2 : 3;
      if (tokens.size() < needed + 1)
        return lineError(file, line, "'" + keyword + "' needs " + std::to_string(needed) + " numbers");
      float values[6] = {0, 0, 0, 1, 1, 1};
      size_t count = std::min<size_t>(tokens.size() - 1, keyword == "v" ? 6 : needed);
      for (size_t i = 0; i < count; ++i) {
        if (!parseFloat(tokens[i + 1], &values[i]))
          return lineError(file, line, "'" + tokens[i + 1] + "' is not a finite number");
      }
      if (keyword == "v") {
        obj.positions.insert(obj.positions.end(), values, values + 3);
        obj.colors.insert(obj.colors.end(), values + 3, values + 6);
        obj.anyColor = obj.anyColor || count == 6;
      } else if (keyword == "vt") {
        obj.texcoords.insert(obj.texcoords.end(), {values[0], 1.0f - values[1]});
      } else {
        obj.normals.insert(obj.normals.end(), values, values + 3);
      }
    } else if (keyword == "usemtl") {
      obj.material = obj.useMaterial(tokens.size() > 1 ? tokens[1] : "default");
    } else if (keyword == "f") {
      if (tokens.size() < 4) return lineError(file, line, "a face needs at least 3 corners");
      face.clear();
      for (size_t i = 1; i < tokens.size(); ++i) {
        ObjCorner corner = {-1, -1, -1};
        const size_t counts[3] = {obj.positions.size() / 3, obj.texcoords.size() / 2, obj.normals.size() / 3};
        size_t start = 0;
        for (int part = 0; part < 3 && start <= tokens[i].size(); ++part) {
          size_t slash = tokens[i].find('/', start);
          std::string piece =
              tokens[i].substr(start, slash == std::string::npos ? std::string::npos : slash - start);
          start = slash == std::string::npos ? tokens[i].size() + 1 : slash + 1;
          if (piece.empty()) {
            if (part == 0) return lineError(file, line, "corner '" + tokens[i] + "' has no vertex index");
            continue;
          }
          long long index = 0;
          if (!parseInteger(piece, &index) || index == 0)
            return lineError(file, line, "bad index '" + piece + "'");
          long long resolved = index > 0 ? index - 1 : (long long)counts[part] + index;  // negative: relative
          if (resolved < 0 || resolved >= (long long)counts[part]) {
            static const char* const kNames[3] = {"vertex", "texture coordinate", "normal"};
            return lineError(file, line,
                             std::string(kNames[part]) + " index " + piece + " but only " +
                                 std::to_string(counts[part]) + " defined so far");
          }
          corner[part] = resolved;
        }
        anyTexcoord = anyTexcoord || corner[1] >= 0;
        anyNormal = anyNormal || corner[2] >= 0;
        missingTexcoord += corner[1] < 0;
        missingNormal += corner[2] < 0;
        face.push_back(corner);
      }
      if (obj.material < 0) obj.material = obj.useMaterial("default");
      if (obj.primitives.size() <= size_t(obj.material)) {
        obj.primitives.resize(size_t(obj.material) + 1);
        obj.cornerMaps.resize(size_t(obj.material) + 1);
      }
      Primitive& primitive = obj.primitives[size_t(obj.material)];
      std::map<ObjCorner, uint32_t>& corners = obj.cornerMaps[size_t(obj.material)];
      std::vector<uint32_t> vertexOfCorner;
      for (const ObjCorner& corner : face) {
        auto found = corners.find(corner);
        if (found == corners.end()) found = corners.emplace(corner, uint32_t(corners.size())).first;
        vertexOfCorner.push_back(found->second);
      }
      for (size_t i = 1; i + 1 < vertexOfCorner.size(); ++i) {
        primitive.indices.insert(primitive.indices.end(),
                                 {vertexOfCorner[0], vertexOfCorner[i], vertexOfCorner[i + 1]});
      }
    }
  }
  if (obj.primitives.empty()) return lineError(file, scanner.line(), "no faces");
  for (size_t m = 0; m < obj.primitives.size(); ++m) {
    Primitive& primitive = obj.primitives[m];
    if (primitive.indices.empty()) continue;
    primitive.material = int(m);
    size_t count = obj.cornerMaps[m].size();
    primitive.positions.resize(count * 3);
    VertexStream normal{"NORMAL", 3, std::vector<float>(count * 3, 0.0f)};
    VertexStream texcoord{"TEXCOORD_0", 2, std::vector<float>(count * 2, 0.0f)};
    VertexStream color{"COLOR_0", 3, std::vector<float>(count * 3, 1.0f)};
    for (const auto& entry : obj.cornerMaps[m]) {
      const ObjCorner& corner = entry.first;
      uint32_t v = entry.second;
      for (int k = 0; k < 3; ++k) {
        primitive.positions[3 * v + k] = obj.positions[3 * corner[0] + k];
        color.values[3 * v + k] = std::min(std::max(obj.colors[3 * corner[0] + k], 0.0f), 1.0f);
        if (corner[2] >= 0) normal.values[3 * v + k] = obj.normals[3 * corner[2] + k];
      }
      if (corner[1] >= 0)
        for (int k = 0; k < 2; ++k) texcoord.values[2 * v + k] = obj.texcoords[2 * corner[1] + k];
    }
    if (anyNormal) primitive.streams.push_back(std::move(normal));
    if (anyTexcoord) primitive.streams.push_back(std::move(texcoord));
    if (obj.anyColor) primitive.streams.push_back(std::move(color));
    repairPrimitive(file + ": material '" + obj.materialNames[m] + "'", &primitive, &asset->warnings);
  }
  if (anyTexcoord && missingTexcoord) {
    asset->warnings.push_back(file + ": " + std::to_string(missingTexcoord) +
                              " face corners without vt got (0, 0)");
  }
  if (anyNormal && missingNormal) {
    asset->warnings.push_back(file + ": " + std::to_string(missingNormal) +
                              " face corners without vn got face normals");
  }
  Mesh mesh;
  mesh.name = "mesh";
  for (Primitive& primitive : obj.primitives) {
    if (!primitive.indices.empty()) mesh.primitives.push_back(std::move(primitive));
  }
  asset->meshes.push_back(std::move(mesh));
  asset->materialNames = obj.materialNames;
  asset->format = AssetFormat::Obj;
  return Status::success();
}

Status readOff(const std::string& file, const std::vector<uint8_t>& bytes, Asset* asset) {
  LineScanner scanner(bytes);
  std::vector<std::string> all, tokens;
  std::vector<size_t> lineOf;
  while (scanner.next(&tokens)) {
    for (std::string& token : tokens) all.push_back(std::move(token)), lineOf.push_back(scanner.line());
  }
  size_t cursor = 0;
  if (all.empty() || (all[0] != "OFF" && all[0] != "COFF")) return lineError(file, 1, "missing OFF header");
  bool colored = all[0] == "COFF";
  ++cursor;
  long long counts[3];
  for (long long& count : counts) {
    if (cursor >= all.size() || !parseInteger(all[cursor], &count) || count < 0 || count > (1LL << 40)) {
      return lineError(file, cursor < lineOf.size() ? lineOf[cursor] : scanner.line(),
                       "bad vertex/face/edge counts");
    }
    ++cursor;
  }
  // Each vertex needs at least 3 tokens and each face 4: counts beyond the file's size are lies.
  if (uint64_t(counts[0]) * 3 + uint64_t(counts[1]) * 4 > all.size()) {
    return lineError(file, lineOf[1], "declares more vertices and faces than the file holds (truncated?)");
  }
  Primitive primitive;
  primitive.material = 0;
  VertexStream color{"COLOR_0", 4, {}};
  for (long long v = 0; v < counts[0]; ++v) {
    size_t width = colored ? 7 : 3;
    if (cursor + width > all.size()) return lineError(file, scanner.line(), "truncated vertex list");
    float values[7];
    for (size_t k = 0; k < width; ++k) {
      if (!parseFloat(all[cursor + k], &values[k])) {
        return lineError(file, lineOf[cursor + k], "'" + all[cursor + k] + "' is not a finite number");
      }
    }
    primitive.positions.insert(primitive.positions.end(), values, values + 3);
    if (colored) {
      // COFF colours are 0..255 integers or 0..1 floats; either way they end up in [0, 1].
      for (size_t k = 3; k < 7; ++k)
        color.values.push_back(std::min(values[k] > 1.0f ? values[k] / 255.0f : values[k], 1.0f));
    }
    cursor += width;
  }
  for (long long f = 0; f < counts[1]; ++f) {
    long long corners = 0;
    if (cursor >= all.size() || !parseInteger(all[cursor], &corners) || corners < 3 ||
        cursor + 1 + size_t(corners) > all.size()) {
      return lineError(file, cursor < lineOf.size() ? lineOf[cursor] : scanner.line(),
                       "bad face " + std::to_string(f));
    }
    size_t line = lineOf[cursor];
    std::vector<uint32_t> face;
    for (long long c = 0; c < corners; ++c) {
      long long index = -1;
      if (!parseInteger(all[cursor + 1 + size_t(c)], &index) || index < 0 || index >= counts[0]) {
        return lineError(file, line,
                         "face " + std::to_string(f) + " names vertex " + all[cursor + 1 + size_t(c)] +
                             " but there are " + std::to_string(counts[0]));
      }
      face.push_back(uint32_t(index));
    }
    for (size_t i = 1; i + 1 < face.size(); ++i)
      primitive.indices.insert(primitive.indices.end(), {face[0], face[i], face[i + 1]});
    cursor += 1 + size_t(corners);
    // Skip an optional per-face colour: the rest of that line.
    while (cursor < all.size() && lineOf[cursor] == line) ++cursor;
  }
  if (primitive.indices.empty()) return lineError(file, scanner.line(), "no faces");
  if (colored) primitive.streams.push_back(std::move(color));
  Mesh mesh;
  mesh.name = "mesh";
  mesh.primitives.push_back(std::move(primitive));
  asset->meshes.push_back(std::move(mesh));
  asset->materialNames = {"default"};
  asset->format = AssetFormat::Off;
  return Status::success();
}

bool endsWith(const std::string& name, const char* suffix) {
  size_t length = std::strlen(suffix);
  if (name.size() < length) return false;
  for (size_t i = 0; i < length; ++i) {
    if (std::tolower(uint8_t(name[name.size() - length + i])) != suffix[i]) return false;
  }
  return true;
}

}  // namespace

Status readGltfAsset(const std::string& name, const std::vector<uint8_t>& bytes,
                     const ResourceProvider* resources, const ReadLimits& limits, Asset* asset);

const VertexStream* Primitive::findStream(const std::string& semantic) const {
  for (const VertexStream& stream : streams)
    if (stream.semantic == semantic) return &stream;
  return nullptr;
}

size_t Mesh::triangleCount() const {
  size_t total = 0;
  for (const Primitive& primitive : primitives) total += primitive.triangleCount();
  return total;
}

Status readAsset(const std::string& name, const std::vector<uint8_t>& bytes,
                 const ResourceProvider* resources, Asset* asset, const ReadLimits& limits) {
  *asset = Asset();
  asset->sourceName = name;
  bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  Status status;
  if (glb || endsWith(name, ".gltf") || endsWith(name, ".glb")) {
    status = readGltfAsset(name, bytes, resources, limits, asset);
  } else if (endsWith(name, ".obj")) {
    status = readObj(name, bytes, asset);
  } else if (endsWith(name, ".off")) {
    status = readOff(name, bytes, asset);
  } else {
    status = Status::failure(StatusCode::InvalidArgument,
                             name + ": unknown format (expected .gltf, .glb, .obj or .off)");
  }
  if (!status.ok()) {
    *asset = Asset();
    asset->sourceName = name;
  }
  return status;
}

Status readAssetFile(const std::string& path, Asset* asset, const ReadLimits& limits) {
  std::vector<uint8_t> bytes;
  Status status = readWholeFile(path, kMaxResourceBytes, &bytes);
  if (!status.ok()) {
    *asset = Asset();
    return status;
  }
  size_t slash = path.rfind('/');
  std::string folder = slash == std::string::npos ? "." : path.substr(0, slash);
  std::unique_ptr<ResourceProvider> resources = makeFolderResources(folder);
  return readAsset(path, bytes, resources.get(), asset, limits);
}

}  // namespace lodkit
