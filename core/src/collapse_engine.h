// The edge-collapse engine: one context shared by the named stages of simplify() (see simplifier.cpp).
//
// The context is three things: the Setup, fixed once prepareSimplification returns (options, attribute
// rules, quadric layout); the mesh state, which only applyCollapse changes (positions, connectivity,
// quadrics, heap, counters); and a Workspace of scratch arrays sized once and reused, which carry no
// meaning from one call to the next. What is known about one candidate collapse is an Evaluation value:
// evaluateCandidate returns it, the vetoes read it, applyCollapse applies it — never "whatever was
// evaluated last".
//
// A candidate collapse is a canonical half-edge (the lower-numbered corner of a twin pair, or a boundary
// half-edge). Its cost is the minimum of the vertex quadric of equation 4 over the unified wedges;
// candidates wait in an indexed heap ordered by that cost, then pass the veto predicates, then apply.
//
// Memory-based, keys are lazy: a collapse does not re-evaluate the edges around the new vertex, it leaves
// their old keys in the heap and every candidate is re-evaluated when it reaches the top, filed again if
// it got dearer. An old key is a lower bound there (the vertex quadric only gains terms:
// min (Q₁+Q₂+Q_u) ≥ min (Q₂+Q_u)), so the order is that of eager re-evaluation at a fraction of the
// evaluations. Memoryless costs move both ways and a stale key misorders collapses (cow at 2 %: +60 %
// rms), so there the edges around the new vertex are ranked again at once — by a lower bound of their
// new cost where one is cheap (lowerBoundOfCost: a smooth pair's unconstrained minimum, a third of an
// evaluation), evaluated exactly when it reaches the top and filed again if dearer. The pop then takes
// the cheapest exact cost, as eager evaluation would, at a fraction of the evaluations.
//
// High valence: a collapse touches the rings of its endpoints, the apexes of its dying faces and its
// neighbours, so a vertex of valence n (a 20,000-face TRIANGLE_FAN's centre, an n-gon triangulated from
// one corner) made every collapse near it cost O(n) and the run O(n²). A vertex of more than kHeavyRing
// faces is heavy (connectivity.h): no edge at it is a candidate (Veto::Valence), and collapses next to it
// skip what only its own edges would read — its flags beyond the ring itself, volume sum and memoryless
// wedge quadrics — so each costs O(1) there. Collapses around it shrink its ring; at kLightRing faces it is
// released: refreshed, and its edges ranked. When nothing else can collapse and the target is not met,
// every heavy vertex is released for good (releaseHeavyVertices), so no target the topology allows is
// given up; a vertex never becomes heavy again in that run.
//
// The metric is a compile-time policy (quadric_metric.h): the hot functions are templates instantiated
// once for the sparse quadric (Hoppe 1999, GH97) and once for the dense one (GH98).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "connectivity.h"
#include "indexed_heap.h"
#include "linear_algebra.h"
#include "lodkit/simplify.h"
#include "placement.h"
#include "sparse_quadric.h"

namespace lodkit::detail {

// How the attribute floats enter the quadrics: pre-scaled by their group weight, in the cost or not
// (GH97, weight 0), and how they are constrained after placement.
struct AttributeRules {
  uint32_t m = 0;
  std::vector<double> scale;  // per float: α of its group (1 for a weight-0 group)
  // The attributes the quadrics carry, a prefix of the m: all of them, but with Endpoints placement only
  // up to the last one in the cost — attributes outside the cost enter a quadric only through B and e, to
  // be placed by projection, and kept endpoints place nothing (the drop-in's hidden vertex index).
  uint32_t quadricWidth = 0;
  // Endpoints placement with every attribute in the cost: a wedge with no counterpart at the kept
  // endpoint may take a kept wedge's attributes (placeAttributesAndCost) — the cost sees what that does.
  // With an attribute outside the cost (the drop-in's hidden vertex index, a weight-0 group) it may not,
  // unless SimplifyOptions::permissive.
  bool adoptKeptWedges = false;
  double weightScale = 1.0;     // SimplifyOptions::meshoptWeights: the factor applied to the weights
  std::vector<uint8_t> inCost;  // per float
  std::vector<AttributeGroup> groups;
};

// What one run is: fixed once prepareSimplification returns.
struct Setup {
  SimplifyOptions options;
  AttributeRules rules;
  bool dense = false;          // GH98
  uint32_t quadricSize = 0;    // doubles per wedge/group quadric
  uint32_t frameSize = 0;      // doubles per face frame (sparse metrics), else 0
  double foldOverCos = 0.5;    // cos(maxNormalRotationDeg)
  Vec3 center = Vec3::Zero();  // normalized = (p − center) / scale
  double scale = 1.0;
};

// Everything evaluateCandidate found out about one candidate collapse (v1, v2) → v.
struct Evaluation {
  uint32_t halfEdge = kNone;
  uint32_t v1 = kNone, v2 = kNone;  // v1 survives (keeps its index); v2 is removed
  uint32_t f1 = kNone, f2 = kNone;  // the faces that disappear (f2 = kNone on a boundary edge)
  uint32_t keptEndpoint = kNone;    // with a locked vertex or Endpoints placement: whose position is kept
  Vec3 origin = Vec3::Zero();       // edge midpoint: the local frame of the evaluation
  Vec3 offset = Vec3::Zero();       // the new position, relative to origin
  double cost = 0.0;
  double error = 0.0;
  PlacementPath path = PlacementPath::Optimal;

  // Figure 5's unification: the distinct wedges around v1, then v2, and the unified wedge of each.
  std::vector<uint32_t> wedges;
  std::vector<uint8_t> wedgeAtV1;
  std::vector<uint32_t> wedgeMaterial;  // per wedge, its faces' material, when adoptKeptWedges (not for a smooth pair)
  std::vector<uint32_t> wedgeGroup;
  uint32_t groupCount = 0;
  std::vector<uint8_t> groupSurvives;   // per unified wedge: keeps a face after the collapse
  std::vector<double> groupQuadrics;    // groupCount × quadricSize, in the local frame
  std::vector<double> groupAttributes;  // groupCount × m, scaled, as placed
  // With a kept endpoint (keptEndpoint != kNone), per unified wedge: its attributes were solved here, not
  // taken from a kept wedge. Without one every group's are.
  std::vector<uint8_t> groupPlaced;
  std::vector<uint32_t> groupAdopts;  // Endpoints, while placing: the kept wedge's group it joins, or kNone
};

enum class Veto : uint8_t {
  None,
  LinkCondition,
  FoldOver,
  DegenerateFace,
  Tetrahedron,
  ComponentRemoval,
  Locked,
  NonManifold,
  Seam,
  Valence,   // an endpoint is heavy (high valence, above)
  NonFinite  // the cost overflowed (attribute or coordinate values near the float range's end)
};

// A vertex and its copies (SimplifyContext::weldPeer), named by the lowest-numbered, around another
// vertex: the faces there that touch it.
struct WeldedNeighbour {
  uint32_t weld, faces;
};

// Scratch arrays, sized once per run and reused: no allocation per collapse, no meaning between calls.
struct Workspace {
  std::vector<uint32_t> wedgeStamp, wedgeLocal;  // per wedge: a local index, valid while the stamp matches
  uint32_t stamp = 0;
  std::vector<uint32_t> vertexStamp;  // per vertex: marks of the current ring walk
  std::vector<uint32_t> vertexLocal;  // per vertex: a local index, valid while the stamp matches
  uint32_t vertexMark = 0;
  std::vector<uint8_t> wedgeSurvives;    // per local wedge, while grouping
  std::vector<uint8_t> groupHasKept;     // per group: has a wedge of the kept endpoint
  std::vector<uint32_t> parent;          // union-find over local wedges
  std::vector<double> cornerAttributes;  // 3 × m, scaled
  std::vector<double> faceFrame;         // frameSize: one face's frame (sparse_quadric.h)
  std::vector<double> faceOffsets;       // faceOffsetCount: its planes' values at the origin
  std::vector<double> faceQuadric;       // quadricSize: one face's area·Q_f, when there is no cache
  std::vector<double> pairQuadric;       // quadricSize: a smooth pair's unified quadric, ranking only
  std::vector<double> pairAttributes;    // m: its placed attributes, ranking only
  std::vector<uint32_t> neighbours;
  std::vector<uint32_t> changedNeighbours;  // memoryless, kept endpoint: the dropped one's neighbours
  std::vector<uint32_t> groupRepresentative;
  std::vector<uint32_t> groupRenumber;  // mergeAdoptedGroups
  std::vector<uint32_t> groupMaterial;  // placeAttributesAndCost, adopting kept wedges
  std::vector<WeldedNeighbour> weldRing1, weldRing2;  // weldedLinkConditionHolds
  std::vector<uint32_t> edgesToRank;  // canonical half-edges, each once: queued while edgeStamp = edgeMark
  std::vector<uint32_t> edgeStamp;    // per half-edge
  uint32_t edgeMark = 0;
  std::vector<uint32_t> released;  // heavy vertices a collapse made light again
  struct FanFace {
    uint32_t outer[2];        // the face's vertices other than the collapsing one
    uint32_t previousWith[2];  // the fan face before it holding outer[k] (2 × face + slot), or kNone
    Vec3 normal;              // unit normal after the collapse
  };
  std::vector<FanFace> fan;  // fold-over check
  Evaluation ranking;        // rankCandidate's
};

struct SimplifyContext {
  Setup setup;

  // The mesh state.
  WedgeMesh* mesh = nullptr;
  std::vector<double> positions;         // normalized: (p − center) / scale
  std::vector<uint32_t> positionSource;  // per vertex: the input vertex whose exact position it still has
  // The copies of split non-manifold vertices (manifold_split.h, weldedCopies): per vertex the next of its
  // copies in a cycle, itself when it has none; empty when there are none. The link condition treats a
  // vertex and its copies as one.
  std::vector<uint32_t> weldPeer;
  Connectivity conn;
  // quadricSize per wedge, normalized coordinates. Memory-based: summed over the original faces and
  // accumulated by collapses. Memoryless: rebuilt from the current faces around every vertex whose faces
  // a collapse changed (v and its neighbours), so an evaluation only sums the wedges of its two rings.
  std::vector<double> wedgeQuadrics;
  // Memoryless, sparse metrics: per face, its area·Q_f (quadricSize doubles, origin at zero) as of the
  // face's last change — a wedge quadric is the sum of its faces' (and its sharp edges'), and a collapse
  // recomputes only the faces it changed (those around the new vertex).
  std::vector<double> faceQuadrics;
  // With preserveVolume and optimal placement (volume_constraint.cpp): per face N_f = (area/3)·n, per
  // vertex S_v, their sum over its current faces — refreshed for the faces around the new vertex, and
  // for it and its neighbours, after every collapse.
  std::vector<double> faceVolume, vertexVolume;
  IndexedHeap heap;
  size_t liveFaces = 0;
  uint32_t heavyRing = kHeavyRing;  // a vertex with more faces becomes heavy; none once all are released

  // Endpoints placement: what refineEndpoints needs of the input (empty otherwise).
  struct Input {
    std::vector<uint32_t> mergedInto;   // per vertex: the vertex a collapse merged it into, or kNone
    std::vector<uint32_t> wedgeVertex;  // per wedge
    std::vector<uint32_t> material;     // per vertex: its faces' one material, kNone if several or none
    std::vector<double> quadrics;       // per wedge, before the first collapse
    std::vector<double> positions;      // normalized
  } input;
  size_t refinedVertices = 0;
  size_t splitVertices = 0;  // added by splitNonManifoldVertices

  size_t collapses = 0;
  size_t evaluations = 0;
  size_t lowerBounds = 0;  // candidates filed by lowerBoundOfCost instead of an evaluation
  double lastError = 0.0, worstError = 0.0;
  RejectionCounts rejected;
  RejectionCounts blocking;  // collapseUntilTarget, when vetoes stopped it (SimplifyResult::blocking)

  mutable Workspace work;

  // Tests only (golden traces, validation after every collapse): called after each applied collapse.
  void (*afterCollapse)(const SimplifyContext& ctx, const Evaluation& applied, void* user) = nullptr;
  void* afterCollapseUser = nullptr;
};

// Vertex position in normalized coordinates.
inline Vec3 positionOf(const SimplifyContext& ctx, uint32_t v) {
  return {ctx.positions[3 * size_t(v)], ctx.positions[3 * size_t(v) + 1], ctx.positions[3 * size_t(v) + 2]};
}

// Whether the half-edge of corner c is a discontinuity: an open boundary, a non-manifold edge, or an
// edge across which the wedges differ at either end (creases, seams, material borders).
bool isSharp(const SimplifyContext& ctx, uint32_t c);
// The same for a half-edge whose vertices the caller knows (from = vertex of c, to = vertex of next(c)).
bool isSharpBetween(const SimplifyContext& ctx, uint32_t c, uint32_t from, uint32_t to);

// The edge quadric of section 5 for the half-edge of corner c in its face, in the frame of `origin`.
GeometricQuadric edgeQuadric(const SimplifyContext& ctx, uint32_t c, const Vec3& origin);

// The first `count` scaled attributes of a wedge (m for all; rules.quadricWidth for what quadrics read).
inline void scaledAttributes(const SimplifyContext& ctx, uint32_t wedge, uint32_t count, double* out) {
  const AttributeRules& rules = ctx.setup.rules;
  const float* raw = ctx.mesh->wedgeAttributes.data() + size_t(wedge) * rules.m;
  for (uint32_t j = 0; j < count; ++j) out[j] = double(raw[j]) * rules.scale[j];
}

// into[k] += from[k], into[k] = from[k] and into[k] = a[k] + b[k] for k < n: the quadrics' coefficient
// loops (the arrays never overlap, which lets the compiler vectorize them).
inline void addCoefficients(double* __restrict into, const double* __restrict from, uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) into[k] += from[k];
}
inline void setCoefficients(double* __restrict into, const double* __restrict from, uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) into[k] = from[k];
}
inline void sumCoefficients(double* __restrict into, const double* __restrict a, const double* __restrict b,
                            uint32_t n) {
  for (uint32_t k = 0; k < n; ++k) into[k] = a[k] + b[k];
}

// Stage "fill quadrics": every wedge's quadric from the faces around its vertex — per corner, area·Q_f
// of its face plus the edge quadrics of the face's sharp or boundary half-edges at that corner.
void fillWedgeQuadrics(SimplifyContext& ctx);

// The same for the wedges of one vertex, from the mesh as it is now (memoryless: after a collapse, for v
// and each of its neighbours). Sparse metrics sum the cached face quadrics as they are.
void refreshWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex);

// g_VOL and d_VOL of section 6.2 for a candidate, from the per-vertex volume sums (volume_constraint.cpp).
VolumeConstraint volumeConstraint(const SimplifyContext& ctx, const Evaluation& candidate);
// Recomputes one face's N_f from its corners, and one vertex's S_v from its faces' N_f.
void refreshFaceVolume(SimplifyContext& ctx, uint32_t face);
void refreshVertexVolume(SimplifyContext& ctx, uint32_t vertex);

// Memoryless, sparse metrics: recomputes the cached quadrics of the faces around `vertex`.
void refreshFaceQuadrics(SimplifyContext& ctx, uint32_t vertex);

// Evaluates the collapse of a canonical half-edge: unifies wedges (Figure 5), assembles the variable-size
// vertex quadric (equation 4), places the vertex (placement.h) and its wedges' attributes, into *out.
// Returns a veto when the collapse is impossible whatever the placement (non-manifold, locked, a seam under
// Endpoints placement); *out then names the edge (halfEdge, v1, v2) but nothing more. Changes no state.
//
// A wedge whose faces all die (v2's only wedge when v2 has just f1 and f2, e.g. a border vertex of
// valence 3) leaves no attributes to place, but its quadric still holds faces and border edges (all it
// accumulated, memory-based), so it stays in the position's cost with its attributes free; memory-based,
// its reduced quadric also passes to a surviving wedge (applyCollapse). Dropping it let border vertices
// wander inwards at no cost (mesh_with_border lost 30 % of its area at 100 faces).
Veto evaluateCandidate(const SimplifyContext& ctx, uint32_t halfEdge, Evaluation* out);

// The same cost, error, offset and veto for ranking, which reads nothing else: for a smooth pair placed
// freely (the common case) *out's per-wedge fields are left empty, and no list is built.
Veto evaluateCost(const SimplifyContext& ctx, uint32_t halfEdge, Evaluation* out);

// Memoryless ranking (above): a lower bound of the cost evaluateCandidate would give the canonical
// half-edge, far cheaper than the cost — for a smooth pair placed freely, sparse metrics — or false when
// there is none (then the cost is evaluated). Pure.
bool lowerBoundOfCost(const SimplifyContext& ctx, uint32_t halfEdge, double* bound);

// One surviving face (a, b, moving corner) when its corner moves from `from` to `to`: DegenerateFace when
// twice its area falls below 1e-12 of its longest edge squared (far below any sliver a renderer would
// still draw, but above roundoff), FoldOver when its normal turns by more than acos(cosLimit), else None
// with its unit normal after the move in *normal. Always writes twice its area vector before the move,
// (a − from) × (b − from), to *before. Pure.
Veto checkMovedFace(const Vec3& a, const Vec3& b, const Vec3& from, const Vec3& to, double cosLimit,
                    Vec3* normal, Vec3* before);

// cos(maxNormalRotationDeg): the fold-over limit of checkMovedFace.
inline double foldOverCosine(const SimplifyOptions& options) {
  return std::cos(options.maxNormalRotationDeg * 3.14159265358979323846 / 180.0);
}

// The veto predicates, applied to an evaluated candidate against the mesh as it is. Pure.
Veto checkVetoes(const SimplifyContext& ctx, const Evaluation& candidate);

// Applies an evaluated, unvetoed candidate and refreshes the heap around it.
void applyCollapse(SimplifyContext& ctx, const Evaluation& candidate);

// (Re-)evaluates a canonical half-edge and files it in the heap (or removes it when vetoed).
void rankCandidate(SimplifyContext& ctx, uint32_t halfEdge);

// Takes a vetoed candidate out of the heap; a veto that a nearby collapse may lift marks its endpoints
// so the next collapse next to them ranks it again.
void dropVetoed(SimplifyContext& ctx, const Evaluation& candidate, Veto veto);

// Releases every heavy vertex (refreshes it and ranks its edges) and lets none become heavy again: the
// fallback when nothing else can collapse. Returns whether it ranked an edge.
bool releaseHeavyVertices(SimplifyContext& ctx);

// Adds one to the counter of a veto in *counts.
void countVeto(RejectionCounts* counts, Veto veto);

// The canonical half-edge of corner c's edge, or kNone for a non-manifold edge.
inline uint32_t canonicalHalfEdge(const Connectivity& conn, uint32_t c) {
  const uint32_t opposite = conn.opposite[c];
  if (opposite == kNonManifold) return kNone;
  if (opposite == kBoundary) return c;
  return c < opposite ? c : opposite;
}

// What a run of `options` on `mesh` is: the options checked, the normalization and the attribute rules.
Status makeSetup(const WedgeMesh& mesh, const SimplifyOptions& options, Setup* setup);

// Stages 1–6 of simplify(): checks the options, normalizes, builds connectivity and quadrics, ranks every
// candidate. With `fixed`, the normalization and attribute rules are taken from it instead of *mesh (a
// region of a larger mesh is simplified in that mesh's units and weights); the options still come from
// `options`. `frozen` (per vertex, optional) marks vertices no collapse may touch: a region's border.
// Exposed for tests that drive single collapses.
Status prepareSimplification(WedgeMesh* mesh, const SimplifyOptions& options, SimplifyContext* ctx,
                             const Setup* fixed = nullptr, const uint8_t* frozen = nullptr);

// The main loop: collapses until `target` faces remain, nothing can be collapsed, or (region passes,
// region_simplify.h) every candidate's cost exceeds maxCost; why it stopped.
StopReason collapseUntilTarget(SimplifyContext& ctx, size_t target, double maxCost = INFINITY);

// The target face count of `options` on a mesh of `faces` faces (0: none, error bound or vetoes stop).
size_t targetFaceCount(const SimplifyOptions& options, size_t faces);

// Endpoints placement (endpoint_refinement.cpp): keeps what refineEndpoints needs of the input, before
// the first collapse; after the last, moves surviving vertices to merged input vertices that fit better.
void recordInputForRefinement(SimplifyContext& ctx);
void refineEndpoints(SimplifyContext& ctx);

// The last stage: compacts the mesh and restores input units.
void finishSimplification(SimplifyContext* ctx);

// simplify() on a context the caller made (tests set its afterCollapse hook first).
SimplifyResult runSimplification(WedgeMesh* mesh, const SimplifyOptions& options, SimplifyContext* ctx);

}  // namespace lodkit::detail
