// lodkit/wedge_mesh.h — the wedge-based mesh (Hoppe 1999, section 5, Figure 4) at the centre of LODkit.
//
// A vertex has one position and k >= 1 wedges; each wedge has its own attribute vector; each face corner
// points at a wedge. Attribute discontinuities (creases, UV seams, material borders) are vertices with
// several wedges. Every other representation (glTF, the C ABI, WASM typed arrays) converts to and from
// this one at the edge of the system.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lodkit/attributes.h"
#include "lodkit/status.h"

namespace lodkit {

// An indexed triangle list as callers hold one: a vertex is (position, attribute vector); vertices that
// share a position but differ in attributes ("vertex splits") become wedges of one vertex.
// All pointers are borrowed for the duration of the call; none is kept.
struct IndexedMeshView {
  const float* positions = nullptr;   // vertexCount × 3, xyz packed
  const float* attributes = nullptr;  // vertexCount × schema.totalWidth(), packed; may be null when m = 0
  size_t vertexCount = 0;
  const uint32_t* indices = nullptr;  // indexCount, 3 per triangle
  size_t indexCount = 0;
  const uint32_t* faceMaterials = nullptr;  // optional, indexCount / 3 ids; a material border is a seam
  const uint8_t* vertexLocked = nullptr;    // optional, vertexCount flags; a locked vertex never moves
  AttributeSchema schema;
};

struct WeldOptions {
  // 0: vertices weld only when their positions are bitwise equal (+0 and -0 equal). > 0: vertices closer
  // than this (in input units, per axis, to the lowest-indexed vertex of the cluster) weld too.
  double epsilon = 0.0;
};

// What building the wedge mesh dropped or merged. Dropped faces are not errors: they carry no area.
struct BuildReport {
  size_t inputVertices = 0;
  size_t vertices = 0;          // after welding positions
  size_t wedges = 0;            // after merging identical (vertex, attributes, material) corners
  size_t faces = 0;             // kept
  size_t degenerateFaces = 0;   // dropped: two corners on one vertex, or zero area
};

struct WedgeMesh {
  AttributeSchema schema;
  std::vector<double> positions;        // vertexCount × 3
  std::vector<uint8_t> vertexLocked;    // vertexCount
  std::vector<uint32_t> wedgeVertex;    // wedgeCount: the vertex a wedge belongs to
  std::vector<float> wedgeAttributes;   // wedgeCount × m
  std::vector<uint32_t> wedgeSource;    // wedgeCount: the lowest input vertex index this wedge came from
  std::vector<uint32_t> cornerWedge;    // faceCount × 3: face f's corners are 3f, 3f+1, 3f+2
  std::vector<uint32_t> faceMaterial;   // faceCount
  // faceCount, or empty for none: 1 where the face's last two corners are stored swapped against the
  // input's winding — simplify() turns faces wound against their neighbours (core/src/orientation.h)
  // and toIndexedMesh writes the input's own winding back.
  std::vector<uint8_t> faceFlipped;

  size_t vertexCount() const { return vertexLocked.size(); }
  size_t wedgeCount() const { return wedgeVertex.size(); }
  size_t faceCount() const { return faceMaterial.size(); }
  uint32_t attributeWidth() const { return schema.totalWidth(); }
  uint32_t cornerVertex(size_t corner) const { return wedgeVertex[cornerWedge[corner]]; }
};

// Builds a wedge mesh from an indexed triangle list. Fails (and leaves *mesh empty) on a null pointer,
// mismatched sizes, an index out of range or a non-finite value, with a message naming the array and
// element. Degenerate faces are dropped and counted in *report (which may be null).
Status buildWedgeMesh(const IndexedMeshView& input, const WeldOptions& weld, WedgeMesh* mesh,
                      BuildReport* report);

// An indexed triangle list with one output vertex per wedge: the form renderers and files want.
struct IndexedMesh {
  AttributeSchema schema;
  std::vector<float> positions;       // vertexCount × 3
  std::vector<float> attributes;      // vertexCount × m
  std::vector<uint32_t> indices;      // 3 per face
  std::vector<uint32_t> faceMaterials;
  std::vector<uint32_t> sourceVertex; // per output vertex: WedgeMesh::wedgeSource of its wedge
  size_t vertexCount() const { return positions.size() / 3; }
};

// Converts to an indexed list, dropping wedges no face uses; vertex order follows first use by faces.
void toIndexedMesh(const WedgeMesh& mesh, IndexedMesh* out);

// A borrowed view of an indexed mesh, for buildWedgeMesh (valid while `mesh` lives and is unchanged);
// empty attribute and material arrays become null pointers.
IndexedMeshView viewOf(const IndexedMesh& mesh);

}  // namespace lodkit
