// core_convert.h — an asset Mesh to the core's packed indexed form and back (internal).
#pragma once

#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit {

// One attribute group of the union schema and where its floats come from.
struct LayoutGroup {
  std::string semantic;  // "NORMAL", "JOINTS_0", ...; a morph delta's semantic within its target
  int target = -1;       // morph target index, -1 for a base stream
  bool joints = false;   // from Primitive::joints rather than streams
};

// The schema of one mesh, fixed at level 0 so that every level of a chain (and the measure between
// them) shares it even when a primitive disappears.
struct CoreLayout {
  AttributeSchema schema;
  std::vector<LayoutGroup> groups;
  std::vector<float> weights;  // α per group (joints 0)
};

// Where a packed vertex came from: primitive index and vertex within it.
struct VertexOrigin {
  uint32_t primitive = 0;
  uint32_t vertex = 0;
};


CoreLayout makeCoreLayout(const Mesh& mesh, const AttributeWeights& weights);

// Packs the triangle primitives of `mesh` (faceMaterials = primitive index). Streams a primitive lacks
// get neutral values (normal +z, tangent +x, colour and weight 1 at the first) that only the core sees.
void packMesh(const Mesh& mesh, const CoreLayout& layout, IndexedMesh* packed,
              std::vector<VertexOrigin>* origins);

// Splits a simplified packed mesh back into `input`'s primitives (same count and order; a primitive
// may end up with no triangles). Streams are trimmed to what each primitive had; joints and weights are
// copied from each vertex's source (see lodkit/pipeline.h); tangent w is snapped to ±1.
// A source vertex from another primitive (or one lacking the stream) cannot lend its skin: the
// vertex then takes the nearest valid skin it can build from its own simplified values (joints
// rounded, weights clamped and renormalized).
void unpackMesh(const Mesh& input, const std::vector<VertexOrigin>& origins, const CoreLayout& layout,
                const IndexedMesh& simplified, Mesh* output);

}  // namespace lodkit
