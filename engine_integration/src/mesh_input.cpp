#include "mesh_input.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "stream_format.h"

namespace lodkit::capi {

namespace {

// lodkit_mesh_desc as first published (version 0.1): every field up to vertex_lock.
constexpr size_t kMeshDescFirstSize = offsetof(lodkit_mesh_desc, stream_size);
// The element structs as first published: what an element size of 0 means, and the least a caller
// may name.
constexpr size_t kStreamFirstSize = sizeof(lodkit_vertex_stream);
constexpr size_t kSubmeshFirstSize = sizeof(lodkit_submesh);

struct ComponentRange {
  uint32_t lowest;
  uint32_t highest;
};

// How many components each semantic may have (lodkit.h, lodkit_semantic).
ComponentRange allowedComponents(lodkit_semantic semantic) {
  switch (semantic) {
    case LODKIT_SEMANTIC_POSITION:
      return {3, 3};
    case LODKIT_SEMANTIC_NORMAL:
      return {3, 3};
    case LODKIT_SEMANTIC_TANGENT:
      return {3, 4};
    case LODKIT_SEMANTIC_TEXCOORD:
      return {1, 4};
    case LODKIT_SEMANTIC_COLOR:
      return {3, 4};
    case LODKIT_SEMANTIC_JOINTS:
      return {1, 8};
    case LODKIT_SEMANTIC_WEIGHTS:
      return {1, 8};
    case LODKIT_SEMANTIC_GENERIC:
      return {1, 16};
    case LODKIT_SEMANTIC_MORPH_POSITION:
    case LODKIT_SEMANTIC_MORPH_NORMAL:
    case LODKIT_SEMANTIC_MORPH_TANGENT:
      return {3, 3};
  }
  return {0, 0};
}

AttributeKind kindOf(lodkit_semantic semantic) {
  switch (semantic) {
    case LODKIT_SEMANTIC_NORMAL:
      return AttributeKind::Normal;
    case LODKIT_SEMANTIC_TANGENT:
      return AttributeKind::Tangent;
    case LODKIT_SEMANTIC_TEXCOORD:
      return AttributeKind::Texcoord;
    case LODKIT_SEMANTIC_COLOR:
      return AttributeKind::Color;
    case LODKIT_SEMANTIC_WEIGHTS:
      return AttributeKind::Weight;
    default:
      return AttributeKind::Generic;
  }
}

// Joints are indices: blending two is meaningless, so they always travel with their source vertex, and
// the weights with them (a weight belongs to the joint beside it). Weights still enter the metric, so a
// collapse across a change of skinning costs what it changes.
bool isCarried(const lodkit_vertex_stream& stream) {
  if (stream.semantic == LODKIT_SEMANTIC_POSITION) return false;
  return stream.semantic == LODKIT_SEMANTIC_JOINTS || stream.semantic == LODKIT_SEMANTIC_WEIGHTS ||
         (stream.flags & LODKIT_STREAM_CARRY) != 0;
}

bool isInMetric(const lodkit_vertex_stream& stream) {
  if (stream.semantic == LODKIT_SEMANTIC_POSITION || stream.semantic == LODKIT_SEMANTIC_JOINTS) return false;
  return (stream.flags & LODKIT_STREAM_CARRY) == 0;
}

const unsigned char* vertexBytes(const lodkit_vertex_stream& stream, size_t vertex) {
  return static_cast<const unsigned char*>(stream.data) + vertex * stream.stride;
}

lodkit_result checkStream(lodkit_context* context, const lodkit_mesh_desc& mesh, size_t s) {
  const lodkit_vertex_stream& stream = mesh.streams[s];
  const char* name = semanticName(rawValue(stream.semantic));
  if (std::strcmp(name, "unknown") == 0) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->streams[%zu].semantic = %d is not a lodkit_semantic", s, rawValue(stream.semantic));
  }
  ComponentRange range = allowedComponents(stream.semantic);
  size_t size = componentSize(rawValue(stream.component_type));
  if (size == 0) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->streams[%zu] (%s_%u): component_type = %d is not a lodkit_component_type", s, name,
                stream.set_index, rawValue(stream.component_type));
  }
  if (stream.semantic == LODKIT_SEMANTIC_POSITION && stream.component_type != LODKIT_COMPONENT_FLOAT32) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->streams[%zu] (POSITION) must be FLOAT32", s);
  }
  if (stream.component_count < range.lowest || stream.component_count > range.highest) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->streams[%zu] (%s_%u): component_count = %u, expected %u to %u", s, name,
                stream.set_index, stream.component_count, range.lowest, range.highest);
  }
  if (stream.data == nullptr) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->streams[%zu] (%s_%u): data is NULL", s, name,
                stream.set_index);
  }
  if (stream.stride < size * stream.component_count) {
    return fail(context, LODKIT_ERROR_SIZE_MISMATCH,
                "mesh->streams[%zu] (%s_%u): stride = %zu bytes is smaller than one vertex's %u × %zu bytes",
                s, name, stream.set_index, stream.stride, stream.component_count, size);
  }
  if (!(stream.weight >= 0.0f) || !std::isfinite(stream.weight)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->streams[%zu] (%s_%u): weight = %g, expected >= 0", s, name, stream.set_index,
                double(stream.weight));
  }
  for (size_t other = 0; other < s; ++other) {
    if (mesh.streams[other].semantic == stream.semantic &&
        mesh.streams[other].set_index == stream.set_index) {
      return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->streams[%zu] and [%zu] are both %s_%u",
                  other, s, name, stream.set_index);
    }
  }
  return LODKIT_OK;
}

lodkit_result readIndices(lodkit_context* context, const lodkit_mesh_desc& mesh, MeshInput* input) {
  if (mesh.index_count == 0) return fail(context, LODKIT_ERROR_EMPTY_MESH, "mesh->index_count is 0");
  if (mesh.indices == nullptr) return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->indices is NULL");
  if (mesh.index_count % 3 != 0) {
    return fail(context, LODKIT_ERROR_SIZE_MISMATCH, "mesh->index_count = %zu is not a multiple of 3",
                mesh.index_count);
  }
  int indexType = rawValue(mesh.index_type);
  if (indexType != LODKIT_INDEX_UINT16 && indexType != LODKIT_INDEX_UINT32) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->index_type = %d is not a lodkit_index_type",
                indexType);
  }
  input->indices.resize(mesh.index_count);
  for (size_t i = 0; i < mesh.index_count; ++i) {
    uint32_t index = mesh.index_type == LODKIT_INDEX_UINT16 ? static_cast<const uint16_t*>(mesh.indices)[i]
                                                            : static_cast<const uint32_t*>(mesh.indices)[i];
    if (index >= mesh.vertex_count) {
      return fail(context, LODKIT_ERROR_INDEX_OUT_OF_RANGE, "mesh->indices[%zu] = %u but vertex_count is %zu",
                  i, index, mesh.vertex_count);
    }
    input->indices[i] = index;
  }
  return LODKIT_OK;
}

// Gives each triangle the ordinal of the submesh range holding it; ranges may come in any order.
lodkit_result readSubmeshes(lodkit_context* context, const lodkit_mesh_desc& mesh, MeshInput* input) {
  size_t faceCount = mesh.index_count / 3;
  if (mesh.submesh_count == 0) {
    input->faceSubmesh.assign(faceCount, 0);
    input->submeshMaterial.assign(1, 0);
    return LODKIT_OK;
  }
  if (mesh.submeshes == nullptr) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->submeshes is NULL but submesh_count is %zu",
                mesh.submesh_count);
  }
  if (mesh.submesh_count > UINT32_MAX) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->submesh_count = %zu is too large",
                mesh.submesh_count);
  }
  const uint32_t unassigned = UINT32_MAX;
  input->faceSubmesh.assign(faceCount, unassigned);
  input->submeshMaterial.resize(mesh.submesh_count);
  for (size_t s = 0; s < mesh.submesh_count; ++s) {
    const lodkit_submesh& range = mesh.submeshes[s];
    if (range.index_offset % 3 != 0 || range.index_count % 3 != 0) {
      return fail(context, LODKIT_ERROR_SIZE_MISMATCH,
                  "mesh->submeshes[%zu]: index_offset = %zu and index_count = %zu must be multiples of 3", s,
                  range.index_offset, range.index_count);
    }
    if (range.index_offset > mesh.index_count || range.index_count > mesh.index_count - range.index_offset) {
      return fail(context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
                  "mesh->submeshes[%zu]: indices [%zu, %zu + %zu) run past index_count = %zu", s,
                  range.index_offset, range.index_offset, range.index_count, mesh.index_count);
    }
    input->submeshMaterial[s] = range.material_id;
    for (size_t face = range.index_offset / 3; face < (range.index_offset + range.index_count) / 3; ++face) {
      if (input->faceSubmesh[face] != unassigned) {
        return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                    "mesh->submeshes[%zu] overlaps submeshes[%u] at triangle %zu", s,
                    input->faceSubmesh[face], face);
      }
      input->faceSubmesh[face] = uint32_t(s);
    }
  }
  for (size_t face = 0; face < faceCount; ++face) {
    if (input->faceSubmesh[face] == unassigned) {
      return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                  "triangle %zu (mesh->indices[%zu..%zu]) is in no submesh", face, 3 * face, 3 * face + 2);
    }
  }
  return LODKIT_OK;
}

// Lays out the attribute vector (streams in the metric, input order) and the carried rows, then copies
// every vertex's values, rejecting NaN and infinity with the vertex and stream named.
lodkit_result readStreams(lodkit_context* context, const lodkit_mesh_desc& mesh, MeshInput* input) {
  const lodkit_vertex_stream* position = nullptr;
  uint32_t attributeWidth = 0;
  for (size_t s = 0; s < mesh.stream_count; ++s) {
    const lodkit_vertex_stream& stream = mesh.streams[s];
    if (stream.semantic == LODKIT_SEMANTIC_POSITION) {
      if (position != nullptr) {
        return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->streams[%zu]: a second POSITION stream",
                    s);
      }
      position = &stream;
      continue;
    }
    StreamLayout layout;
    layout.semantic = stream.semantic;
    layout.setIndex = stream.set_index;
    layout.componentCount = stream.component_count;
    if (isInMetric(stream)) {
      layout.attributeOffset = int32_t(attributeWidth);
      attributeWidth += stream.component_count;
      AttributeKind kind = kindOf(stream.semantic);
      input->schema.groups.push_back(makeAttributeGroup(kind, stream.component_count));
      input->attributeWeights.push_back(stream.weight > 0.0f ? stream.weight : defaultAttributeWeight(kind));
    }
    if (isCarried(stream)) {
      layout.carriedOffset = int32_t(input->carriedWidth);
      input->carriedWidth += stream.component_count;
    }
    input->streams.push_back(layout);
  }
  if (position == nullptr)
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->streams has no POSITION stream");

  size_t vertexCount = mesh.vertex_count;
  input->positions.resize(vertexCount * 3);
  input->attributes.resize(vertexCount * attributeWidth);
  input->carried.resize(vertexCount * input->carriedWidth);
  for (size_t v = 0; v < vertexCount; ++v) {
    float* xyz = &input->positions[3 * v];
    readComponents(vertexBytes(*position, v), LODKIT_COMPONENT_FLOAT32, 3, xyz);
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
      return fail(context, LODKIT_ERROR_NON_FINITE, "vertex %zu: POSITION = (%g, %g, %g) is not finite", v,
                  double(xyz[0]), double(xyz[1]), double(xyz[2]));
    }
  }
  size_t layoutIndex = 0;
  for (size_t s = 0; s < mesh.stream_count; ++s) {
    const lodkit_vertex_stream& stream = mesh.streams[s];
    if (stream.semantic == LODKIT_SEMANTIC_POSITION) continue;
    const StreamLayout& layout = input->streams[layoutIndex++];
    float values[16];
    for (size_t v = 0; v < vertexCount; ++v) {
      readComponents(vertexBytes(stream, v), stream.component_type, stream.component_count, values);
      for (uint32_t c = 0; c < stream.component_count; ++c) {
        if (!std::isfinite(values[c])) {
          return fail(context, LODKIT_ERROR_NON_FINITE, "vertex %zu: %s_%u component %u = %g is not finite",
                      v, semanticName(stream.semantic), stream.set_index, c, double(values[c]));
        }
      }
      if (layout.attributeOffset >= 0) {
        std::memcpy(&input->attributes[v * attributeWidth + size_t(layout.attributeOffset)], values,
                    stream.component_count * sizeof(float));
      }
      if (layout.carriedOffset >= 0) {
        std::memcpy(&input->carried[v * input->carriedWidth + size_t(layout.carriedOffset)], values,
                    stream.component_count * sizeof(float));
      }
    }
  }
  return LODKIT_OK;
}

}  // namespace

IndexedMeshView MeshInput::view() const {
  IndexedMeshView view;
  view.positions = positions.data();
  view.attributes = attributes.empty() ? nullptr : attributes.data();
  view.vertexCount = vertexCount;
  view.indices = indices.data();
  view.indexCount = indices.size();
  view.faceMaterials = faceSubmesh.data();
  view.vertexLocked = vertexLocked.empty() ? nullptr : vertexLocked.data();
  view.schema = schema;
  return view;
}

// The caller's array of `count` elements `size` bytes apart as this library's element type: each
// element read as far as both know it, the rest zero (the 0.1 layouts have no optional fields yet).
template <typename T>
std::vector<T> readElements(const T* first, size_t count, size_t size) {
  std::vector<T> elements(count);
  std::memset(static_cast<void*>(elements.data()), 0, count * sizeof(T));
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(first);
  for (size_t i = 0; i < count; ++i)
    std::memcpy(static_cast<void*>(&elements[i]), bytes + i * size, std::min(size, sizeof(T)));
  return elements;
}

lodkit_result readMeshDesc(lodkit_context* context, const lodkit_mesh_desc* given, MeshInput* input) {
  if (given == nullptr) return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh is NULL");
  if (given->struct_size < kMeshDescFirstSize) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->struct_size = %zu, expected at least %zu (call lodkit_mesh_desc_init)",
                given->struct_size, kMeshDescFirstSize);
  }
  // Read at this library's element sizes from here on (mesh_desc, streams[], submeshes[]).
  lodkit_mesh_desc desc;
  lodkit_mesh_desc_init(&desc);
  desc.stream_size = desc.submesh_size = 0;
  readVersionedStruct(*given, &desc);
  const size_t streamSize = desc.stream_size ? desc.stream_size : kStreamFirstSize;
  const size_t submeshSize = desc.submesh_size ? desc.submesh_size : kSubmeshFirstSize;
  if (streamSize < kStreamFirstSize || submeshSize < kSubmeshFirstSize) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->stream_size = %zu and submesh_size = %zu: expected 0 or at least %zu and %zu "
                "(call lodkit_mesh_desc_init)",
                desc.stream_size, desc.submesh_size, kStreamFirstSize, kSubmeshFirstSize);
  }
  std::vector<lodkit_vertex_stream> streams;
  if (desc.streams != nullptr) streams = readElements(desc.streams, desc.stream_count, streamSize);
  std::vector<lodkit_submesh> submeshes;
  if (desc.submeshes != nullptr) submeshes = readElements(desc.submeshes, desc.submesh_count, submeshSize);
  desc.streams = desc.streams != nullptr ? streams.data() : nullptr;
  desc.submeshes = desc.submeshes != nullptr ? submeshes.data() : nullptr;
  const lodkit_mesh_desc* mesh = &desc;
  if (mesh->vertex_count == 0) return fail(context, LODKIT_ERROR_EMPTY_MESH, "mesh->vertex_count is 0");
  if (mesh->vertex_count > UINT32_MAX) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "mesh->vertex_count = %zu exceeds 2^32 - 1",
                mesh->vertex_count);
  }
  if (mesh->stream_count == 0 || mesh->streams == nullptr) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "mesh->streams is %s and stream_count is %zu: no POSITION",
                mesh->streams == nullptr ? "NULL" : "set", mesh->stream_count);
  }
  for (size_t s = 0; s < mesh->stream_count; ++s) {
    lodkit_result result = checkStream(context, *mesh, s);
    if (result != LODKIT_OK) return result;
  }
  input->vertexCount = mesh->vertex_count;
  lodkit_result result = readIndices(context, *mesh, input);
  if (result == LODKIT_OK) result = readSubmeshes(context, *mesh, input);
  if (result == LODKIT_OK) result = readStreams(context, *mesh, input);
  if (result != LODKIT_OK) return result;
  if (mesh->vertex_lock != nullptr)
    input->vertexLocked.assign(mesh->vertex_lock, mesh->vertex_lock + mesh->vertex_count);
  return LODKIT_OK;
}

}  // namespace lodkit::capi
