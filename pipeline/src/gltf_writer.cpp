// glTF/GLB output: the input document with its meshes replaced and its binary data repacked
// (see lodkit/writers.h for what is kept and how).
#include <cmath>
#include <cstring>
#include <map>

#include "gltf_source.h"
#include "image_output.h"
#include "lodkit/writers.h"

namespace lodkit {
namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::string base64Encode(const std::vector<uint8_t>& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t chunk = uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= bytes[i + 2];
    out.push_back(kAlphabet[(chunk >> 18) & 63]);
    out.push_back(kAlphabet[(chunk >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=');
  }
  return out;
}

const char* typeOf(uint32_t components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    case 4:
      return "VEC4";
    case 9:
      return "MAT3";
    case 16:
      return "MAT4";
  }
  return "SCALAR";
}

// Collects the new buffer, bufferViews and accessors.
class BinaryBuilder {
 public:
  Json views = Json::array();
  Json accessors = Json::array();
  std::vector<uint8_t> bytes;

  int addView(const uint8_t* data, size_t size, int target, size_t stride) {
    while (bytes.size() % 4) bytes.push_back(0);
    Json view = {{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", size}};
    if (target) view["target"] = target;
    if (stride) view["byteStride"] = stride;
    bytes.insert(bytes.end(), data, data + size);
    views.push_back(std::move(view));
    return int(views.size()) - 1;
  }

  int addFloats(const std::vector<float>& values, uint32_t width, bool bounds) {
    size_t count = values.size() / width;
    int view = addView(reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(float),
                       kArrayBuffer, 0);
    Json accessor = {
        {"bufferView", view}, {"componentType", kFloat}, {"count", count}, {"type", typeOf(width)}};
    if (bounds) {
      Json lo = Json::array(), hi = Json::array();
      for (uint32_t k = 0; k < width; ++k) {
        float minimum = INFINITY, maximum = -INFINITY;
        for (size_t v = 0; v < count; ++v) {
          minimum = std::min(minimum, values[v * width + k]);
          maximum = std::max(maximum, values[v * width + k]);
        }
        lo.push_back(double(minimum));
        hi.push_back(double(maximum));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    accessors.push_back(std::move(accessor));
    return int(accessors.size()) - 1;
  }

  int addJoints(const std::vector<uint16_t>& values) {
    int view = addView(reinterpret_cast<const uint8_t*>(values.data()), values.size() * 2, kArrayBuffer, 0);
    accessors.push_back({{"bufferView", view},
                         {"componentType", kUnsignedShort},
                         {"count", values.size() / 4},
                         {"type", "VEC4"}});
    return int(accessors.size()) - 1;
  }

  int addIndices(const std::vector<uint32_t>& indices, size_t vertexCount) {
    int view;
    int componentType;
    if (vertexCount <= 65535) {
      std::vector<uint16_t> narrow(indices.begin(), indices.end());
      view =
          addView(reinterpret_cast<const uint8_t*>(narrow.data()), narrow.size() * 2, kElementArrayBuffer, 0);
      componentType = kUnsignedShort;
    } else {
      view = addView(reinterpret_cast<const uint8_t*>(indices.data()), indices.size() * 4,
                     kElementArrayBuffer, 0);
      componentType = kUnsignedInt;
    }
    accessors.push_back({{"bufferView", view},
                         {"componentType", componentType},
                         {"count", indices.size()},
                         {"type", "SCALAR"}});
    return int(accessors.size()) - 1;
  }
};

struct PrimitiveAccessors {
  Json attributes = Json::object();
  Json targets = Json::array();
};

PrimitiveAccessors writeVertices(const Primitive& primitive, BinaryBuilder* builder) {
  PrimitiveAccessors out;
  out.attributes["POSITION"] = builder->addFloats(primitive.positions, 3, true);
  for (const VertexStream& stream : primitive.streams)
    out.attributes[stream.semantic] = builder->addFloats(stream.values, stream.width, false);
  for (const JointStream& joints : primitive.joints)
    out.attributes[joints.semantic] = builder->addJoints(joints.values);
  for (const MorphTarget& target : primitive.targets) {
    Json deltas = Json::object();
    for (const VertexStream& delta : target.deltas) {
      deltas[delta.semantic] = builder->addFloats(delta.values, delta.width, delta.semantic == "POSITION");
    }
    out.targets.push_back(std::move(deltas));
  }
  return out;
}

struct Writer {
  const Asset& asset;
  const GltfSource* source;
  Json document;
  BinaryBuilder builder;
  std::map<int64_t, int> keptAccessors;  // old index → new index
  bool keptQuantized = false;

  // Copies an accessor that no simplified mesh owns, densely, into the new buffer.
  Status keep(int64_t index, bool vertexAttribute, int* newIndex) {
    auto found = keptAccessors.find(index);
    if (found != keptAccessors.end()) return *newIndex = found->second, Status::success();
    AccessorData data;
    Status status = readAccessor(*source, index, &data);
    if (!status.ok()) return status;
    Json accessor = source->document["accessors"][size_t(index)];
    accessor.erase("sparse");
    accessor.erase("byteOffset");
    size_t stride = 0;
    std::vector<uint8_t> bytes = data.bytes;
    if (vertexAttribute && data.elementSize % 4 != 0) {
      // Vertex attribute strides must be multiples of 4 (glTF 2.0, section 3.6.2.4).
      stride = (data.elementSize + 3) / 4 * 4;
      bytes.assign(data.count * stride, 0);
      for (size_t e = 0; e < data.count; ++e)
        std::memcpy(&bytes[e * stride], &data.bytes[e * data.elementSize], data.elementSize);
    }
    accessor["bufferView"] =
        builder.addView(bytes.data(), bytes.size(), vertexAttribute ? kArrayBuffer : 0, stride);
    keptQuantized = keptQuantized || (vertexAttribute && data.componentType != kFloat);
    builder.accessors.push_back(std::move(accessor));
    *newIndex = int(builder.accessors.size()) - 1;
    keptAccessors[index] = *newIndex;
    return Status::success();
  }

  Status keepField(Json* object, const char* key, bool vertexAttribute) {
    if (!object->is_object() || !object->contains(key) || !(*object)[key].is_number_integer())
      return Status::success();
    int newIndex = -1;
    Status status = keep((*object)[key].get<int64_t>(), vertexAttribute, &newIndex);
    if (status.ok()) (*object)[key] = newIndex;
    return status;
  }

  Status keepAll(Json* object, bool vertexAttribute) {
    if (!object->is_object()) return Status::success();
    for (auto it = object->begin(); it != object->end(); ++it) {
      if (!it.value().is_number_integer()) continue;
      int newIndex = -1;
      Status status = keep(it.value().get<int64_t>(), vertexAttribute, &newIndex);
      if (!status.ok()) return status;
      it.value() = newIndex;
    }
    return Status::success();
  }

  Status keepPassThrough(Json* primitive) {
    Status status = keepAll(&(*primitive)["attributes"], true);
    if (status.ok()) status = keepField(primitive, "indices", false);
    if (status.ok() && primitive->contains("targets") && (*primitive)["targets"].is_array()) {
      for (Json& target : (*primitive)["targets"]) {
        status = keepAll(&target, true);
        if (!status.ok()) break;
      }
    }
    return status;
  }

  Status copyNonMeshAccessors() {
    Json& doc = document;
    if (doc.contains("skins") && doc["skins"].is_array()) {
      for (Json& skin : doc["skins"]) {
        Status status = keepField(&skin, "inverseBindMatrices", false);
        if (!status.ok()) return status;
      }
    }
    if (doc.contains("animations") && doc["animations"].is_array()) {
      for (Json& animation : doc["animations"]) {
        if (!animation.is_object() || !animation.contains("samplers") || !animation["samplers"].is_array())
          continue;
        for (Json& sampler : animation["samplers"]) {
          Status status = keepField(&sampler, "input", false);
          if (status.ok()) status = keepField(&sampler, "output", false);
          if (!status.ok()) return status;
        }
      }
    }
    if (doc.contains("nodes") && doc["nodes"].is_array()) {
      for (Json& node : doc["nodes"]) {
        if (!node.is_object() || !node.contains("extensions")) continue;
        Json& extensions = node["extensions"];
        if (extensions.is_object() && extensions.contains("EXT_mesh_gpu_instancing") &&
            extensions["EXT_mesh_gpu_instancing"].is_object() &&
            extensions["EXT_mesh_gpu_instancing"].contains("attributes")) {
          Status status = keepAll(&extensions["EXT_mesh_gpu_instancing"]["attributes"], false);
          if (!status.ok()) return status;
        }
      }
    }
    return Status::success();
  }

  // Each image where the plan puts it: a bufferView with its mimeType, or a side file's URI; images
  // the plan leaves out are removed with the textures using them.
  void placeImages(const ImageOutputPlan& plan) {
    if (!document.contains("images") || !document["images"].is_array()) return;
    for (size_t i = 0; i < plan.images.size() && i < document["images"].size(); ++i) {
      Json& image = document["images"][i];
      const ImageOutput& output = plan.images[i];
      if (output.destination == ImageDestination::Embedded) {
        image.erase("uri");
        image["bufferView"] = builder.addView(output.bytes.data(), output.bytes.size(), 0, 0);
        image["mimeType"] = output.mimeType;
      } else if (output.destination == ImageDestination::SideFile) {
        image.erase("bufferView");
        image["uri"] = output.uri;
        if (output.mimeType.empty())
          image.erase("mimeType");
        else
          image["mimeType"] = output.mimeType;
      }
    }
    removeDroppedImages(plan.images, &document);
  }

  // The JSON of one level's mesh: the source mesh's object (name, weights, extras) with new primitives.
  Json levelMesh(const Mesh& level, const Json& sourceMesh, const std::vector<Json>& passThrough,
                 const std::vector<PrimitiveAccessors>* shared) {
    Json mesh = sourceMesh.is_object() ? sourceMesh : Json::object();
    Json primitives = Json::array();
    for (size_t p = 0; p < level.primitives.size(); ++p) {
      const Primitive& primitive = level.primitives[p];
      if (primitive.kind != PrimitiveKind::Triangles) {
        if (p < passThrough.size() && !passThrough[p].is_null()) primitives.push_back(passThrough[p]);
        continue;
      }
      if (primitive.indices.empty()) continue;
      Json json = Json::object();
      if (mesh.contains("primitives") && mesh["primitives"].is_array() && primitive.sourcePrimitive >= 0 &&
          size_t(primitive.sourcePrimitive) < mesh["primitives"].size()) {
        json = mesh["primitives"][size_t(primitive.sourcePrimitive)];
      }
      if (json.contains("extensions") && json["extensions"].is_object()) {
        json["extensions"].erase("KHR_draco_mesh_compression");
        if (json["extensions"].empty()) json.erase("extensions");
      }
      PrimitiveAccessors accessors = shared ? (*shared)[p] : writeVertices(primitive, &builder);
      json["attributes"] = accessors.attributes;
      if (accessors.targets.empty())
        json.erase("targets");
      else
        json["targets"] = accessors.targets;
      json["indices"] = builder.addIndices(primitive.indices, primitive.vertexCount());
      json["mode"] = 4;
      if (primitive.material >= 0) json["material"] = primitive.material;
      primitives.push_back(std::move(json));
    }
    mesh["primitives"] = std::move(primitives);
    return mesh;
  }
};

void removeExtension(Json* document, const char* list, const std::string& name) {
  if (!document->contains(list) || !(*document)[list].is_array()) return;
  Json kept = Json::array();
  for (const Json& entry : (*document)[list])
    if (!(entry.is_string() && entry.get<std::string>() == name)) kept.push_back(entry);
  if (kept.empty())
    document->erase(list);
  else
    (*document)[list] = kept;
}

void addExtension(Json* document, const char* list, const std::string& name) {
  if (!document->contains(list) || !(*document)[list].is_array()) (*document)[list] = Json::array();
  for (const Json& entry : (*document)[list])
    if (entry.is_string() && entry.get<std::string>() == name) return;
  (*document)[list].push_back(name);
}

// The morph target count of node `node`'s mesh if every primitive of it has that many (> 0), else 0.
size_t morphTargetCount(const Json& document, int64_t node) {
  const Json& nodes = document["nodes"];
  if (node < 0 || size_t(node) >= nodes.size() || !nodes[size_t(node)].contains("mesh")) return 0;
  const Json& mesh = nodes[size_t(node)]["mesh"];
  if (!mesh.is_number_integer() || mesh.get<int64_t>() < 0 ||
      size_t(mesh.get<int64_t>()) >= document["meshes"].size())
    return 0;
  const Json& primitives = document["meshes"][size_t(mesh.get<int64_t>())]["primitives"];
  size_t count = 0;
  for (size_t p = 0; p < primitives.size(); ++p) {
    const Json& targets = primitives[p].contains("targets") ? primitives[p]["targets"] : Json::array();
    if (!targets.is_array() || targets.empty() || (p > 0 && targets.size() != count)) return 0;
    count = targets.size();
  }
  return count;
}

// A morph-weight channel animating a host node animates each of its LOD nodes too: the channel is
// repeated with the LOD node as target, sharing the sampler. Only onto LOD meshes with the host's
// number of targets (the sampler's output holds that many weights per key); the chain keeps every
// target on every level, so a skipped node means a level lost them, and is reported.
void duplicateWeightChannels(const std::map<size_t, std::vector<size_t>>& lodNodesOfHost,
                             const std::string& file, Json* document, std::vector<std::string>* warnings) {
  if (lodNodesOfHost.empty() || !document->contains("animations") || !(*document)["animations"].is_array())
    return;
  Json& animations = (*document)["animations"];
  for (size_t a = 0; a < animations.size(); ++a) {
    if (!animations[a].is_object() || !animations[a].contains("channels") ||
        !animations[a]["channels"].is_array())
      continue;
    Json& channels = animations[a]["channels"];
    const size_t originalChannels = channels.size();
    for (size_t c = 0; c < originalChannels; ++c) {
      const Json channel = channels[c];
      if (!channel.is_object() || !channel.contains("target") || !channel["target"].is_object()) continue;
      const Json& target = channel["target"];
      const bool weights = target.contains("path") && target["path"].is_string() &&
                           target["path"].get<std::string>() == "weights";
      if (!weights || !target.contains("node") || !target["node"].is_number_integer()) continue;
      const int64_t host = target["node"].get<int64_t>();
      auto lodNodes = host >= 0 ? lodNodesOfHost.find(size_t(host)) : lodNodesOfHost.end();
      if (lodNodes == lodNodesOfHost.end()) continue;
      const size_t hostTargets = morphTargetCount(*document, host);
      for (size_t lodNode : lodNodes->second) {
        if (hostTargets == 0 || morphTargetCount(*document, int64_t(lodNode)) != hostTargets) {
          warnings->push_back(file + ": /animations/" + std::to_string(a) + "/channels/" + std::to_string(c) +
                              ": morph weights not copied to LOD node " + std::to_string(lodNode) +
                              " (its mesh does not have the host's morph targets)");
          continue;
        }
        Json copy = channel;
        copy["target"]["node"] = lodNode;
        channels.push_back(std::move(copy));
      }
    }
  }
}

Json synthesizedDocument(const Asset& asset) {
  Json document = {{"asset", {{"version", "2.0"}, {"generator", "lodkit"}}}, {"scene", 0}};
  Json nodes = Json::array(), meshes = Json::array(), roots = Json::array();
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    nodes.push_back({{"mesh", m}, {"name", asset.meshes[m].name}});
    meshes.push_back({{"name", asset.meshes[m].name}, {"primitives", Json::array()}});
    roots.push_back(m);
  }
  document["scenes"] = Json::array({{{"nodes", roots}}});
  document["nodes"] = nodes;
  document["meshes"] = meshes;
  Json materials = Json::array();
  for (const std::string& name : asset.materialNames) {
    materials.push_back({{"name", name}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}});
  }
  if (!materials.empty()) document["materials"] = materials;
  return document;
}

}  // namespace

Status writeGltfAsset(const Asset& asset, const std::vector<MeshLods>& lods, LodLayout layout, bool binary,
                      bool sideFiles, const std::string& outputName, WrittenAsset* written) {
  Writer writer{
      asset, asset.gltf.get(), asset.gltf ? asset.gltf->document : synthesizedDocument(asset), {}, {}, false};
  Json& document = writer.document;
  Status status = writer.source ? writer.copyNonMeshAccessors() : Status::success();
  if (!status.ok()) return status;
  *written = WrittenAsset();
  if (writer.source) {
    const ImageContainer container = !sideFiles ? ImageContainer::OneFile
                                     : binary   ? ImageContainer::Glb
                                                : ImageContainer::GltfWithSideFiles;
    ImageOutputPlan plan = planImageOutputs(*writer.source, container, outputName);
    writer.placeImages(plan);
    written->sideFiles = std::move(plan.sideFiles);
    written->warnings = std::move(plan.warnings);
  }
  std::vector<uint8_t>* out = &written->bytes;
  if (!document.contains("meshes")) document["meshes"] = Json::array();
  Json& meshes = document["meshes"];
  size_t originalMeshCount = meshes.size();
  // Per source mesh, per written level: the JSON mesh and the chain level it holds (a level left with
  // no triangles is not written).
  std::vector<std::vector<std::pair<int, size_t>>> levelMeshIndex(originalMeshCount);
  std::map<int, const MeshLods*> chainOf;
  for (const MeshLods& chain : lods)
    chainOf[asset.meshes[size_t(chain.mesh)].sourceMesh >= 0 ? asset.meshes[size_t(chain.mesh)].sourceMesh
                                                             : chain.mesh] = &chain;
  for (size_t m = 0; m < originalMeshCount; ++m) {
    Json sourceMesh = meshes[m];
    // Pass-through primitives (points, lines) keep their JSON with accessors copied.
    std::vector<Json> passThrough;
    if (writer.source && sourceMesh.contains("primitives") && sourceMesh["primitives"].is_array()) {
      for (Json primitive : sourceMesh["primitives"]) {
        int64_t mode = primitive.contains("mode") && primitive["mode"].is_number_integer()
                           ? primitive["mode"].get<int64_t>()
                           : 4;
        if (mode < 4) {
          status = writer.keepPassThrough(&primitive);
          if (!status.ok()) return status;
          passThrough.push_back(primitive);
        } else {
          passThrough.push_back(Json());
        }
      }
    }
    auto found = chainOf.find(int(m));
    if (found == chainOf.end()) {
      // Not simplified: the asset's own primitives are written again (triangles as read, points and
      // lines passed through), so nothing is lost.
      const Mesh* own = m < asset.meshes.size() ? &asset.meshes[m] : nullptr;
      meshes[m] = own ? writer.levelMesh(*own, sourceMesh, passThrough, nullptr) : sourceMesh;
      levelMeshIndex[m] = {{int(m), 0}};
      continue;
    }
    const MeshLods& chain = *found->second;
    std::vector<PrimitiveAccessors> shared;
    for (size_t level = 0; level < chain.levels.size(); ++level) {
      const Mesh& mesh = chain.levels[level];
      // A level that removed nothing (an error bound no collapse fits under) repeats the one before.
      if (level > 0 && !levelMeshIndex[m].empty() &&
          chain.reports[level].triangles == chain.reports[levelMeshIndex[m].back().second].triangles) {
        continue;
      }
      const std::vector<PrimitiveAccessors>* sharedAccessors = nullptr;
      if (layout == LodLayout::SharedVertices) {
        if (level == 0) {
          for (const Primitive& primitive : mesh.primitives) {
            shared.push_back(primitive.kind == PrimitiveKind::Triangles && !primitive.indices.empty()
                                 ? writeVertices(primitive, &writer.builder)
                                 : PrimitiveAccessors());
          }
        }
        sharedAccessors = &shared;
      }
      Json json = writer.levelMesh(mesh, sourceMesh, passThrough, sharedAccessors);
      if (json["primitives"].empty()) {
        if (level == 0)
          return Status::failure(StatusCode::EmptyMesh, asset.sourceName + ": /meshes/" + std::to_string(m) +
                                                            ": simplified to nothing");
        continue;  // a level with no triangles left is not written
      }
      if (level > 0) {
        if (json.contains("name") && json["name"].is_string())
          json["name"] = json["name"].get<std::string>() + "_LOD" + std::to_string(level);
        meshes.push_back(std::move(json));
        levelMeshIndex[m].push_back({int(meshes.size()) - 1, level});
      } else {
        meshes[m] = std::move(json);
        levelMeshIndex[m].push_back({int(m), level});
      }
    }
  }
  // Nodes: each node showing a chained mesh gets one extra node per coarser level.
  bool usedLod = false;
  std::map<size_t, std::vector<size_t>> lodNodesOfHost;
  if (document.contains("nodes") && document["nodes"].is_array()) {
    Json& nodes = document["nodes"];
    size_t originalNodes = nodes.size();
    for (size_t n = 0; n < originalNodes; ++n) {
      if (!nodes[n].is_object() || !nodes[n].contains("mesh") || !nodes[n]["mesh"].is_number_integer())
        continue;
      int64_t m = nodes[n]["mesh"].get<int64_t>();
      if (m < 0 || size_t(m) >= originalMeshCount || levelMeshIndex[size_t(m)].size() < 2) continue;
      Json& host = nodes[n];
      // Never overwrite foreign extras or extensions that are not objects (the spec allows any extras).
      if ((host.contains("extras") && !host["extras"].is_object()) ||
          (host.contains("extensions") && !host["extensions"].is_object())) {
        continue;
      }
      const MeshLods& chain = *chainOf[int(m)];
      const std::vector<std::pair<int, size_t>>& written = levelMeshIndex[size_t(m)];
      std::string name = host.contains("name") && host["name"].is_string() ? host["name"].get<std::string>()
                                                                           : "node" + std::to_string(n);
      Json lodNode = host;
      lodNode.erase("children");
      lodNode.erase("extras");
      if (lodNode.contains("extensions")) lodNode["extensions"].erase("MSFT_lod");
      if (lodNode.contains("extensions") && lodNode["extensions"].empty()) lodNode.erase("extensions");
      Json ids = Json::array(), coverage = Json::array(), listing = Json::array();
      for (size_t i = 0; i < written.size(); ++i) {
        // Entry i is shown until the next written level's threshold (see lod_chain.cpp).
        coverage.push_back(i + 1 < written.size() ? chain.reports[written[i + 1].second - 1].screenCoverage
                                                  : 0.0);
        if (i == 0) continue;
        lodNode["mesh"] = written[i].first;
        lodNode["name"] = name + "_LOD" + std::to_string(written[i].second);
        nodes.push_back(lodNode);
        ids.push_back(nodes.size() - 1);
        lodNodesOfHost[n].push_back(nodes.size() - 1);
        const LevelReport& report = chain.reports[written[i].second];
        listing.push_back({{"node", nodes.size() - 1},
                           {"level", written[i].second},
                           {"triangles", report.triangles},
                           {"maxError", report.maxError},
                           {"screenCoverage", coverage[i - 1]}});
      }
      Json& hostNode = nodes[n];  // push_back may have moved the array
      if (layout == LodLayout::Nodes) {
        hostNode["extras"]["lodkit_lods"] = listing;
      } else {
        hostNode["extensions"]["MSFT_lod"] = {{"ids", ids}};
        hostNode["extras"]["MSFT_screencoverage"] = coverage;
        usedLod = true;
      }
    }
  }
  duplicateWeightChannels(lodNodesOfHost, asset.sourceName, &document, &written->warnings);
  document["accessors"] = writer.builder.accessors;
  document["bufferViews"] = writer.builder.views;
  if (writer.builder.accessors.empty()) document.erase("accessors");
  if (writer.builder.views.empty()) document.erase("bufferViews");
  while (writer.builder.bytes.size() % 4) writer.builder.bytes.push_back(0);
  if (writer.builder.bytes.empty()) {
    document.erase("buffers");
  } else {
    Json buffer = {{"byteLength", writer.builder.bytes.size()}};
    if (!binary) buffer["uri"] = "data:application/octet-stream;base64," + base64Encode(writer.builder.bytes);
    document["buffers"] = Json::array({buffer});
  }
  for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
    removeExtension(&document, list, "EXT_meshopt_compression");
    removeExtension(&document, list, "KHR_draco_mesh_compression");
    if (!writer.keptQuantized) removeExtension(&document, list, "KHR_mesh_quantization");
  }
  if (usedLod) addExtension(&document, "extensionsUsed", "MSFT_lod");
  // glTF 2.0, section 3.12: every required extension is also used (the input may have listed it only once).
  if (document.contains("extensionsRequired") && document["extensionsRequired"].is_array()) {
    const Json required = document["extensionsRequired"];
    for (const Json& name : required)
      if (name.is_string()) addExtension(&document, "extensionsUsed", name.get<std::string>());
    if (document["extensionsRequired"].empty()) document.erase("extensionsRequired");
  }
  std::string text = document.dump(-1, ' ', false, Json::error_handler_t::replace);
  out->clear();
  if (!binary) {
    out->assign(text.begin(), text.end());
    return Status::success();
  }
  while (text.size() % 4) text.push_back(' ');
  const std::vector<uint8_t>& bin = writer.builder.bytes;
  uint64_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > UINT32_MAX)
    return Status::failure(StatusCode::InvalidArgument, "output exceeds the 4 GiB a GLB can hold");
  auto put32 = [out](uint32_t value) {
    for (int k = 0; k < 4; ++k) out->push_back(uint8_t(value >> (8 * k)));
  };
  out->insert(out->end(), {'g', 'l', 'T', 'F'});
  put32(2);
  put32(uint32_t(total));
  put32(uint32_t(text.size()));
  put32(0x4E4F534Au);
  out->insert(out->end(), text.begin(), text.end());
  if (!bin.empty()) {
    put32(uint32_t(bin.size()));
    put32(0x004E4942u);
    out->insert(out->end(), bin.begin(), bin.end());
  }
  return Status::success();
}

}  // namespace lodkit
