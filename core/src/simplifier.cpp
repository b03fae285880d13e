// simplify(): the pipeline of named stages sharing one SimplifyContext.
//
//   checkOptions → chooseNormalization → deriveAttributeRules → normalizePositions → buildConnectivity
//   (→ orientConsistently, when two faces run an edge the same way; → splitNonManifoldVertices, when a
//   vertex is complex)
//   → fillWedgeQuadrics → rankAllCollapses → collapseUntilTarget → refineEndpoints (Endpoints placement) →
//   compact (restoring scale) (→ clusterToTarget, with allowSloppy, when the target was missed)
#include <algorithm>
#include <cmath>
#include <string>

#include "collapse_engine.h"
#include "dense_quadric.h"
#include "orientation.h"
#include "lodkit/simplify.h"
#include "manifold_split.h"
#include "region_simplify.h"
#include "vertex_clustering.h"
#include "sparse_quadric.h"

namespace lodkit::detail {
namespace {

Status checkOptions(const WedgeMesh& mesh, const SimplifyOptions& options) {
  const size_t groups = mesh.schema.groups.size();
  if (!options.attributeWeights.empty() && options.attributeWeights.size() != groups)
    return Status::failure(StatusCode::SizeMismatch,
                           "attributeWeights has " + std::to_string(options.attributeWeights.size()) +
                               " entries but the schema has " + std::to_string(groups) + " attribute groups");
  for (size_t g = 0; g < options.attributeWeights.size(); ++g) {
    const float w = options.attributeWeights[g];
    if (!(w >= 0.0f) || !std::isfinite(w))
      return Status::failure(StatusCode::InvalidArgument,
                             "attributeWeights[" + std::to_string(g) + "] must be a finite number >= 0");
    if (options.metric == Metric::GH98 && w == 0.0f)
      return Status::failure(StatusCode::InvalidArgument,
                             "attributeWeights[" + std::to_string(g) +
                                 "] is 0: the GH98 metric cannot carry unweighted attributes (use hoppe99)");
  }
  if (options.metric == Metric::GH98 && mesh.attributeWidth() > kMaxDenseAttributes)
    return Status::failure(StatusCode::TooManyAttributes,
                           "the GH98 metric supports at most " + std::to_string(kMaxDenseAttributes) +
                               " attribute floats; this mesh has " + std::to_string(mesh.attributeWidth()));
  if (!(options.targetRatio >= 0.0 && options.targetRatio <= 1.0))
    return Status::failure(StatusCode::InvalidArgument, "targetRatio must lie in [0, 1]");
  if (!(options.maxError >= 0.0))
    return Status::failure(StatusCode::InvalidArgument, "maxError must be >= 0");
  if (!(options.maxNormalRotationDeg > 0.0 && options.maxNormalRotationDeg <= 180.0))
    return Status::failure(StatusCode::InvalidArgument, "maxNormalRotationDeg must lie in (0, 180]");
  if (!(options.boundaryWeight >= 0.0) || !(options.sharpEdgeWeight >= 0.0))
    return Status::failure(StatusCode::InvalidArgument, "boundaryWeight and sharpEdgeWeight must be >= 0");
  const size_t corners = mesh.cornerWedge.size();
  if (corners != 3 * mesh.faceCount() || mesh.wedgeVertex.size() != mesh.wedgeSource.size() ||
      (!mesh.faceFlipped.empty() && mesh.faceFlipped.size() != mesh.faceCount()) ||
      mesh.wedgeAttributes.size() != mesh.wedgeCount() * mesh.attributeWidth() ||
      mesh.positions.size() != 3 * mesh.vertexCount())
    return Status::failure(StatusCode::SizeMismatch, "the wedge mesh's arrays disagree in size");
  for (size_t c = 0; c < corners; ++c)
    if (mesh.cornerWedge[c] >= mesh.wedgeCount())
      return Status::failure(StatusCode::IndexOutOfRange,
                             "cornerWedge[" + std::to_string(c) + "] is out of range");
  for (size_t w = 0; w < mesh.wedgeCount(); ++w)
    if (mesh.wedgeVertex[w] >= mesh.vertexCount())
      return Status::failure(StatusCode::IndexOutOfRange,
                             "wedgeVertex[" + std::to_string(w) + "] is out of range");
  return Status::success();
}

// Section 3: "for scale-invariance, the mesh is resized to tightly fit in the unit cube" — here centred
// on the origin, so stored quadrics stay well conditioned.
void chooseNormalization(const WedgeMesh& mesh, Setup* setup) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (size_t v = 0; v < mesh.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh.positions[3 * v + k]);
      hi[k] = std::max(hi[k], mesh.positions[3 * v + k]);
    }
  setup->center = mesh.vertexCount() ? Vec3(0.5 * (lo + hi)) : Vec3::Zero();
  const double extent = mesh.vertexCount() ? (hi - lo).maxCoeff() : 0.0;
  setup->scale = extent > 0.0 ? extent : 1.0;
}

bool hasComplexVertex(const Connectivity& conn) {
  for (uint8_t flags : conn.vertexFlags)
    if (flags & kVertexComplex) return true;
  return false;
}

void normalizePositions(SimplifyContext& ctx) {
  const WedgeMesh& mesh = *ctx.mesh;
  ctx.positions.resize(mesh.positions.size());
  ctx.positionSource.resize(mesh.vertexCount());
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    ctx.positionSource[v] = uint32_t(v);
    for (int k = 0; k < 3; ++k)
      ctx.positions[3 * v + k] = (mesh.positions[3 * v + k] - ctx.setup.center[k]) / ctx.setup.scale;
  }
}

}  // namespace

size_t targetFaceCount(const SimplifyOptions& options, size_t faces) {
  if (options.targetFaces > 0) return options.targetFaces;
  if (options.targetRatio > 0.0) return size_t(std::llround(options.targetRatio * double(faces)));
  return 0;
}

namespace {

// SimplifyOptions::meshoptWeights: the factor turning a meshoptimizer attribute weight w into α with the
// same balance of attribute against position.
//
// meshoptimizer (its quadricFromAttributes) weights a face's attribute quadric by the face's area and
// normalizes only the positional quadric, so at a vertex it prices a squared attribute deviation Δ² at
// A·w²·Δ² against a squared distance, A being the area of the faces merged into that vertex (unit-cube
// units): "a change of 1 in a weighted attribute across distance d is about a change of d in position".
// Hoppe's quadric prices (α·Δ)² against a squared distance per unit area, so the same balance is
// α = w·√A. A grows as the mesh coarsens, from the input's mean vertex fan A₀ = 3·area / vertices to
// about A₀ / r at the target ratio r, while α is one constant per run: the geometric mean of the two,
// α = w·√(A₀ / √r), is taken. Measured through lodkit_simplifyWithAttributes with the section-7 measure
// against npm meshoptimizer 1.3 on the same call (normals, weight 1; cow, fandisk, bunny, armadillo,
// mesh_with_border at 1/2, 1/10, 1/50; 100k samples): normal rms 0.81× and distance rms 0.68× its
// figures (geometric means), no case worse in either; α = w gave 0.75× and 1.23×, distances worse in 13
// of 15; the input's scale alone (√A₀) lost normals in 2 cases, the target's alone (√(A₀ / r)) distances
// in 1.
double meshoptWeightScale(const WedgeMesh& mesh, const Setup& setup) {
  if (mesh.vertexCount() == 0 || mesh.faceCount() == 0) return 1.0;
  auto normalized = [&](size_t corner) {
    const uint32_t v = mesh.cornerVertex(corner);
    return Vec3((Vec3(mesh.positions[3 * size_t(v)], mesh.positions[3 * size_t(v) + 1],
                      mesh.positions[3 * size_t(v) + 2]) -
                 setup.center) /
                setup.scale);
  };
  double area = 0.0;
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const Vec3 a = normalized(3 * f), b = normalized(3 * f + 1), c = normalized(3 * f + 2);
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  const double meanFan = 3.0 * area / double(mesh.vertexCount());
  const size_t target = targetFaceCount(setup.options, mesh.faceCount());
  const double ratio =
      target > 0 && target < mesh.faceCount() ? double(target) / double(mesh.faceCount()) : 1.0;
  const double scale = std::sqrt(meanFan / std::sqrt(ratio));
  return scale > 0.0 && std::isfinite(scale) ? scale : 1.0;
}

void deriveAttributeRules(const WedgeMesh& mesh, Setup* setup) {
  const AttributeSchema& schema = mesh.schema;
  AttributeRules& rules = setup->rules;
  rules.m = schema.totalWidth();
  rules.groups = schema.groups;
  const bool given = !setup->options.attributeWeights.empty();
  rules.weightScale = given && setup->options.meshoptWeights ? meshoptWeightScale(mesh, *setup) : 1.0;
  for (size_t g = 0; g < schema.groups.size(); ++g) {
    const AttributeGroup& group = schema.groups[g];
    // A scaled weight is rounded to float like a given α, so the run equals one given that α.
    const float weight = given ? float(double(setup->options.attributeWeights[g]) * rules.weightScale)
                               : defaultAttributeWeight(group.kind);
    for (uint32_t k = 0; k < group.width; ++k) {
      rules.scale.push_back(weight > 0.0f ? double(weight) : 1.0);
      rules.inCost.push_back(weight > 0.0f && setup->options.metric != Metric::GH97);
    }
  }
  setup->dense = setup->options.metric == Metric::GH98;
  rules.adoptKeptWedges = setup->options.placement == Placement::Endpoints &&
                          (setup->options.permissive ||
                           std::all_of(rules.inCost.begin(), rules.inCost.end(), [](uint8_t in) { return in; }));
  rules.quadricWidth = rules.m;
  if (!setup->dense && setup->options.placement == Placement::Endpoints)
    while (rules.quadricWidth > 0 && !rules.inCost[rules.quadricWidth - 1]) --rules.quadricWidth;
  setup->quadricSize = setup->dense ? denseQuadricSize(rules.m) : sparseQuadricSize(rules.quadricWidth);
  // The sparse metrics expand each face's frame into a cached face quadric (computed once per face when
  // filling, kept for the memoryless rebuilds); the dense form is rebuilt from the corners.
  setup->frameSize = setup->dense ? 0 : faceFrameSize(rules.quadricWidth);
  setup->foldOverCos = foldOverCosine(setup->options);
}

void allocateWorkspace(SimplifyContext& ctx) {
  Workspace& s = ctx.work;
  const WedgeMesh& mesh = *ctx.mesh;
  s.wedgeStamp.assign(mesh.wedgeCount(), 0);
  s.wedgeLocal.assign(mesh.wedgeCount(), 0);
  s.vertexStamp.assign(mesh.vertexCount(), 0);
  s.vertexLocal.assign(mesh.vertexCount(), 0);
  s.edgeStamp.assign(mesh.cornerWedge.size(), 0);
  s.cornerAttributes.assign(3 * size_t(ctx.setup.rules.m) + 3, 0.0);
  s.faceFrame.assign(ctx.setup.frameSize, 0.0);
  s.faceOffsets.assign(faceOffsetCount(ctx.setup.rules.quadricWidth), 0.0);
  s.faceQuadric.assign(ctx.setup.quadricSize, 0.0);
  s.pairQuadric.assign(ctx.setup.quadricSize, 0.0);
  s.pairAttributes.assign(ctx.setup.rules.m, 0.0);
  for (auto* v : {&s.parent, &s.neighbours, &s.groupRepresentative, &s.edgesToRank}) v->reserve(64);
}

void rankAllCollapses(SimplifyContext& ctx) {
  const uint32_t corners = uint32_t(ctx.mesh->cornerWedge.size());
  ctx.heap.reset(corners, corners / 2 + 16);
  for (uint32_t c = 0; c < corners; ++c)
    if (canonicalHalfEdge(ctx.conn, c) == c) rankCandidate(ctx, c);
}

// When vetoes alone stopped a run: what vetoes each remaining edge, into ctx.blocking — one evaluation per
// live edge, paid only by a run that misses its target.
void countBlockingVetoes(SimplifyContext& ctx) {
  Evaluation& candidate = ctx.work.ranking;
  for (uint32_t c = 0; c < ctx.conn.opposite.size(); ++c) {
    if (!ctx.conn.faceAlive[faceOf(c)]) continue;
    const uint32_t h = canonicalHalfEdge(ctx.conn, c);
    if (h != c && h != kNone) continue;
    Veto veto = evaluateCandidate(ctx, c, &candidate);
    if (veto == Veto::None) veto = checkVetoes(ctx, candidate);
    countVeto(&ctx.blocking, veto);
  }
}

}  // namespace

// The main loop: pop the cheapest candidate, refresh it (memoryless costs go stale as neighbours move),
// veto, apply. Returns why it stopped.
StopReason collapseUntilTarget(SimplifyContext& ctx, size_t target, double maxCost) {
  const size_t initial = ctx.liveFaces;
  const double planned = double(initial > target ? initial - target : 1);
  size_t nextReport = 0;
  bool overErrorBound = false;
  Evaluation cand;
  const SimplifyOptions& options = ctx.setup.options;
  // When the heap runs dry, heavy vertices are the fallback (collapse_engine.h, "High valence").
  while (ctx.liveFaces > target && (!ctx.heap.empty() || releaseHeavyVertices(ctx))) {
    if (ctx.heap.empty()) continue;
    const uint32_t h = ctx.heap.topId();
    const double key = ctx.heap.topCost();
    if (key > maxCost) return StopReason::ErrorBound;
    ++ctx.evaluations;
    const Veto staticVeto = evaluateCandidate(ctx, h, &cand);
    if (staticVeto != Veto::None) {
      dropVetoed(ctx, cand, staticVeto);
      continue;
    }
    if (cand.cost > key) {  // stale and now dearer: file it again, and carry on if it is still the cheapest
      ctx.heap.set(h, cand.cost);
      if (ctx.heap.topId() != h || cand.cost > maxCost) continue;
    }
    if (cand.error > options.maxError) {  // out for now; a nearby collapse ranks it again
      ctx.heap.remove(h);
      for (uint32_t v : {cand.v1, cand.v2}) ctx.conn.vertexFlags[v] |= kVertexVetoed;
      overErrorBound = true;
      continue;
    }
    const Veto veto = checkVetoes(ctx, cand);
    if (veto != Veto::None) {
      dropVetoed(ctx, cand, veto);
      continue;
    }
    applyCollapse(ctx, cand);
    if (options.progress && ctx.collapses >= nextReport) {
      nextReport = ctx.collapses + 4096;
      if (!options.progress(std::min(1.0, double(initial - ctx.liveFaces) / planned)))
        return StopReason::Cancelled;
    }
  }
  if (ctx.liveFaces <= target) return StopReason::TargetReached;
  if (overErrorBound) return StopReason::ErrorBound;
  countBlockingVetoes(ctx);
  const RejectionCounts& b = ctx.blocking;
  return b.total() > 0 && b.linkCondition + b.tetrahedron + b.componentRemoval == b.total()
             ? StopReason::TopologyLimit
             : StopReason::NoValidCollapse;
}

namespace {

// Drops dead faces and unused wedges and vertices (renumbered by first use) and maps positions back to
// input units. Vertices that still sit exactly where an input vertex was keep its bits exactly.
void compact(SimplifyContext& ctx) {
  WedgeMesh& mesh = *ctx.mesh;
  const uint32_t m = ctx.setup.rules.m;
  WedgeMesh out;
  out.schema = mesh.schema;
  std::vector<uint32_t> wedgeId(mesh.wedgeCount(), kNone), vertexId(mesh.vertexCount(), kNone);
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    if (!ctx.conn.faceAlive[f]) continue;
    out.faceMaterial.push_back(mesh.faceMaterial[f]);
    if (!mesh.faceFlipped.empty()) out.faceFlipped.push_back(mesh.faceFlipped[f]);
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t w = mesh.cornerWedge[c];
      if (wedgeId[w] == kNone) {
        const uint32_t v = mesh.wedgeVertex[w];
        if (vertexId[v] == kNone) {
          vertexId[v] = uint32_t(out.vertexLocked.size());
          const uint32_t source = ctx.positionSource[v];
          for (int k = 0; k < 3; ++k)
            out.positions.push_back(source != kNone ? mesh.positions[3 * size_t(source) + k]
                                                    : ctx.positions[3 * size_t(v) + k] * ctx.setup.scale +
                                                          ctx.setup.center[k]);
          out.vertexLocked.push_back(mesh.vertexLocked[v]);
        }
        wedgeId[w] = uint32_t(out.wedgeVertex.size());
        out.wedgeVertex.push_back(vertexId[v]);
        out.wedgeSource.push_back(mesh.wedgeSource[w]);
        for (uint32_t j = 0; j < m; ++j)
          out.wedgeAttributes.push_back(mesh.wedgeAttributes[size_t(w) * m + j]);
      }
      out.cornerWedge.push_back(wedgeId[w]);
    }
  }
  mesh = std::move(out);
}

}  // namespace

Status makeSetup(const WedgeMesh& mesh, const SimplifyOptions& options, Setup* setup) {
  Status status = checkOptions(mesh, options);
  if (!status.ok()) return status;
  *setup = Setup{};
  setup->options = options;
  chooseNormalization(mesh, setup);
  deriveAttributeRules(mesh, setup);
  return Status::success();
}

Status prepareSimplification(WedgeMesh* mesh, const SimplifyOptions& options, SimplifyContext* ctx,
                             const Setup* fixed, const uint8_t* frozen) {
  if (fixed) {
    Status status = checkOptions(*mesh, options);
    if (!status.ok()) return status;
    ctx->setup = *fixed;
    ctx->setup.options = options;
  } else {
    Status status = makeSetup(*mesh, options, &ctx->setup);
    if (!status.ok()) return status;
  }
  ctx->mesh = mesh;
  normalizePositions(*ctx);
  buildConnectivity(*mesh, options.lockBorders, frozen, &ctx->conn);
  // Faces wound against their neighbours are turned (orientation.h) and the connectivity built again.
  if (ctx->conn.sameDirectionEdges > 0 && orientConsistently(mesh) > 0)
    buildConnectivity(*mesh, options.lockBorders, frozen, &ctx->conn);
  // Non-manifold vertices are split into fans (manifold_split.h); a region's pass never splits (the
  // region path split the whole mesh first, and new vertices would not map back to it).
  if (!frozen && hasComplexVertex(ctx->conn)) {
    ctx->splitVertices = splitNonManifoldVertices(mesh, edgePartners(*mesh), nullptr);
    if (ctx->splitVertices > 0) {
      normalizePositions(*ctx);
      buildConnectivity(*mesh, options.lockBorders, nullptr, &ctx->conn);
    }
  }
  ctx->weldPeer = weldedCopies(*mesh);
  allocateWorkspace(*ctx);
  fillWedgeQuadrics(*ctx);
  if (options.preserveVolume && options.placement == Placement::Optimal) {
    ctx->faceVolume.resize(3 * mesh->faceCount());
    ctx->vertexVolume.resize(3 * mesh->vertexCount());
    for (uint32_t f = 0; f < mesh->faceCount(); ++f) refreshFaceVolume(*ctx, f);
    for (uint32_t v = 0; v < mesh->vertexCount(); ++v) refreshVertexVolume(*ctx, v);
  }
  ctx->liveFaces = mesh->faceCount();
  if (options.placement == Placement::Endpoints && options.refineEndpoints) recordInputForRefinement(*ctx);
  rankAllCollapses(*ctx);
  return Status::success();
}

void finishSimplification(SimplifyContext* ctx) {
  if (!ctx->input.mergedInto.empty()) refineEndpoints(*ctx);
  compact(*ctx);
}

SimplifyResult runSimplification(WedgeMesh* mesh, const SimplifyOptions& options, SimplifyContext* ctx) {
  SimplifyResult result;
  if (!mesh) {
    result.status = Status::failure(StatusCode::InvalidArgument, "mesh is null");
    return result;
  }
  result.initialFaces = result.finalFaces = mesh->faceCount();
  const size_t target = targetFaceCount(options, mesh->faceCount());
  result.targetFaces = target;
  if (target >= mesh->faceCount()) {  // nothing to collapse: skip building quadrics and ranking
    result.status = checkOptions(*mesh, options);
    return result;
  }
  if (usesRegions(*mesh, options)) return simplifyInRegions(mesh, options);  // *ctx unused there
  result.status = prepareSimplification(mesh, options, ctx);
  if (!result.status.ok() || mesh->faceCount() == 0) return result;
  result.stopReason = collapseUntilTarget(*ctx, target);
  finishSimplification(ctx);

  result.finalFaces = mesh->faceCount();
  result.collapses = ctx->collapses;
  result.evaluations = ctx->evaluations;
  result.lowerBounds = ctx->lowerBounds;
  result.finalError = ctx->lastError;
  result.maxError = ctx->worstError;
  result.scale = ctx->setup.scale;
  result.rejected = ctx->rejected;
  result.blocking = ctx->blocking;
  result.refinedVertices = ctx->refinedVertices;
  result.splitVertices = ctx->splitVertices;
  result.attributeWeightScale = ctx->setup.rules.weightScale;
  if (result.stopReason == StopReason::Cancelled)
    result.status = Status::failure(StatusCode::Cancelled, "cancelled by the progress callback");
  return result;
}

}  // namespace lodkit::detail

namespace lodkit {

SimplifyResult simplify(WedgeMesh* mesh, const SimplifyOptions& options) {
  SimplifyResult result;
  {
    detail::SimplifyContext ctx;
    result = detail::runSimplification(mesh, options, &ctx);
  }
  if (result.status.ok() && options.allowSloppy && options.placement == Placement::Optimal &&
      missedTarget(result)) {
    result.greedyFaces = result.finalFaces;
    result.clustered = detail::clusterToTarget(mesh, result.targetFaces);
    result.finalFaces = mesh->faceCount();
  }
  return result;
}

}  // namespace lodkit
