// glTF 2.0 meshes → the neutral asset model (lodkit/asset.h).
#include <cmath>

#include "gltf_source.h"
#include "mesh_repair.h"

namespace lodkit {
namespace {

struct PrimitiveReader {
  const GltfSource& source;
  std::vector<std::string>* warnings;
  std::string pointer;  // "/meshes/m/primitives/p"

  Status accessorOf(const Json& object, const std::string& key, const std::string& where,
                    AccessorData* data) {
    Status status;
    int64_t index = -1;
    getIndex(object, key.c_str(), &index, source.name, where, &status);
    if (!status.ok()) return status;
    if (index < 0) return gltfError(source.name, where, "missing accessor");
    status = readAccessor(source, index, data);
    if (!status.ok()) return Status::failure(status.code, status.message + " (used by " + where + ")");
    return Status::success();
  }

  Status readStream(const Json& attributes, const std::string& semantic, size_t vertexCount, uint32_t width,
                    VertexStream* stream) {
    AccessorData data;
    std::string where = pointer + "/attributes/" + semantic;
    Status status = accessorOf(attributes, semantic, where, &data);
    if (!status.ok()) return status;
    if (data.count != vertexCount) {
      return gltfError(
          source.name, where,
          "count " + std::to_string(data.count) + " differs from POSITION's " + std::to_string(vertexCount));
    }
    if (width != 0 && data.components != width &&
        !(semantic.compare(0, 6, "COLOR_") == 0 && data.components == 3)) {
      return gltfError(
          source.name, where,
          "has " + std::to_string(data.components) + " components, expected " + std::to_string(width));
    }
    // glTF 2.0, section 3.7.2.1: colours and weights are floats or normalized unsigned bytes / shorts;
    // anything else (an unsigned int COLOR_0 read as 1e9) is refused.
    const bool colourOrWeight =
        semantic.compare(0, 6, "COLOR_") == 0 || semantic.compare(0, 8, "WEIGHTS_") == 0;
    if (colourOrWeight && data.componentType != kFloat &&
        !(data.normalized && (data.componentType == kUnsignedByte || data.componentType == kUnsignedShort))) {
      return gltfError(source.name,
                       where + " (accessor componentType " + std::to_string(data.componentType) + ")",
                       "must be float, or normalized unsigned byte or short");
    }
    stream->semantic = semantic;
    stream->width = data.components;
    stream->values = accessorFloats(data);
    return Status::success();
  }

  // Turns strips and fans into lists, drops triangles naming missing vertices (a recoverable input).
  Status triangulate(int mode, const std::vector<uint32_t>& input, size_t vertexCount, Primitive* primitive) {
    std::vector<uint32_t>& out = primitive->indices;
    if (mode == 4) {
      if (input.size() % 3 != 0) {
        warnings->push_back(source.name + ": " + pointer + "/indices: " + std::to_string(input.size() % 3) +
                            " trailing indices of an incomplete triangle dropped");
      }
      out.assign(input.begin(), input.begin() + input.size() / 3 * 3);
    } else {
      for (size_t i = 0; i + 2 < input.size(); ++i) {
        if (mode == 5) {  // strip: every other triangle flips to keep the winding (glTF 2.0, 3.7.2.1)
          uint32_t a = input[i], b = input[i + 1];
          if (i % 2 == 1) std::swap(a, b);
          out.insert(out.end(), {a, b, input[i + 2]});
        } else {  // fan around the first index
          out.insert(out.end(), {input[0], input[i + 1], input[i + 2]});
        }
      }
    }
    size_t triangles = out.size() / 3, kept = 0;
    bool foundBad = false;
    uint32_t firstBad = 0;
    for (size_t t = 0; t < triangles; ++t) {
      bool valid = true;
      for (int c = 0; c < 3; ++c) {
        if (out[3 * t + c] < vertexCount) continue;
        valid = false;
        if (!foundBad) firstBad = out[3 * t + c];
        foundBad = true;
      }
      if (!valid) continue;
      for (int c = 0; c < 3; ++c) out[3 * kept + c] = out[3 * t + c];
      ++kept;
    }
    out.resize(kept * 3);
    if (kept < triangles) {
      std::string reason =
          std::to_string(triangles) + " triangles: they name vertices that do not exist (e.g. index " +
          std::to_string(firstBad) + ", but there are " + std::to_string(vertexCount) + " vertices)";
      if (kept == 0)
        return gltfError(source.name, pointer + "/indices", "all " + reason + "; nothing left to load");
      warnings->push_back(source.name + ": " + pointer + "/indices: dropped " +
                          std::to_string(triangles - kept) + " of " + reason);
    }
    return Status::success();
  }

  Status read(const Json& json, Primitive* primitive) {
    const std::string& file = source.name;
    if (!json.is_object()) return gltfError(file, pointer, "not an object");
    if (json.contains("extensions") && json["extensions"].contains("KHR_draco_mesh_compression")) {
      return gltfError(file, pointer + "/extensions/KHR_draco_mesh_compression",
                       "Draco-compressed geometry is not supported (decompress it first)");
    }
    Status status;
    int64_t mode = 4, material = -1;
    getIndex(json, "mode", &mode, file, pointer + "/mode", &status);
    getIndex(json, "material", &material, file, pointer + "/material", &status);
    if (!status.ok()) return status;
    if (mode > 6) return gltfError(file, pointer + "/mode", "unknown mode " + std::to_string(mode));
    size_t materials = source.document.contains("materials") ? source.document["materials"].size() : 0;
    if (material >= 0 && size_t(material) >= materials)
      return gltfError(file, pointer + "/material", "no such material");
    primitive->material = int(material);
    if (!json.contains("attributes") || !json["attributes"].is_object()) {
      return gltfError(file, pointer + "/attributes", "missing");
    }
    const Json& attributes = json["attributes"];
    if (mode < 4) {
      // Points and lines pass through; their accessors are still checked, since the writer copies them.
      primitive->kind = PrimitiveKind::PassThrough;
      for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        AccessorData data;
        status = accessorOf(attributes, it.key(), pointer + "/attributes/" + it.key(), &data);
        if (!status.ok()) return status;
      }
      if (json.contains("indices")) {
        AccessorData data;
        return accessorOf(json, "indices", pointer + "/indices", &data);
      }
      return Status::success();
    }
    if (!attributes.contains("POSITION")) return gltfError(file, pointer + "/attributes/POSITION", "missing");
    AccessorData positions;
    status = accessorOf(attributes, "POSITION", pointer + "/attributes/POSITION", &positions);
    if (!status.ok()) return status;
    if (positions.components != 3) return gltfError(file, pointer + "/attributes/POSITION", "not a VEC3");
    primitive->positions = accessorFloats(positions);
    size_t vertexCount = positions.count;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
      const std::string& semantic = it.key();
      if (semantic == "POSITION") continue;
      if (semantic.compare(0, 7, "JOINTS_") == 0) {
        AccessorData data;
        status = accessorOf(attributes, semantic, pointer + "/attributes/" + semantic, &data);
        if (!status.ok()) return status;
        if (data.components != 4 || data.count != vertexCount ||
            (data.componentType != kUnsignedByte && data.componentType != kUnsignedShort)) {
          return gltfError(file, pointer + "/attributes/" + semantic,
                           "must be a VEC4 of unsigned bytes or shorts, one per vertex");
        }
        std::vector<uint32_t> values = accessorUnsigned(data);
        primitive->joints.push_back({semantic, std::vector<uint16_t>(values.begin(), values.end())});
        continue;
      }
      uint32_t width = semantic == "NORMAL"                       ? 3
                       : semantic == "TANGENT"                    ? 4
                       : semantic.compare(0, 9, "TEXCOORD_") == 0 ? 2
                       : semantic.compare(0, 6, "COLOR_") == 0    ? 4
                       : semantic.compare(0, 8, "WEIGHTS_") == 0  ? 4
                                                                  : 0;
      VertexStream stream;
      status = readStream(attributes, semantic, vertexCount, width, &stream);
      if (!status.ok()) return status;
      if (stream.width > 4) {
        warnings->push_back(file + ": " + pointer + "/attributes/" + semantic + ": matrix attribute dropped");
        continue;
      }
      primitive->streams.push_back(std::move(stream));
    }
    std::vector<uint32_t> indices;
    if (json.contains("indices")) {
      AccessorData data;
      status = accessorOf(json, "indices", pointer + "/indices", &data);
      if (!status.ok()) return status;
      if (data.components != 1 || data.componentType == kFloat || data.componentType == kByte ||
          data.componentType == kShort) {
        return gltfError(file, pointer + "/indices", "must be a SCALAR of unsigned integers");
      }
      indices = accessorUnsigned(data);
    } else {
      indices.resize(vertexCount);
      for (size_t i = 0; i < vertexCount; ++i) indices[i] = uint32_t(i);
    }
    status = triangulate(int(mode), indices, vertexCount, primitive);
    if (!status.ok()) return status;
    if (json.contains("targets")) {
      const Json& targets = json["targets"];
      if (!targets.is_array()) return gltfError(file, pointer + "/targets", "not an array");
      for (size_t t = 0; t < targets.size(); ++t) {
        MorphTarget target;
        if (!targets[t].is_object())
          return gltfError(file, pointer + "/targets/" + std::to_string(t), "not an object");
        for (auto it = targets[t].begin(); it != targets[t].end(); ++it) {
          VertexStream delta;
          std::string where = pointer + "/targets/" + std::to_string(t) + "/" + it.key();
          AccessorData data;
          status = accessorOf(targets[t], it.key(), where, &data);
          if (!status.ok()) return status;
          if (data.count != vertexCount || data.components != 3) {
            return gltfError(file, where, "must be a VEC3 with one element per vertex");
          }
          delta.semantic = it.key();
          delta.width = 3;
          delta.values = accessorFloats(data);
          target.deltas.push_back(std::move(delta));
        }
        primitive->targets.push_back(std::move(target));
      }
    }
    repairPrimitive(file + ": " + pointer, primitive, warnings);
    return Status::success();
  }
};

}  // namespace

Status readGltfAsset(const std::string& name, const std::vector<uint8_t>& bytes,
                     const ResourceProvider* resources, const ReadLimits& limits, Asset* asset) {
  auto source = std::make_shared<GltfSource>();
  source->decodeBudget = limits.maxDecodedBytes;
  Status status = loadGltfSource(name, bytes, resources, source.get(), &asset->warnings);
  if (!status.ok()) return status;
  const Json& document = source->document;
  asset->format =
      bytes.size() >= 4 && bytes[0] == 'g' && bytes[1] == 'l' && bytes[2] == 'T' && bytes[3] == 'F'
          ? AssetFormat::Glb
          : AssetFormat::Gltf;
  if (document.contains("materials") && document["materials"].is_array()) {
    for (size_t i = 0; i < document["materials"].size(); ++i) {
      const Json& material = document["materials"][i];
      bool named = material.is_object() && material.contains("name") && material["name"].is_string();
      asset->materialNames.push_back(named ? material["name"].get<std::string>()
                                           : "material_" + std::to_string(i));
    }
  }
  if (document.contains("meshes")) {
    const Json& meshes = document["meshes"];
    if (!meshes.is_array()) return gltfError(name, "/meshes", "not an array");
    for (size_t m = 0; m < meshes.size(); ++m) {
      std::string pointer = "/meshes/" + std::to_string(m);
      if (!meshes[m].is_object() || !meshes[m].contains("primitives") ||
          !meshes[m]["primitives"].is_array()) {
        return gltfError(name, pointer + "/primitives", "missing");
      }
      Mesh mesh;
      mesh.sourceMesh = int(m);
      if (meshes[m].contains("name") && meshes[m]["name"].is_string())
        mesh.name = meshes[m]["name"].get<std::string>();
      const Json& primitives = meshes[m]["primitives"];
      for (size_t p = 0; p < primitives.size(); ++p) {
        PrimitiveReader reader{*source, &asset->warnings, pointer + "/primitives/" + std::to_string(p)};
        Primitive primitive;
        primitive.sourcePrimitive = int(p);
        status = reader.read(primitives[p], &primitive);
        if (!status.ok()) return status;
        mesh.primitives.push_back(std::move(primitive));
      }
      asset->meshes.push_back(std::move(mesh));
    }
  }
  asset->gltf = std::move(source);
  return Status::success();
}

}  // namespace lodkit
