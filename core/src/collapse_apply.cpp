// Applying a collapse (v1, v2) → v to the mesh, and keeping the heap in step with it.
#include <algorithm>

#include "assert.h"
#include "collapse_engine.h"
#include "quadric_metric.h"

namespace lodkit::detail {
namespace {

// The half-edge joining the vertices of two corners of one face.
uint32_t halfEdgeBetween(uint32_t cornerA, uint32_t cornerB) {
  return nextCorner(cornerA) == cornerB ? cornerA : cornerB;
}

struct DyingFace {
  uint32_t face = kNone;
  uint32_t side1 = kNone, side2 = kNone;  // half-edges (v1, apex) and (v2, apex)
  uint32_t apex = kNone;
  uint32_t corner[3] = {kNone, kNone, kNone};  // its corners at v1, v2 and the apex
};

DyingFace describeDyingFace(const SimplifyContext& ctx, uint32_t f, uint32_t v1, uint32_t v2) {
  DyingFace dying;
  if (f == kNone) return dying;
  uint32_t c1 = kNone, c2 = kNone, c3 = kNone;
  for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
    const uint32_t v = ctx.mesh->cornerVertex(c);
    if (v == v1)
      c1 = c;
    else if (v == v2)
      c2 = c;
    else
      c3 = c;
  }
  dying.face = f;
  dying.side1 = halfEdgeBetween(c1, c3);
  dying.side2 = halfEdgeBetween(c2, c3);
  dying.apex = ctx.mesh->cornerVertex(c3);
  dying.corner[0] = c1;
  dying.corner[1] = c2;
  dying.corner[2] = c3;
  return dying;
}

// The two faces' outer neighbours across (v1, apex) and (v2, apex) become twins of each other. The merged
// edge keeps the larger of the two old keys under its new canonical half-edge (both are lower bounds of
// its cost with memory-based quadrics, see collapse_engine.h); with neither in the heap it is ranked anew.
void stitchTwins(SimplifyContext& ctx, const DyingFace& dying) {
  Connectivity& conn = ctx.conn;
  auto liveTwin = [&](uint32_t h) {
    const uint32_t t = conn.opposite[h];
    return isTwin(t) && conn.faceAlive[faceOf(t)] ? t : kBoundary;
  };
  const uint32_t t1 = liveTwin(dying.side1), t2 = liveTwin(dying.side2);
  if (t1 != kBoundary) conn.opposite[t1] = t2;
  if (t2 != kBoundary) conn.opposite[t2] = t1;
  if (t1 == kBoundary || t2 == kBoundary) return;
  const uint32_t canonical = std::min(t1, t2), other = std::max(t1, t2);
  if (!ctx.heap.contains(other)) return;
  const double key = ctx.heap.contains(canonical)
                         ? std::max(ctx.heap.costOf(canonical), ctx.heap.costOf(other))
                         : ctx.heap.costOf(other);
  ctx.heap.remove(other);
  ctx.heap.set(canonical, key);
}

// Each unified wedge is represented by one of its members: the kept endpoint's wedge when a position is
// kept (so its attributes and source vertex stay exactly), else the lowest-numbered member.
void chooseRepresentatives(const Evaluation& e, std::vector<uint32_t>* representative) {
  representative->assign(e.groupCount, kNone);
  for (size_t i = 0; i < e.wedges.size(); ++i) {
    const uint32_t g = e.wedgeGroup[i], w = e.wedges[i];
    uint32_t& rep = (*representative)[g];
    if (e.keptEndpoint != kNone) {
      const bool atKept = (e.keptEndpoint == e.v1) == bool(e.wedgeAtV1[i]);
      if (atKept || rep == kNone) rep = w;  // a kept member always wins
    } else if (rep == kNone || w < rep) {
      rep = w;
    }
  }
}

// Memory-based: the quadric of every unified wedge that loses all its faces, reduced over its attributes,
// joins the geometric part of the first surviving wedge (collapse_engine.h, evaluateCandidate), so the
// new vertex remembers the faces and border edges that wedge accumulated.
template <class Metric>
void inheritVanishingQuadrics(SimplifyContext& ctx, const Evaluation& e,
                              const std::vector<uint32_t>& representative) {
  const uint32_t size = Metric::size(ctx.setup);
  uint32_t heir = kNone;
  for (uint32_t g = 0; g < e.groupCount && heir == kNone; ++g)
    if (e.groupSurvives[g]) heir = representative[g];
  if (heir == kNone) return;
  GeometricQuadric vanished;
  for (uint32_t g = 0; g < e.groupCount; ++g)
    if (!e.groupSurvives[g])
      Metric::reduce(ctx.setup, &ctx.wedgeQuadrics[size_t(representative[g]) * size], &vanished);
  Metric::addGeometric(ctx.setup, &ctx.wedgeQuadrics[size_t(heir) * size], vanished);
}

// Queues a canonical half-edge (kNone: none) for ranking, once per edgeMark: always, or only when it is
// not in the heap.
void queueEdge(SimplifyContext& ctx, uint32_t canonical, bool always) {
  Workspace& s = ctx.work;
  if (canonical == kNone || s.edgeStamp[canonical] == s.edgeMark) return;
  if (!always && ctx.heap.contains(canonical)) return;
  s.edgeStamp[canonical] = s.edgeMark;
  s.edgesToRank.push_back(canonical);
}

}  // namespace

void rankCandidate(SimplifyContext& ctx, uint32_t halfEdge) {
  double bound;
  if (ctx.setup.options.memoryless && lowerBoundOfCost(ctx, halfEdge, &bound)) {
    ++ctx.lowerBounds;
    ctx.heap.set(halfEdge, bound);
    return;
  }
  Evaluation& candidate = ctx.work.ranking;
  ++ctx.evaluations;
  const Veto veto = evaluateCost(ctx, halfEdge, &candidate);
  if (veto != Veto::None) {
    dropVetoed(ctx, candidate, veto);
    return;
  }
  ctx.heap.set(halfEdge, candidate.cost);
}

void dropVetoed(SimplifyContext& ctx, const Evaluation& candidate, Veto veto) {
  countVeto(&ctx.rejected, veto);
  ctx.heap.remove(candidate.halfEdge);
  // Permanent: no collapse lifts them (a heavy vertex's release ranks its edges itself).
  if (veto == Veto::NonManifold || veto == Veto::Locked || veto == Veto::Valence || veto == Veto::NonFinite)
    return;
  for (uint32_t v : {candidate.v1, candidate.v2})
    if (v != kNone) ctx.conn.vertexFlags[v] |= kVertexVetoed;
}

namespace {

template <class Metric>
void apply(SimplifyContext& ctx, const Evaluation& cand) {
  WedgeMesh& mesh = *ctx.mesh;
  Connectivity& conn = ctx.conn;
  Workspace& s = ctx.work;
  const SimplifyOptions& options = ctx.setup.options;
  const uint32_t m = ctx.setup.rules.m, size = Metric::size(ctx.setup);
  const uint32_t v1 = cand.v1, v2 = cand.v2;
  LODKIT_ASSERT(v1 != v2 && v1 != kNone && v2 != kNone);
  LODKIT_ASSERT(!(conn.vertexFlags[v1] & kVertexDead) && !(conn.vertexFlags[v2] & kVertexDead));
  LODKIT_ASSERT(conn.faceAlive[cand.f1] && (cand.f2 == kNone || conn.faceAlive[cand.f2]));
  LODKIT_ASSERT(cand.keptEndpoint == kNone || cand.keptEndpoint == v1 || cand.keptEndpoint == v2);
  LODKIT_ASSERT(cand.wedges.size() == cand.wedgeGroup.size() && cand.groupCount > 0);

  // Described before any wedge moves to v1, while corners still tell v1 from v2.
  const DyingFace dying1 = describeDyingFace(ctx, cand.f1, v1, v2);
  const DyingFace dying2 = describeDyingFace(ctx, cand.f2, v1, v2);
  // Memoryless with a kept endpoint, only the faces of the other (dropped) endpoint change — their corner
  // there takes the kept position and wedges — so only its neighbours need new quadrics (step 5); the
  // kept endpoint's other faces keep their positions and wedges, as do their quadrics.
  s.changedNeighbours.clear();
  if (options.memoryless && cand.keptEndpoint != kNone) {
    const uint32_t dropped = cand.keptEndpoint == v1 ? v2 : v1, mark = ++s.vertexMark;
    s.vertexStamp[v1] = s.vertexStamp[v2] = mark;
    forEachCorner(conn, dropped, [&](uint32_t c) {
      for (uint32_t u : {mesh.cornerVertex(nextCorner(c)), mesh.cornerVertex(prevCorner(c))})
        if (s.vertexStamp[u] != mark) {
          s.vertexStamp[u] = mark;
          s.changedNeighbours.push_back(u);
        }
    });
  }

  // 1. Unified wedges: representatives take the placed attributes (and, memory-based, the summed quadric).
  std::vector<uint32_t>& representative = s.groupRepresentative;
  chooseRepresentatives(cand, &representative);
  ++s.stamp;
  for (size_t i = 0; i < cand.wedges.size(); ++i) {
    const uint32_t g = cand.wedgeGroup[i], w = cand.wedges[i], rep = representative[g];
    s.wedgeStamp[w] = s.stamp;
    s.wedgeLocal[w] = uint32_t(i);
    mesh.wedgeVertex[w] = v1;
    if (w != rep && !options.memoryless) {
      addCoefficients(&ctx.wedgeQuadrics[size_t(rep) * size], &ctx.wedgeQuadrics[size_t(w) * size], size);
    }
  }
  if (!options.memoryless) inheritVanishingQuadrics<Metric>(ctx, cand, representative);
  for (uint32_t g = 0; g < cand.groupCount; ++g) {
    if (!cand.groupSurvives[g] || (cand.keptEndpoint != kNone && !cand.groupPlaced[g])) continue;
    float* raw = mesh.wedgeAttributes.data() + size_t(representative[g]) * m;
    const double* scaled = cand.groupAttributes.data() + size_t(g) * m;
    for (uint32_t j = 0; j < m; ++j) raw[j] = float(scaled[j] / ctx.setup.rules.scale[j]);
  }

  // 2. The two faces on the edge die; their outer neighbours become twins.
  for (const DyingFace* dying : {&dying1, &dying2}) {
    if (dying->face == kNone) continue;
    conn.faceAlive[dying->face] = 0;
    --ctx.liveFaces;
    for (uint32_t c = 3 * dying->face; c < 3 * dying->face + 3; ++c) ctx.heap.remove(c);
  }
  for (const DyingFace* dying : {&dying1, &dying2})
    if (dying->face != kNone) stitchTwins(ctx, *dying);

  // 3. The dying faces' corners leave their rings; corners of v1 and v2 point at the representatives;
  //    v2's ring joins v1's.
  for (const DyingFace* dying : {&dying1, &dying2}) {
    if (dying->face == kNone) continue;
    const uint32_t owner[3] = {v1, v2, dying->apex};
    for (int k = 0; k < 3; ++k) unlinkCorner(conn, owner[k], dying->corner[k]);
  }
  for (uint32_t vertex : {v1, v2})
    forEachCorner(conn, vertex, [&](uint32_t c) {
      LODKIT_ASSERT(s.wedgeStamp[mesh.cornerWedge[c]] == s.stamp);
      mesh.cornerWedge[c] = representative[cand.wedgeGroup[s.wedgeLocal[mesh.cornerWedge[c]]]];
    });
  if (conn.firstCorner[v2] != kNone) {
    if (conn.firstCorner[v1] == kNone) {
      conn.firstCorner[v1] = conn.firstCorner[v2];
      conn.ringSize[v1] = conn.ringSize[v2];
      conn.firstCorner[v2] = kNone;
      conn.ringSize[v2] = 0;
    } else {
      spliceRings(conn, v1, v2);
    }
  }

  // 4. The new position: a kept endpoint's exactly, else the placed one.
  if (cand.keptEndpoint != kNone) {
    for (int k = 0; k < 3; ++k)
      ctx.positions[3 * size_t(v1) + k] = ctx.positions[3 * size_t(cand.keptEndpoint) + k];
    ctx.positionSource[v1] = ctx.positionSource[cand.keptEndpoint];
  } else {
    const Vec3 p = cand.origin + cand.offset;
    for (int k = 0; k < 3; ++k) ctx.positions[3 * size_t(v1) + k] = p[k];
    ctx.positionSource[v1] = kNone;
  }
  conn.vertexFlags[v1] |= conn.vertexFlags[v2] & kVertexLocked;
  mesh.vertexLocked[v1] |= mesh.vertexLocked[v2];
  if (!ctx.weldPeer.empty() && ctx.weldPeer[v2] != v2) {  // v1 takes the place of copy v2 among its peers
    std::vector<uint32_t>& peer = ctx.weldPeer;
    uint32_t before = v2;
    while (peer[before] != v2) before = peer[before];
    peer[before] = v1;
    peer[v1] = peer[v2];
    peer[v2] = v2;
  }
  conn.vertexFlags[v2] = kVertexDead;
  if (!ctx.input.mergedInto.empty()) ctx.input.mergedInto[v2] = v1;
  refreshVertexFlags(mesh, conn, v1);
  if (conn.ringSize[v1] > ctx.heavyRing) conn.vertexFlags[v1] |= kVertexHeavy;
  // An apex only loses a corner: a heavy one keeps its flags (stale only towards "not smooth", "on a
  // border": it is no candidate) until its ring is light again, then is refreshed like any neighbour.
  s.released.clear();
  for (const DyingFace* dying : {&dying1, &dying2}) {
    const uint32_t apex = dying->apex;
    if (apex == kNone) continue;
    if (conn.vertexFlags[apex] & kVertexHeavy) {
      if (conn.ringSize[apex] > kLightRing) continue;
      conn.vertexFlags[apex] &= uint8_t(~kVertexHeavy);
      s.released.push_back(apex);
    }
    refreshVertexFlags(mesh, conn, apex);
  }

  // 5. v and its neighbours: the vertices whose faces changed. Memoryless, the quadrics of v's faces are
  //    computed anew and the wedge quadrics of v and its neighbours rebuilt from their faces' quadrics.
  const uint32_t mark = ++s.vertexMark;
  s.neighbours.assign(1, v1);
  s.vertexStamp[v1] = mark;
  forEachCorner(conn, v1, [&](uint32_t c) {
    for (uint32_t u : {mesh.cornerVertex(nextCorner(c)), mesh.cornerVertex(prevCorner(c))})
      if (s.vertexStamp[u] != mark) {
        s.vertexStamp[u] = mark;
        s.neighbours.push_back(u);
      }
  });
  if (!ctx.faceQuadrics.empty()) refreshFaceQuadrics(ctx, v1);
  // A heavy vertex's volume sum and quadrics wait for its release (a released one is light again here).
  auto light = [&](uint32_t u) { return !(conn.vertexFlags[u] & kVertexHeavy); };
  if (!ctx.vertexVolume.empty()) {
    forEachCorner(conn, v1, [&](uint32_t c) { refreshFaceVolume(ctx, faceOf(c)); });
    for (uint32_t u : s.neighbours)
      if (light(u)) refreshVertexVolume(ctx, u);
  }
  if (options.memoryless && cand.keptEndpoint != kNone) {
    if (light(v1)) refreshWedgeQuadrics(ctx, v1);
    for (uint32_t u : s.changedNeighbours)
      if (light(u)) refreshWedgeQuadrics(ctx, u);
  } else if (options.memoryless) {
    for (uint32_t u : s.neighbours)
      if (light(u)) refreshWedgeQuadrics(ctx, u);
  }

  ++ctx.collapses;
  ctx.lastError = cand.error;
  if (cand.error > ctx.worstError) ctx.worstError = cand.error;

  // 6. Heap (collapse_engine.h): memory-based, edges at v keep their keys, lower bounds re-evaluated
  //    when they reach the top; memoryless, they are re-evaluated now. Edges at v that are not in the heap
  //    (new or vetoed) are ranked now, and so are the vetoed edges around v's neighbours, since moving v
  //    may have lifted their veto.
  // Each edge once (it is met from both its faces); the order does not matter: ranking changes no state
  // the ranking reads, only the heap, whose order is (cost, id), and veto flags and counts.
  s.edgesToRank.clear();
  ++s.edgeMark;
  auto collectEdges = [&](uint32_t vertex, bool all) {
    conn.vertexFlags[vertex] &= uint8_t(~kVertexVetoed);
    forEachCorner(conn, vertex, [&](uint32_t c) {
      for (uint32_t h : {c, prevCorner(c)}) queueEdge(ctx, canonicalHalfEdge(conn, h), all);
    });
  };
  collectEdges(v1, options.memoryless);
  for (size_t i = 1; i < s.neighbours.size(); ++i)
    if ((conn.vertexFlags[s.neighbours[i]] & (kVertexVetoed | kVertexHeavy)) == kVertexVetoed)
      collectEdges(s.neighbours[i], false);
  for (uint32_t u : s.released) collectEdges(u, true);
  for (uint32_t edge : s.edgesToRank) rankCandidate(ctx, edge);
  if (ctx.afterCollapse) ctx.afterCollapse(ctx, cand, ctx.afterCollapseUser);
}

}  // namespace

bool releaseHeavyVertices(SimplifyContext& ctx) {
  Connectivity& conn = ctx.conn;
  std::vector<uint32_t>& edges = ctx.work.edgesToRank;
  ctx.heavyRing = 0xffffffffu;
  edges.clear();
  ++ctx.work.edgeMark;
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) {
    if (!(conn.vertexFlags[v] & kVertexHeavy)) continue;
    conn.vertexFlags[v] &= uint8_t(~kVertexHeavy);
    refreshVertexFlags(*ctx.mesh, conn, v);
    if (!ctx.vertexVolume.empty()) refreshVertexVolume(ctx, v);
    if (ctx.setup.options.memoryless) refreshWedgeQuadrics(ctx, v);
    forEachCorner(conn, v, [&](uint32_t c) {
      for (uint32_t h : {c, prevCorner(c)}) queueEdge(ctx, canonicalHalfEdge(conn, h), false);
    });
  }
  if (edges.empty()) return false;
  for (uint32_t edge : edges) rankCandidate(ctx, edge);
  return true;
}

void applyCollapse(SimplifyContext& ctx, const Evaluation& candidate) {
  withMetric(ctx.setup, [&](auto metric) { apply<decltype(metric)>(ctx, candidate); });
}

void countVeto(RejectionCounts* counts, Veto veto) {
  RejectionCounts& r = *counts;
  switch (veto) {
    case Veto::None:
      break;
    case Veto::LinkCondition:
      ++r.linkCondition;
      break;
    case Veto::FoldOver:
      ++r.foldOver;
      break;
    case Veto::DegenerateFace:
      ++r.degenerateFace;
      break;
    case Veto::Tetrahedron:
      ++r.tetrahedron;
      break;
    case Veto::ComponentRemoval:
      ++r.componentRemoval;
      break;
    case Veto::Locked:
      ++r.locked;
      break;
    case Veto::NonManifold:
      ++r.nonManifold;
      break;
    case Veto::Seam:
      ++r.seam;
      break;
    case Veto::Valence:
      ++r.highValence;
      break;
    case Veto::NonFinite:
      ++r.nonFinite;
      break;
  }
}

}  // namespace lodkit::detail
