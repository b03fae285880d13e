// mesh_input.h — checks an engine's lodkit_mesh_desc and converts it to the core's IndexedMeshView.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "capi_internal.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit::capi {

// Where one input stream's values live after conversion.
struct StreamLayout {
  lodkit_semantic semantic = LODKIT_SEMANTIC_GENERIC;
  uint32_t setIndex = 0;
  uint32_t componentCount = 0;
  int32_t attributeOffset = -1;  // first float in the wedge attribute vector; -1: not in the metric
  int32_t carriedOffset = -1;    // first float in MeshInput::carried rows; -1: blended, not carried
};

// The caller's mesh as packed arrays the core reads. Working memory (std::vector): freed after the call.
struct MeshInput {
  size_t vertexCount = 0;
  std::vector<float> positions;       // vertexCount × 3
  std::vector<float> attributes;      // vertexCount × schema.totalWidth()
  std::vector<uint32_t> indices;      // widened to 32 bits
  std::vector<uint32_t> faceSubmesh;  // per triangle: the ordinal of its submesh (the core's material)
  std::vector<uint8_t> vertexLocked;  // empty when the caller gave no locks
  AttributeSchema schema;
  std::vector<float> attributeWeights;  // α per schema group
  std::vector<StreamLayout> streams;    // one per input stream except POSITION, in input order
  std::vector<float> carried;           // vertexCount × carriedWidth: values output vertices copy
  uint32_t carriedWidth = 0;
  std::vector<uint32_t> submeshMaterial;  // per submesh ordinal: the caller's material id

  IndexedMeshView view() const;
};

// Checks every field of *mesh (NULL pointers, struct_size, stream semantics, types, counts and strides,
// index range, triangle and submesh coverage, finite values) and fills *input. On failure the message
// on the context names the field and element.
lodkit_result readMeshDesc(lodkit_context* context, const lodkit_mesh_desc* mesh, MeshInput* input);

}  // namespace lodkit::capi
