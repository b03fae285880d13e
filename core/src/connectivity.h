// Connectivity of a wedge mesh during simplification: corner rings around vertices and half-edge twins.
//
// Corner c = 3f + k is face f's k-th corner. The half-edge of corner c runs from vertex(c) to
// vertex(next(c)); `opposite[c]` is the corner of the twin half-edge, kBoundary for an open edge, or
// kNonManifold when the edge has more than two faces or two faces of the same orientation.
// Corners around a vertex form a singly-linked circular list (`nextAroundVertex`); an edge collapse
// splices two lists in O(1). Corners of deleted faces are unlinked by the collapse that deletes them (purgeRing).
#pragma once

#include <cstdint>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::detail {

constexpr uint32_t kNone = 0xffffffffu;
constexpr uint32_t kBoundary = 0xfffffffeu;
constexpr uint32_t kNonManifold = 0xfffffffdu;

inline uint32_t nextCorner(uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
inline uint32_t prevCorner(uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }
inline uint32_t faceOf(uint32_t c) { return c / 3; }
inline bool isTwin(uint32_t opposite) { return opposite < kNonManifold; }

enum VertexFlag : uint8_t {
  kVertexBoundary = 1,  // on an open boundary
  kVertexComplex = 2,   // non-manifold (several fans, or on a non-manifold edge): never collapsed
  kVertexLocked = 4,    // never moves
  kVertexDead = 8,      // removed by a collapse
  kVertexVetoed = 16,   // an edge here left the heap on a veto that a nearby collapse may lift
  kVertexSmooth = 32,   // interior, manifold, one wedge: no edge is sharp at this end
  kVertexFrozen = 64,   // no edge here collapses (a region's border, region_simplify.h)
};


struct Connectivity {
  std::vector<uint32_t> opposite;          // per corner
  std::vector<uint32_t> nextAroundVertex;  // per corner
  std::vector<uint32_t> firstCorner;       // per vertex, kNone when it has no faces
  std::vector<uint8_t> faceAlive;          // per face
  std::vector<uint8_t> vertexFlags;        // per vertex
};

// Builds rings, twins and vertex flags (boundary, complex, locked from mesh.vertexLocked; with
// lockBorders, boundary vertices are locked too; frozen from `frozen`, per vertex, when given). O(F).
void buildConnectivity(const WedgeMesh& mesh, bool lockBorders, const uint8_t* frozen, Connectivity* out);

// Recomputes kVertexBoundary and kVertexSmooth of `vertex` from its ring, and kVertexDead when it has no
// faces left. O(ring length).
void refreshVertexFlags(const WedgeMesh& mesh, Connectivity& conn, uint32_t vertex);

// Unlinks the corners of dead faces from the ring of `vertex`; O(ring length).
void purgeRing(Connectivity& conn, uint32_t vertex);

// Calls visit(corner) for every corner around `vertex`. Precondition: the ring holds no dead corners —
// applyCollapse purges the rings of every vertex whose faces it kills. `visit` must not change rings.
template <class Visit>
void forEachCorner(const Connectivity& conn, uint32_t vertex, Visit&& visit) {
  const uint32_t first = conn.firstCorner[vertex];
  if (first == kNone) return;
  uint32_t c = first;
  do {
    visit(c);
    c = conn.nextAroundVertex[c];
  } while (c != first);
}

// Splices the corner ring of `from` into the ring of `into` (both non-empty). O(1).
void spliceRings(Connectivity& conn, uint32_t into, uint32_t from);

}  // namespace lodkit::detail
