// Connectivity of a wedge mesh during simplification: corner rings around vertices and half-edge twins.
//
// Corner c = 3f + k is face f's k-th corner. The half-edge of corner c runs from vertex(c) to
// vertex(next(c)); `opposite[c]` is the corner of the twin half-edge, kBoundary for an open edge, or
// kNonManifold when the edge has more than two faces or two faces of the same orientation.
// Corners around a vertex form a doubly-linked circular list (`nextAroundVertex`, `prevAroundVertex`) of
// `ringSize` corners: an edge collapse splices two lists and unlinks the corners of the faces it deletes,
// each in O(1), whatever the valence (a 20,000-face fan once made every collapse walk its centre's ring).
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

// The corner at vertex v of the face of partner half-edge p, which runs v → u or u → v.
inline uint32_t cornerAt(const WedgeMesh& mesh, uint32_t p, uint32_t v) {
  return mesh.cornerVertex(p) == v ? p : nextCorner(p);
}

// Union-find: the root of x, halving the path on the way.
inline uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

enum VertexFlag : uint8_t {
  kVertexBoundary = 1,  // on an open boundary
  kVertexComplex = 2,   // non-manifold (several fans, or on a non-manifold edge): never collapsed
  kVertexLocked = 4,    // never moves
  kVertexDead = 8,      // removed by a collapse
  kVertexVetoed = 16,   // an edge here left the heap on a veto that a nearby collapse may lift
  kVertexSmooth = 32,   // interior, manifold, one wedge: no edge is sharp at this end
  kVertexFrozen = 64,   // no edge here collapses (a region's border, region_simplify.h)
  kVertexHeavy = 128,   // more than kHeavyRing faces: no edge here collapses until its ring shrinks
};

// Valence limits (collapse_engine.h, "High valence"): a vertex with more faces than kHeavyRing is heavy;
// it becomes ordinary again at kLightRing or fewer.
constexpr uint32_t kHeavyRing = 128;
constexpr uint32_t kLightRing = 64;


struct Connectivity {
  std::vector<uint32_t> opposite;          // per corner
  std::vector<uint32_t> nextAroundVertex;  // per corner
  std::vector<uint32_t> prevAroundVertex;  // per corner
  std::vector<uint32_t> firstCorner;       // per vertex, kNone when it has no faces
  std::vector<uint32_t> ringSize;          // per vertex: the corners in its ring
  std::vector<uint8_t> faceAlive;          // per face
  std::vector<uint8_t> vertexFlags;        // per vertex
  size_t sameDirectionEdges = 0;           // edges whose two faces run them the same way (orientation.h)
};

// Per corner, the other half-edge of its edge when exactly two faces share the edge (in either direction),
// kBoundary when it is the only one, kNonManifold when three or more do. Bucketed on the lower vertex,
// matched within a bucket: O(corners), and O(corners · log) at worst (one vertex in every face).
std::vector<uint32_t> edgePartners(const WedgeMesh& mesh);

// Builds rings, twins and vertex flags (boundary, complex, locked from mesh.vertexLocked; with
// lockBorders, boundary vertices are locked too; frozen from `frozen`, per vertex, when given; heavy
// beyond kHeavyRing faces unless `heavyRing` says otherwise). O(F).
void buildConnectivity(const WedgeMesh& mesh, bool lockBorders, const uint8_t* frozen, Connectivity* out,
                       uint32_t heavyRing = kHeavyRing);

// Recomputes kVertexBoundary and kVertexSmooth of `vertex` from its ring, and kVertexDead when it has no
// faces left. O(ring length).
void refreshVertexFlags(const WedgeMesh& mesh, Connectivity& conn, uint32_t vertex);

// Unlinks corner c from the ring of `vertex` (its vertex); O(1). The ring's first corner, when unlinked,
// passes to the next one, so the survivors keep their order.
void unlinkCorner(Connectivity& conn, uint32_t vertex, uint32_t c);

// Calls visit(corner) for every corner around `vertex`. Precondition: the ring holds no dead corners —
// applyCollapse unlinks the corners of every face it kills. `visit` must not change rings.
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

// Splices the corner ring of `from` into the ring of `into` (both non-empty): `from`'s corners follow
// `into`'s first one. O(1).
void spliceRings(Connectivity& conn, uint32_t into, uint32_t from);

}  // namespace lodkit::detail
