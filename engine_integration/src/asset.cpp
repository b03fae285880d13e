// asset.cpp — lodkit_asset_*: the pipeline's asset reader (lodkit/asset.h) behind the C ABI.
//
// The reader fills C++ containers; they are copied once into a few flat arrays from the caller's
// allocator (floats, joints, indices, stream descriptions, names) and freed, so what the caller holds
// afterwards is allocator memory only. Stream descriptions point into the flat arrays, which never move.
#include "lodkit/asset.h"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "asset_source.h"
#include "capi_internal.h"

namespace lodkit::capi {

namespace {

constexpr size_t kMeshInfoFirstSize = sizeof(lodkit_asset_mesh_info);
constexpr size_t kPrimitiveInfoFirstSize = sizeof(lodkit_asset_primitive_info);

struct PrimitiveRecord {
  int32_t material = -1;
  size_t vertexCount = 0;
  size_t firstIndex = 0;  // into indices
  size_t indexCount = 0;
  size_t firstStream = 0;  // into streams
  size_t streamCount = 0;
};

struct MeshRecord {
  size_t nameOffset = 0;  // into text
  size_t firstPrimitive = 0;
  size_t primitiveCount = 0;
  size_t triangleCount = 0;
  // The mesh's primitives as one description (lodkit_asset_mesh_desc): for one primitive its own
  // streams and indices, for several the merged copies flatten() made.
  PrimitiveRecord whole;
  size_t firstSubmesh = 0;  // into submeshes, primitiveCount of them
};

// Where a stream's data starts before the flat arrays exist: an offset into floats or joints.
struct PendingStream {
  lodkit_vertex_stream description;
  bool isJoint = false;
  size_t offset = 0;
};

// glTF semantic → lodkit semantic and set ("TEXCOORD_1" → TEXCOORD, 1); "_NAME" and anything else →
// GENERIC, numbered in order of appearance within the primitive.
void semanticOf(const std::string& name, uint32_t* nextGeneric, lodkit_semantic* semantic, uint32_t* set) {
  struct Prefix {
    const char* text;
    lodkit_semantic semantic;
  };
  const Prefix prefixes[] = {{"TEXCOORD_", LODKIT_SEMANTIC_TEXCOORD},
                             {"COLOR_", LODKIT_SEMANTIC_COLOR},
                             {"WEIGHTS_", LODKIT_SEMANTIC_WEIGHTS},
                             {"JOINTS_", LODKIT_SEMANTIC_JOINTS}};
  if (name == "NORMAL" || name == "TANGENT") {
    *semantic = name == "NORMAL" ? LODKIT_SEMANTIC_NORMAL : LODKIT_SEMANTIC_TANGENT;
    *set = 0;
    return;
  }
  for (const Prefix& prefix : prefixes) {
    size_t length = std::char_traits<char>::length(prefix.text);
    if (name.compare(0, length, prefix.text) == 0 && name.size() > length) {
      *semantic = prefix.semantic;
      *set = uint32_t(std::strtoul(name.c_str() + length, nullptr, 10));
      return;
    }
  }
  *semantic = LODKIT_SEMANTIC_GENERIC;
  *set = (*nextGeneric)++;
}

}  // namespace

}  // namespace lodkit::capi

struct lodkit_asset {
  lodkit_context* context = nullptr;
  lodkit::capi::AllocatedArray<float> floats;
  lodkit::capi::AllocatedArray<uint16_t> joints;
  lodkit::capi::AllocatedArray<uint32_t> indices;
  lodkit::capi::AllocatedArray<lodkit_vertex_stream> streams;
  lodkit::capi::AllocatedArray<lodkit::capi::PrimitiveRecord> primitives;
  lodkit::capi::AllocatedArray<lodkit::capi::MeshRecord> meshes;
  lodkit::capi::AllocatedArray<lodkit_submesh> submeshes;
  lodkit::capi::AllocatedArray<char> text;             // NUL-terminated names and warnings
  lodkit::capi::AllocatedArray<size_t> materialNames;  // per material: offset into text
  lodkit::capi::AllocatedArray<size_t> warnings;       // per warning: offset into text
  // The reader's model, kept for lodkit_asset_write (nodes, materials, images, skins, animations). A
  // unique_ptr: this file is built without RTTI, and a shared_ptr control block made here would have a
  // vtable without type information (UBSan's vptr check refuses it).
  std::unique_ptr<const lodkit::Asset> source;
};

namespace lodkit::capi {

namespace {

void destroyAsset(lodkit_asset* asset) {
  Allocator allocator = asset->context->allocator;
  asset->~lodkit_asset();
  allocator.release(asset);
}

size_t appendText(std::vector<char>* text, const std::string& value) {
  size_t offset = text->size();
  text->insert(text->end(), value.begin(), value.end());
  text->push_back('\0');
  return offset;
}

// What flatten() gathers before the flat arrays exist.
struct FlatBuilder {
  std::vector<float> floats;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;
  std::vector<PendingStream> pending;
  std::vector<PrimitiveRecord> primitives;
  std::vector<MeshRecord> meshes;
  std::vector<lodkit_submesh> submeshes;
  std::vector<char> text;
};

void addFloatStream(FlatBuilder* flat, lodkit_semantic semantic, uint32_t set, uint32_t width,
                    const std::vector<float>& values) {
  PendingStream entry;
  entry.description = {semantic, set, LODKIT_COMPONENT_FLOAT32, width, nullptr, width * sizeof(float),
                       0.0f,     0};
  entry.offset = flat->floats.size();
  flat->floats.insert(flat->floats.end(), values.begin(), values.end());
  flat->pending.push_back(entry);
}

// One triangle primitive's streams: POSITION, the attributes, JOINTS_n, then each morph target's deltas
// (target t's POSITION / NORMAL / TANGENT as MORPH_* with set_index t; other deltas as GENERIC).
PrimitiveRecord addPrimitive(FlatBuilder* flat, const Primitive& primitive) {
  PrimitiveRecord record;
  record.material = primitive.material;
  record.vertexCount = primitive.vertexCount();
  record.firstIndex = flat->indices.size();
  record.indexCount = primitive.indices.size();
  record.firstStream = flat->pending.size();
  flat->indices.insert(flat->indices.end(), primitive.indices.begin(), primitive.indices.end());
  addFloatStream(flat, LODKIT_SEMANTIC_POSITION, 0, 3, primitive.positions);
  uint32_t nextGeneric = 0;
  for (const VertexStream& stream : primitive.streams) {
    lodkit_semantic semantic;
    uint32_t set;
    semanticOf(stream.semantic, &nextGeneric, &semantic, &set);
    addFloatStream(flat, semantic, set, stream.width, stream.values);
  }
  for (const JointStream& stream : primitive.joints) {
    PendingStream entry;
    lodkit_semantic semantic;
    uint32_t set;
    semanticOf(stream.semantic, &nextGeneric, &semantic, &set);
    entry.description = {semantic, set, LODKIT_COMPONENT_UINT16, 4, nullptr, 4 * sizeof(uint16_t), 0.0f, 0};
    entry.isJoint = true;
    entry.offset = flat->joints.size();
    flat->joints.insert(flat->joints.end(), stream.values.begin(), stream.values.end());
    flat->pending.push_back(entry);
  }
  for (size_t t = 0; t < primitive.targets.size(); ++t) {
    for (const VertexStream& delta : primitive.targets[t].deltas) {
      const lodkit_semantic semantic = delta.semantic == "POSITION" ? LODKIT_SEMANTIC_MORPH_POSITION
                                       : delta.semantic == "NORMAL" ? LODKIT_SEMANTIC_MORPH_NORMAL
                                       : delta.semantic == "TANGENT" && delta.width == 3
                                           ? LODKIT_SEMANTIC_MORPH_TANGENT
                                           : LODKIT_SEMANTIC_GENERIC;
      addFloatStream(flat, semantic, semantic == LODKIT_SEMANTIC_GENERIC ? nextGeneric++ : uint32_t(t),
                     delta.width, delta.values);
    }
  }
  record.streamCount = flat->pending.size() - record.firstStream;
  return record;
}

// What a primitive without a stream the others have holds there: the attribute's neutral value (a
// normal along +z, opaque white, weight on the first joint, zero for the rest and for morph deltas).
void neutralComponents(lodkit_semantic semantic, uint32_t width, float* out) {
  std::fill(out, out + width, 0.0f);
  if (semantic == LODKIT_SEMANTIC_NORMAL && width >= 3) out[2] = 1.0f;
  if (semantic == LODKIT_SEMANTIC_TANGENT) {
    out[0] = 1.0f;
    if (width == 4) out[3] = 1.0f;  // handedness
  }
  if (semantic == LODKIT_SEMANTIC_COLOR) std::fill(out, out + width, 1.0f);
  if (semantic == LODKIT_SEMANTIC_WEIGHTS) out[0] = 1.0f;
}

// Several primitives as one description: vertices concatenated, indices offset, every (semantic, set)
// any of them has as one stream of the widest width seen (missing values neutral), one submesh per
// primitive (material_id = its index in the mesh), so a chain simplifies them jointly and keeps the
// borders between them closed, as the CLI does.
PrimitiveRecord mergePrimitives(FlatBuilder* flat, size_t firstPrimitive, size_t count) {
  PrimitiveRecord whole;
  whole.firstIndex = flat->indices.size();
  std::vector<size_t> firstVertex;
  for (size_t p = firstPrimitive; p < firstPrimitive + count; ++p) {
    const PrimitiveRecord& part = flat->primitives[p];
    firstVertex.push_back(whole.vertexCount);
    for (size_t i = 0; i < part.indexCount; ++i)
      flat->indices.push_back(flat->indices[part.firstIndex + i] + uint32_t(whole.vertexCount));
    whole.vertexCount += part.vertexCount;
  }
  whole.indexCount = flat->indices.size() - whole.firstIndex;
  // The union of the streams, in order of first appearance.
  std::vector<lodkit_vertex_stream> kinds;
  for (size_t p = firstPrimitive; p < firstPrimitive + count; ++p) {
    const PrimitiveRecord& part = flat->primitives[p];
    for (size_t s = part.firstStream; s < part.firstStream + part.streamCount; ++s) {
      const lodkit_vertex_stream& stream = flat->pending[s].description;
      auto same = [&](const lodkit_vertex_stream& k) {
        return k.semantic == stream.semantic && k.set_index == stream.set_index;
      };
      auto found = std::find_if(kinds.begin(), kinds.end(), same);
      if (found == kinds.end())
        kinds.push_back(stream);
      else
        found->component_count = std::max(found->component_count, stream.component_count);
    }
  }
  whole.firstStream = flat->pending.size();
  for (const lodkit_vertex_stream& kind : kinds) {
    PendingStream merged;
    merged.description = kind;
    merged.isJoint = kind.component_type == LODKIT_COMPONENT_UINT16;
    merged.description.stride = kind.component_count * (merged.isJoint ? sizeof(uint16_t) : sizeof(float));
    merged.offset = merged.isJoint ? flat->joints.size() : flat->floats.size();
    std::vector<float> neutral(kind.component_count);
    neutralComponents(kind.semantic, kind.component_count, neutral.data());
    for (size_t p = firstPrimitive; p < firstPrimitive + count; ++p) {
      const PrimitiveRecord& part = flat->primitives[p];
      const PendingStream* own = nullptr;
      for (size_t s = part.firstStream; s < part.firstStream + part.streamCount; ++s) {
        const lodkit_vertex_stream& d = flat->pending[s].description;
        if (d.semantic == kind.semantic && d.set_index == kind.set_index) own = &flat->pending[s];
      }
      const uint32_t ownWidth = own != nullptr ? own->description.component_count : 0;
      for (size_t v = 0; v < part.vertexCount; ++v) {
        for (uint32_t c = 0; c < kind.component_count; ++c) {
          if (merged.isJoint) {
            const uint16_t joint = c < ownWidth ? flat->joints[own->offset + v * ownWidth + c] : uint16_t(0);
            flat->joints.push_back(joint);
          } else {
            const float value = c < ownWidth ? flat->floats[own->offset + v * ownWidth + c] : neutral[c];
            flat->floats.push_back(value);
          }
        }
      }
    }
    flat->pending.push_back(merged);
  }
  whole.streamCount = flat->pending.size() - whole.firstStream;
  return whole;
}

lodkit_result flatten(lodkit_context* context, const Asset& loaded, lodkit_asset* asset) {
  FlatBuilder flat;
  std::vector<size_t> materialNames;
  std::vector<size_t> warnings;
  for (const std::string& name : loaded.materialNames) materialNames.push_back(appendText(&flat.text, name));
  for (const std::string& warning : loaded.warnings) warnings.push_back(appendText(&flat.text, warning));
  for (const Mesh& mesh : loaded.meshes) {
    MeshRecord meshRecord;
    meshRecord.nameOffset = appendText(&flat.text, mesh.name);
    meshRecord.firstPrimitive = flat.primitives.size();
    meshRecord.firstSubmesh = flat.submeshes.size();
    for (const Primitive& primitive : mesh.primitives) {
      if (primitive.kind != PrimitiveKind::Triangles || primitive.indices.empty()) continue;
      PrimitiveRecord record = addPrimitive(&flat, primitive);
      meshRecord.triangleCount += primitive.triangleCount();
      flat.primitives.push_back(record);
    }
    meshRecord.primitiveCount = flat.primitives.size() - meshRecord.firstPrimitive;
    meshRecord.whole = meshRecord.primitiveCount == 1
                           ? flat.primitives[meshRecord.firstPrimitive]
                           : mergePrimitives(&flat, meshRecord.firstPrimitive, meshRecord.primitiveCount);
    size_t offset = 0;
    for (size_t p = 0; p < meshRecord.primitiveCount; ++p) {
      const size_t count = flat.primitives[meshRecord.firstPrimitive + p].indexCount;
      flat.submeshes.push_back({offset, count, uint32_t(p)});
      offset += count;
    }
    flat.meshes.push_back(meshRecord);
  }

  const Allocator& allocator = context->allocator;
  bool stored = asset->floats.assign(allocator, flat.floats.data(), flat.floats.size()) &&
                asset->joints.assign(allocator, flat.joints.data(), flat.joints.size()) &&
                asset->indices.assign(allocator, flat.indices.data(), flat.indices.size()) &&
                asset->primitives.assign(allocator, flat.primitives.data(), flat.primitives.size()) &&
                asset->meshes.assign(allocator, flat.meshes.data(), flat.meshes.size()) &&
                asset->submeshes.assign(allocator, flat.submeshes.data(), flat.submeshes.size()) &&
                asset->text.assign(allocator, flat.text.data(), flat.text.size()) &&
                asset->materialNames.assign(allocator, materialNames.data(), materialNames.size()) &&
                asset->warnings.assign(allocator, warnings.data(), warnings.size());
  // Only now do the flat arrays have their final addresses.
  std::vector<lodkit_vertex_stream> streams;
  streams.reserve(flat.pending.size());
  for (const PendingStream& entry : flat.pending) {
    lodkit_vertex_stream description = entry.description;
    description.data = entry.isJoint ? static_cast<const void*>(asset->joints.data() + entry.offset)
                                     : static_cast<const void*>(asset->floats.data() + entry.offset);
    streams.push_back(description);
  }
  if (!stored || !asset->streams.assign(allocator, streams.data(), streams.size())) {
    return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating the asset's arrays failed");
  }
  return LODKIT_OK;
}

const PrimitiveRecord* primitiveOf(const lodkit_asset* asset, uint32_t mesh, uint32_t primitive) {
  if (mesh >= asset->meshes.size()) {
    fail(asset->context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
         "lodkit_asset_primitive: mesh %u but the asset has %zu", mesh, asset->meshes.size());
    return nullptr;
  }
  const MeshRecord& record = asset->meshes[mesh];
  if (primitive >= record.primitiveCount) {
    fail(asset->context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
         "lodkit_asset_primitive: primitive %u but mesh %u has %zu triangle primitives", primitive, mesh,
         record.primitiveCount);
    return nullptr;
  }
  return &asset->primitives[record.firstPrimitive + primitive];
}

}  // namespace

const Asset& sourceOf(const lodkit_asset& asset) {
  return *asset.source;
}

lodkit_context* contextOf(const lodkit_asset& asset) {
  return asset.context;
}

}  // namespace lodkit::capi

using lodkit::capi::fail;
using lodkit::capi::succeed;

extern "C" {

lodkit_result lodkit_asset_load(lodkit_context* context, const char* path, lodkit_asset** out_asset) {
  if (context == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (out_asset == nullptr)
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_asset_load: out_asset is NULL");
  *out_asset = nullptr;
  if (path == nullptr) return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_asset_load: path is NULL");
  lodkit::Asset loaded;
  lodkit::Status status = lodkit::readAssetFile(path, &loaded);
  if (!status.ok()) return fail(context, LODKIT_ERROR_IO, "%s", status.message.c_str());
  void* storage = context->allocator.allocate(sizeof(lodkit_asset));
  if (storage == nullptr) return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating the asset failed");
  lodkit_asset* asset = new (storage) lodkit_asset;
  asset->context = context;
  lodkit_result result = lodkit::capi::flatten(context, loaded, asset);
  if (result != LODKIT_OK) {
    lodkit::capi::destroyAsset(asset);
    return result;
  }
  asset->source = std::make_unique<const lodkit::Asset>(std::move(loaded));
  *out_asset = asset;
  return succeed(context);
}

void lodkit_asset_destroy(lodkit_asset* asset) {
  if (asset != nullptr) lodkit::capi::destroyAsset(asset);
}

uint32_t lodkit_asset_mesh_count(const lodkit_asset* asset) {
  return asset == nullptr ? 0 : uint32_t(asset->meshes.size());
}

lodkit_result lodkit_asset_mesh(const lodkit_asset* asset, uint32_t mesh, lodkit_asset_mesh_info* info) {
  if (asset == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (info == nullptr || info->struct_size < lodkit::capi::kMeshInfoFirstSize) {
    return fail(asset->context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_asset_mesh: info is NULL or its struct_size is smaller than %zu",
                lodkit::capi::kMeshInfoFirstSize);
  }
  if (mesh >= asset->meshes.size()) {
    return fail(asset->context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
                "lodkit_asset_mesh: mesh %u but the asset has %zu", mesh, asset->meshes.size());
  }
  const lodkit::capi::MeshRecord& record = asset->meshes[mesh];
  info->name = asset->text.data() + record.nameOffset;
  info->primitive_count = uint32_t(record.primitiveCount);
  info->triangle_count = record.triangleCount;
  return succeed(asset->context);
}

lodkit_result lodkit_asset_primitive(const lodkit_asset* asset, uint32_t mesh, uint32_t primitive,
                                     lodkit_mesh_desc* mesh_desc, lodkit_asset_primitive_info* info) {
  if (asset == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (mesh_desc == nullptr)
    return fail(asset->context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_asset_primitive: mesh_desc is NULL");
  if (info != nullptr && info->struct_size < lodkit::capi::kPrimitiveInfoFirstSize) {
    return fail(asset->context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_asset_primitive: info->struct_size = %zu, expected at least %zu", info->struct_size,
                lodkit::capi::kPrimitiveInfoFirstSize);
  }
  const lodkit::capi::PrimitiveRecord* record = lodkit::capi::primitiveOf(asset, mesh, primitive);
  if (record == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  lodkit_mesh_desc_init(mesh_desc);
  mesh_desc->vertex_count = record->vertexCount;
  mesh_desc->streams = asset->streams.data() + record->firstStream;
  mesh_desc->stream_count = record->streamCount;
  mesh_desc->indices = asset->indices.data() + record->firstIndex;
  mesh_desc->index_count = record->indexCount;
  mesh_desc->index_type = LODKIT_INDEX_UINT32;
  if (info != nullptr) {
    info->material = record->material;
    bool named = record->material >= 0 && size_t(record->material) < asset->materialNames.size();
    info->material_name = named ? asset->text.data() + asset->materialNames[size_t(record->material)] : "";
    info->vertex_count = record->vertexCount;
    info->triangle_count = record->indexCount / 3;
  }
  return succeed(asset->context);
}

lodkit_result lodkit_asset_mesh_desc(const lodkit_asset* asset, uint32_t mesh, lodkit_mesh_desc* mesh_desc) {
  if (asset == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (mesh_desc == nullptr)
    return fail(asset->context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_asset_mesh_desc: mesh_desc is NULL");
  if (mesh >= asset->meshes.size()) {
    return fail(asset->context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
                "lodkit_asset_mesh_desc: mesh %u but the asset has %zu", mesh, asset->meshes.size());
  }
  const lodkit::capi::MeshRecord& record = asset->meshes[mesh];
  lodkit_mesh_desc_init(mesh_desc);
  if (record.primitiveCount == 0) {
    return fail(asset->context, LODKIT_ERROR_EMPTY_MESH, "lodkit_asset_mesh_desc: mesh %u has no triangles",
                mesh);
  }
  mesh_desc->vertex_count = record.whole.vertexCount;
  mesh_desc->streams = asset->streams.data() + record.whole.firstStream;
  mesh_desc->stream_count = record.whole.streamCount;
  mesh_desc->indices = asset->indices.data() + record.whole.firstIndex;
  mesh_desc->index_count = record.whole.indexCount;
  mesh_desc->index_type = LODKIT_INDEX_UINT32;
  mesh_desc->submeshes = asset->submeshes.data() + record.firstSubmesh;
  mesh_desc->submesh_count = record.primitiveCount;
  return succeed(asset->context);
}

uint32_t lodkit_asset_warning_count(const lodkit_asset* asset) {
  return asset == nullptr ? 0 : uint32_t(asset->warnings.size());
}

const char* lodkit_asset_warning(const lodkit_asset* asset, uint32_t warning) {
  if (asset == nullptr || warning >= asset->warnings.size()) return "";
  return asset->text.data() + asset->warnings[warning];
}

}  // extern "C"
