// lodkit/simplify.h — edge-collapse simplification of a wedge mesh (Hoppe 1999).
//
// The pipeline, each stage a named step sharing one context (core/src/simplifier.cpp):
//   normalize to the unit cube → build connectivity → classify vertices → fill quadrics
//   → rank collapses → collapse until a target is met → compact → restore scale.
// Default = the paper's full scheme: the new quadric, memoryless, volume preserving.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lodkit/status.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit {

enum class Metric : uint8_t {
  GH97,     // Garland–Heckbert 1997: geometric quadric ranks and places; attributes follow by projection
  GH98,     // Garland–Heckbert 1998: dense (3+m)-dimensional quadric (at most 16 attribute floats)
  Hoppe99,  // Hoppe 1999: sparse quadric, attribute error at the projection in R³ (11 + 4m numbers)
};

enum class Placement : uint8_t {
  Optimal,    // position and every wedge's attributes minimize the quadric (paper, section 4)
  Endpoints,  // the collapse keeps one endpoint's position and wedges: output vertices are input vertices
};

// Called now and then with the fraction of the planned collapses done (0..1); return false to stop.
using ProgressCallback = std::function<bool(double fraction)>;

struct SimplifyOptions {
  Metric metric = Metric::Hoppe99;
  bool memoryless = true;      // section 6.1: quadrics from the mesh simplified so far
  bool preserveVolume = true;  // section 6.2: one Lagrange multiplier keeps the enclosed volume
  Placement placement = Placement::Optimal;

  // Targets: simplification stops at whichever is reached first. targetFaces = 0 and targetRatio = 0
  // mean "as far as the error bound and the vetoes allow".
  size_t targetFaces = 0;
  double targetRatio = 0.0;  // of the input face count; used when targetFaces = 0
  // Largest allowed collapse error, as a distance relative to the mesh's largest bounding-box extent
  // (the error of a collapse is sqrt(quadric / area of its neighbourhood)).
  double maxError = std::numeric_limits<double>::infinity();

  // α per attribute group of the schema (paper, section 4: attributes are pre-multiplied by α after the
  // mesh is scaled into the unit cube). Empty: defaultAttributeWeight(kind) for every group.
  std::vector<float> attributeWeights;
  // attributeWeights are meshoptimizer's (meshopt_simplifyWithAttributes), not α: each is multiplied by
  // √(A₀ / √r) — A₀ the mean area of a vertex's faces in the unit cube, r the target ratio (1 without a
  // target) — so attributes weigh against positions as they do there (derivation in simplifier.cpp,
  // meshoptWeightScale). For meshoptimizer-shaped callers: the drop-in and the JS LodkitSimplifier.
  // Ignored when attributeWeights is empty (the defaults are α).
  bool meshoptWeights = false;

  // Edge quadrics (section 5, after [GH98]): a plane through the edge perpendicular to the face, scaled
  // by the squared edge length times this weight, added to the corners of the edge.
  double boundaryWeight = 1.0;   // open-boundary edges
  double sharpEdgeWeight = 1.0;  // edges across which wedges differ (creases, seams, material borders)

  bool lockBorders = false;           // vertices on open boundaries never move
  // Straight open borders keep their shape (ours, not the paper's): a collapse at a vertex whose two
  // border edges are collinear places the vertex on that line, and a collapse along such a line into a
  // corner keeps the corner. Curved borders are left to the boundary quadric. Without it a large
  // attribute weight lets border vertices drift off a straight outline (the Table 2 grid).
  bool keepStraightBorders = true;
  // Endpoints placement (ours, not the paper's): after the last collapse each vertex may move to any input
  // vertex merged into it when that lowers both how far the input lies from the result (Hoppe 1993's
  // E_dist, with attributes) and the merged faces' quadric. Lowers the section-7 rms by up to ~20 % at
  // 1/50 (bench/README); costs up to about half again the time.
  bool refineEndpoints = true;
  // Endpoints placement: a wedge with no counterpart at the kept endpoint (a seam's far side, a faceted
  // face) may take a kept wedge's attributes even when some attribute is outside the cost — one the cost
  // cannot see then changes unmeasured (meshoptimizer's meshopt_SimplifyPermissive). Without it that is
  // allowed only when every attribute is in the cost.
  bool permissive = false;
  // The last resort (issue 14, item 4; core/src/vertex_clustering.h): a run that stops more than 5 % above
  // its face target is finished by attribute-aware vertex clustering, which merges what no edge collapse
  // may (nearby parts, fold-prone CAD faces) and moves vertices off the surface more than collapses do.
  // Optimal placement only; SimplifyResult::clustered says when it ran.
  bool allowSloppy = false;
  double maxNormalRotationDeg = 60.0; // veto a collapse that turns a surviving face's normal by more
  bool allowComponentRemoval = false; // allow collapses that delete the last faces around a vertex

  // Threads to use: 0 = every core, 1 = the calling thread only. The output is the same for every value:
  // meshes of at least 200,000 faces are simplified in regions fixed by the mesh alone (memoryless with
  // optimal placement; core/src/region_simplify.h), which threads share out; smaller ones use one.
  unsigned threads = 0;

  ProgressCallback progress;  // optional; with threads, called from one thread at a time
};

// Why candidate collapses were refused (a candidate may be counted once per time it reached the top).
struct RejectionCounts {
  size_t linkCondition = 0;     // would make the surface non-manifold
  size_t foldOver = 0;          // a surviving face would turn by more than maxNormalRotationDeg
  size_t degenerateFace = 0;    // a surviving face would have no area
  size_t tetrahedron = 0;       // would collapse a tetrahedron (duplicate faces)
  size_t componentRemoval = 0;  // would delete the last faces around a vertex
  size_t locked = 0;            // both endpoints locked
  size_t nonManifold = 0;       // touches a non-manifold edge or vertex of the input
  size_t seam = 0;              // Endpoints placement: a wedge would need a position no input vertex has
  size_t highValence = 0;       // an endpoint has more than 128 faces: waits until its ring shrinks to 64
  size_t nonFinite = 0;         // the cost overflowed (values near the end of the float range)
  size_t total() const {
    return linkCondition + foldOver + degenerateFace + tetrahedron + componentRemoval + locked +
           nonManifold + seam + highValence + nonFinite;
  }
  void add(const RejectionCounts& o) {
    linkCondition += o.linkCondition;
    foldOver += o.foldOver;
    degenerateFace += o.degenerateFace;
    tetrahedron += o.tetrahedron;
    componentRemoval += o.componentRemoval;
    locked += o.locked;
    nonManifold += o.nonManifold;
    seam += o.seam;
    highValence += o.highValence;
    nonFinite += o.nonFinite;
  }
};

enum class StopReason : uint8_t {
  TargetReached,    // the face target was met
  ErrorBound,       // every remaining collapse would exceed maxError
  NoValidCollapse,  // every remaining collapse was vetoed (fold-overs, locks, seams, ...)
  Cancelled,        // the progress callback asked to stop
  TopologyLimit,    // every remaining collapse would change the surface's topology (link condition,
                    // tetrahedron, a component's last faces): each part is as small as edge collapses get it
};

struct SimplifyResult {
  Status status;
  StopReason stopReason = StopReason::TargetReached;
  size_t initialFaces = 0;
  size_t targetFaces = 0;  // what the options asked for on this mesh (0: none, an error bound or vetoes stop)
  size_t finalFaces = 0;
  size_t collapses = 0;
  size_t evaluations = 0;   // candidate collapses evaluated (the main cost: about evaluations / collapses per collapse)
  size_t lowerBounds = 0;   // memoryless: candidates ranked by a cheap lower bound of their cost instead
  double finalError = 0.0;  // error of the last collapse performed (relative, see maxError)
  double maxError = 0.0;    // largest error of any collapse performed (relative)
  double scale = 1.0;       // the mesh's largest bounding-box extent: relative × scale = absolute
  size_t refinedVertices = 0;  // Endpoints placement: vertices refineEndpoints moved
  double attributeWeightScale = 1.0;  // the factor meshoptWeights applied to attributeWeights, else 1
  size_t splitVertices = 0;  // vertices added splitting non-manifold vertices into fans (locked, welded)
  RejectionCounts rejected;  // every veto met on the way (an edge vetoed again later counts again)
  // When the run stopped with vetoes alone left (NoValidCollapse, TopologyLimit): what vetoes each
  // remaining edge, one count per edge.
  RejectionCounts blocking;
  // allowSloppy: vertex clustering finished the run, from greedyFaces (the faces collapsing stopped at;
  // stopReason still says why it stopped there).
  bool clustered = false;
  size_t greedyFaces = 0;
};

// The names reports use: "targetReached", "errorBound", "noValidCollapse", "cancelled", "topologyLimit".
const char* stopReasonName(StopReason reason);

// One veto's count under its report name ("linkCondition", "foldOver", …: RejectionCounts' field names).
struct NamedCount {
  const char* name;
  size_t count;
};
constexpr size_t kVetoKinds = 10;
std::array<NamedCount, kVetoKinds> namedRejections(const RejectionCounts& rejected);

// Whether a run stopped more than 5 % above a face target it was given (the pipeline warns then).
bool missedTarget(const SimplifyResult& result);

// Why a run that missed its target stopped, in one sentence, e.g. "stopped at 2,942 faces for a target of
// 1,545: every remaining collapse was vetoed (1,210 at seams, 88 fold-overs)"; when vertex clustering
// finished it, that too ("collapses stopped at 6,795 faces for a target of 4,735: …; vertex clustering
// finished at 4,702"); empty otherwise.
std::string describeStop(const SimplifyResult& result);

// Simplifies *mesh in place. On success the mesh is compacted (no unused vertices or wedges, vertex and
// wedge order follows first use by faces). On cancellation the mesh is valid and as simplified as it
// got; status says Cancelled. Memory: O(faces), allocated once up front.
SimplifyResult simplify(WedgeMesh* mesh, const SimplifyOptions& options);

}  // namespace lodkit
