// asset.cpp — lodkit_asset_*: the pipeline's asset reader (lodkit/asset.h) behind the C ABI.
//
// The reader fills C++ containers; they are copied once into a few flat arrays from the caller's
// allocator (floats, joints, indices, stream descriptions, names) and freed, so what the caller holds
// afterwards is allocator memory only. Stream descriptions point into the flat arrays, which never move.
#include "lodkit/asset.h"

#include <cstdlib>
#include <string>
#include <vector>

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
  lodkit::capi::AllocatedArray<char> text;             // NUL-terminated names and warnings
  lodkit::capi::AllocatedArray<size_t> materialNames;  // per material: offset into text
  lodkit::capi::AllocatedArray<size_t> warnings;       // per warning: offset into text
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

lodkit_result flatten(lodkit_context* context, const Asset& loaded, lodkit_asset* asset) {
  std::vector<float> floats;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;
  std::vector<PendingStream> pending;
  std::vector<PrimitiveRecord> primitives;
  std::vector<MeshRecord> meshes;
  std::vector<char> text;
  std::vector<size_t> materialNames;
  std::vector<size_t> warnings;
  for (const std::string& name : loaded.materialNames) materialNames.push_back(appendText(&text, name));
  for (const std::string& warning : loaded.warnings) warnings.push_back(appendText(&text, warning));
  for (const Mesh& mesh : loaded.meshes) {
    MeshRecord meshRecord;
    meshRecord.nameOffset = appendText(&text, mesh.name);
    meshRecord.firstPrimitive = primitives.size();
    for (const Primitive& primitive : mesh.primitives) {
      if (primitive.kind != PrimitiveKind::Triangles || primitive.indices.empty()) continue;
      PrimitiveRecord record;
      record.material = primitive.material;
      record.vertexCount = primitive.vertexCount();
      record.firstIndex = indices.size();
      record.indexCount = primitive.indices.size();
      record.firstStream = pending.size();
      indices.insert(indices.end(), primitive.indices.begin(), primitive.indices.end());

      PendingStream position;
      position.description = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, nullptr, 12, 0.0f, 0};
      position.offset = floats.size();
      floats.insert(floats.end(), primitive.positions.begin(), primitive.positions.end());
      pending.push_back(position);
      uint32_t nextGeneric = 0;
      for (const VertexStream& stream : primitive.streams) {
        PendingStream entry;
        lodkit_semantic semantic;
        uint32_t set;
        semanticOf(stream.semantic, &nextGeneric, &semantic, &set);
        entry.description = {semantic,     set,     LODKIT_COMPONENT_FLOAT32,
                             stream.width, nullptr, stream.width * sizeof(float),
                             0.0f,         0};
        entry.offset = floats.size();
        floats.insert(floats.end(), stream.values.begin(), stream.values.end());
        pending.push_back(entry);
      }
      for (const JointStream& stream : primitive.joints) {
        PendingStream entry;
        lodkit_semantic semantic;
        uint32_t set;
        semanticOf(stream.semantic, &nextGeneric, &semantic, &set);
        entry.description = {semantic, set, LODKIT_COMPONENT_UINT16, 4, nullptr, 4 * sizeof(uint16_t),
                             0.0f,     0};
        entry.isJoint = true;
        entry.offset = joints.size();
        joints.insert(joints.end(), stream.values.begin(), stream.values.end());
        pending.push_back(entry);
      }
      record.streamCount = pending.size() - record.firstStream;
      meshRecord.triangleCount += primitive.triangleCount();
      primitives.push_back(record);
    }
    meshRecord.primitiveCount = primitives.size() - meshRecord.firstPrimitive;
    meshes.push_back(meshRecord);
  }

  const Allocator& allocator = context->allocator;
  bool stored = asset->floats.assign(allocator, floats.data(), floats.size()) &&
                asset->joints.assign(allocator, joints.data(), joints.size()) &&
                asset->indices.assign(allocator, indices.data(), indices.size()) &&
                asset->primitives.assign(allocator, primitives.data(), primitives.size()) &&
                asset->meshes.assign(allocator, meshes.data(), meshes.size()) &&
                asset->text.assign(allocator, text.data(), text.size()) &&
                asset->materialNames.assign(allocator, materialNames.data(), materialNames.size()) &&
                asset->warnings.assign(allocator, warnings.data(), warnings.size());
  // Only now do the flat arrays have their final addresses.
  std::vector<lodkit_vertex_stream> streams;
  streams.reserve(pending.size());
  for (const PendingStream& entry : pending) {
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

uint32_t lodkit_asset_warning_count(const lodkit_asset* asset) {
  return asset == nullptr ? 0 : uint32_t(asset->warnings.size());
}

const char* lodkit_asset_warning(const lodkit_asset* asset, uint32_t warning) {
  if (asset == nullptr || warning >= asset->warnings.size()) return "";
  return asset->text.data() + asset->warnings[warning];
}

}  // extern "C"
