// The veto predicates: each can only refuse a collapse, never change its cost. Checked when a candidate
// reaches the top of the heap, against the mesh as it is then.
#include <algorithm>
#include <cmath>

#include "collapse_engine.h"

namespace lodkit::detail {
namespace {

uint32_t thirdVertex(const SimplifyContext& ctx, uint32_t f, uint32_t a, uint32_t b) {
  for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
    const uint32_t v = ctx.mesh->cornerVertex(c);
    if (v != a && v != b) return v;
  }
  return kNone;
}

// The link condition on the welded surface, where a split vertex and its copies (weldPeer) are one
// vertex — named here by its lowest-numbered copy. The classes around v1 (around all its copies) and v2
// are counted: v2 may not touch a copy of v1; a class next to both ends must be an apex's; the new edge
// to an apex's class keeps at most two faces. So two fans that touched at a point never come to share an
// edge. Rings are short here (heavy vertices never collapse): small lists, searched linearly.
bool weldedLinkConditionHolds(const SimplifyContext& ctx, const Evaluation& cand, uint32_t apex1, uint32_t apex2) {
  const std::vector<uint32_t>& peer = ctx.weldPeer;
  auto weldOf = [&](uint32_t v) {
    uint32_t lowest = v;
    for (uint32_t u = peer[v]; u != v; u = peer[u]) lowest = std::min(lowest, u);
    return lowest;
  };
  // The classes around `vertex` and its copies with their face counts; false when one is `other`'s
  // class but not `other` itself.
  auto ringClasses = [&](uint32_t vertex, uint32_t other, std::vector<WeldedNeighbour>* out) {
    out->clear();
    bool apart = true;
    const uint32_t otherClass = weldOf(other);
    uint32_t copy = vertex;
    do {
      forEachCorner(ctx.conn, copy, [&](uint32_t c) {
        for (uint32_t u : {ctx.mesh->cornerVertex(nextCorner(c)), ctx.mesh->cornerVertex(prevCorner(c))}) {
          const uint32_t k = weldOf(u);
          apart &= u == other || k != otherClass;
          auto found = std::find_if(out->begin(), out->end(), [&](const WeldedNeighbour& n) { return n.weld == k; });
          if (found == out->end())
            out->push_back({k, 1});
          else
            ++found->faces;
        }
      });
      copy = peer[copy];
    } while (copy != vertex);
    return apart;
  };
  std::vector<WeldedNeighbour>& around1 = ctx.work.weldRing1;
  std::vector<WeldedNeighbour>& around2 = ctx.work.weldRing2;
  if (!ringClasses(cand.v1, cand.v2, &around1) || !ringClasses(cand.v2, cand.v1, &around2)) return false;
  const uint32_t w1 = weldOf(cand.v1);
  const uint32_t a1 = apex1 != kNone ? weldOf(apex1) : kNone, a2 = apex2 != kNone ? weldOf(apex2) : kNone;
  for (const WeldedNeighbour& k : around2) {
    if (k.weld == w1) continue;
    auto common = std::find_if(around1.begin(), around1.end(), [&](const WeldedNeighbour& j) { return j.weld == k.weld; });
    if (common == around1.end()) continue;
    if (k.weld != a1 && k.weld != a2) return false;
    const uint32_t dying = (k.weld == a1) + (k.weld == a2);
    if (common->faces + k.faces - 2 * dying > 2) return false;
  }
  return true;
}

// Link condition (Dey et al.; Hoppe 1993): the vertices adjacent to both v1 and v2 must be exactly the
// apexes of the faces on the edge, otherwise the collapse pinches the surface into a non-manifold one.
// An interior edge whose two ends both lie on a boundary would join two boundary stretches: refused too.
bool linkConditionHolds(const SimplifyContext& ctx, const Evaluation& cand, uint32_t apex1, uint32_t apex2) {
  Workspace& s = ctx.work;
  const uint32_t mark = ++s.vertexMark;
  if (cand.f2 != kNone && (ctx.conn.vertexFlags[cand.v1] & kVertexBoundary) &&
      (ctx.conn.vertexFlags[cand.v2] & kVertexBoundary))
    return false;
  if (!ctx.weldPeer.empty()) return weldedLinkConditionHolds(ctx, cand, apex1, apex2);
  forEachCorner(ctx.conn, cand.v1, [&](uint32_t c) {
    s.vertexStamp[ctx.mesh->cornerVertex(nextCorner(c))] = mark;
    s.vertexStamp[ctx.mesh->cornerVertex(prevCorner(c))] = mark;
  });
  bool holds = true;
  forEachCorner(ctx.conn, cand.v2, [&](uint32_t c) {
    for (uint32_t u : {ctx.mesh->cornerVertex(nextCorner(c)), ctx.mesh->cornerVertex(prevCorner(c))})
      if (u != cand.v1 && s.vertexStamp[u] == mark && u != apex1 && u != apex2) holds = false;
  });
  return holds;
}

bool hasFaceWith(const SimplifyContext& ctx, uint32_t vertex, uint32_t a, uint32_t b) {
  bool found = false;
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    const uint32_t u = ctx.mesh->cornerVertex(nextCorner(c)), w = ctx.mesh->cornerVertex(prevCorner(c));
    found |= (u == a && w == b) || (u == b && w == a);
  });
  return found;
}

// Fold-over: every face that survives around v1 or v2 keeps its orientation within the threshold, and
// keeps an area (checkMovedFace). Two surviving faces that will share an edge must not end up folded
// onto each other either, which per-face rotation limits alone do not exclude: two moved faces across a
// new edge (v, x) not beyond ~154°, and a moved face and its unmoved neighbour across its outer edge
// (a, b) not flat onto each other (beyond ~172°) unless they already were (a thin sheet's two sides).
// The outer bound is looser on purpose: at the fan pairs' ~154° it made cow at 1/50 54 % worse (thin
// parts pass through folds that a later collapse undoes); at ~172° bench/quality's table is unchanged.
Veto checkSurvivingFaces(const SimplifyContext& ctx, const Evaluation& cand) {
  const Vec3 target = cand.origin + cand.offset;
  const double cosLimit = ctx.setup.foldOverCos;
  constexpr double kFoldedCos = -0.9;
  constexpr double kFlatFoldedCos = -0.99;  // across an outer edge: folded flat (over ~172°)
  auto& fan = ctx.work.fan;
  fan.clear();
  Veto veto = Veto::None;
  for (uint32_t vertex : {cand.v1, cand.v2}) {
    const Vec3 from = positionOf(ctx, vertex);
    forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
      if (veto != Veto::None) return;
      const uint32_t f = faceOf(c);
      if (f == cand.f1 || f == cand.f2) return;
      const uint32_t ia = ctx.mesh->cornerVertex(nextCorner(c)), ib = ctx.mesh->cornerVertex(prevCorner(c));
      const Vec3 a = positionOf(ctx, ia), b = positionOf(ctx, ib);
      Vec3 normal, before;
      veto = checkMovedFace(a, b, from, target, cosLimit, &normal, &before);
      if (veto != Veto::None) return;
      fan.push_back({{ia, ib}, {kNone, kNone}, normal});
      // The neighbour across (a, b): the twin of this face's half-edge a → b, at corner next(c).
      const uint32_t twin = ctx.conn.opposite[nextCorner(c)];
      if (!isTwin(twin)) return;
      const uint32_t apex = ctx.mesh->cornerVertex(prevCorner(twin));
      if (apex == cand.v1 || apex == cand.v2) return;  // it moves too: a pair the fan check sees
      const Vec3 across = (a - b).cross(positionOf(ctx, apex) - b);
      const double acrossNorm = across.norm();
      if (!(acrossNorm > 0.0)) return;
      if (!(normal.dot(across) < kFlatFoldedCos * acrossNorm)) return;  // not folded flat after
      const bool foldedBefore = before.dot(across) < kFlatFoldedCos * before.norm() * acrossNorm;
      if (!foldedBefore) veto = Veto::FoldOver;
    });
  }
  if (veto != Veto::None) return veto;
  // Pairs across the new edges (v, x): faces sharing an outer vertex x, found through each vertex's
  // chain of the fan faces before it that hold it (vertexLocal: 2 × face + slot of its latest). Skipped
  // for very large fans (where a single collapse rarely folds two neighbours).
  if (fan.size() > 64) return Veto::None;
  Workspace& s = ctx.work;
  const uint32_t mark = ++s.vertexMark;
  for (uint32_t i = 0; i < fan.size(); ++i)
    for (uint32_t slot = 0; slot < 2; ++slot) {
      const uint32_t x = fan[i].outer[slot];
      const uint32_t latest = s.vertexStamp[x] == mark ? s.vertexLocal[x] : kNone;
      for (uint32_t at = latest; at != kNone; at = fan[at / 2].previousWith[at % 2])
        if (fan[at / 2].normal.dot(fan[i].normal) < kFoldedCos) return Veto::FoldOver;
      fan[i].previousWith[slot] = latest;
      s.vertexStamp[x] = mark;
      s.vertexLocal[x] = 2 * i + slot;
    }
  return Veto::None;
}

}  // namespace

Veto checkMovedFace(const Vec3& a, const Vec3& b, const Vec3& from, const Vec3& to, double cosLimit,
                    Vec3* normal, Vec3* before) {
  *before = (a - from).cross(b - from);
  const Vec3 after = (a - to).cross(b - to);
  const double longest = std::max({(a - to).squaredNorm(), (b - to).squaredNorm(), (a - b).squaredNorm()});
  const double afterNorm = after.norm();
  if (!(afterNorm > 1e-12 * longest)) return Veto::DegenerateFace;
  if (before->dot(after) < cosLimit * before->norm() * afterNorm) return Veto::FoldOver;
  *normal = after / afterNorm;
  return Veto::None;
}

Veto checkVetoes(const SimplifyContext& ctx, const Evaluation& cand) {
  const uint32_t apex1 = thirdVertex(ctx, cand.f1, cand.v1, cand.v2);
  const uint32_t apex2 = cand.f2 != kNone ? thirdVertex(ctx, cand.f2, cand.v1, cand.v2) : kNone;
  if (!linkConditionHolds(ctx, cand, apex1, apex2)) return Veto::LinkCondition;
  // With the link condition met, only the two apexes can be shared: the collapse duplicates a face when
  // both v1 and v2 already form a face with them (a tetrahedron, or a valence-3 apex).
  if (apex2 != kNone && hasFaceWith(ctx, cand.v1, apex1, apex2) && hasFaceWith(ctx, cand.v2, apex1, apex2))
    return Veto::Tetrahedron;
  // A copy of a split vertex keeps a face: were its last one to die, the fans it joined would come apart.
  if (!ctx.weldPeer.empty())
    for (uint32_t apex : {apex1, apex2})
      if (apex != kNone && ctx.weldPeer[apex] != apex &&
          ctx.conn.ringSize[apex] <= uint32_t(apex == apex1) + uint32_t(apex == apex2))
        return Veto::ComponentRemoval;
  if (!ctx.setup.options.allowComponentRemoval) {
    // Both rings hold f1 (and f2), each once: a face survives when either ring holds more.
    const uint32_t dying = cand.f2 != kNone ? 2 : 1;
    if (ctx.conn.ringSize[cand.v1] <= dying && ctx.conn.ringSize[cand.v2] <= dying)
      return Veto::ComponentRemoval;
  }
  return checkSurvivingFaces(ctx, cand);
}

}  // namespace lodkit::detail
