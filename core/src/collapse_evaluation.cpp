// Evaluating a candidate collapse (v1, v2) → v: wedge unification, the vertex quadric, placement.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "assert.h"
#include "collapse_engine.h"
#include "quadric_metric.h"

namespace lodkit::detail {
namespace {

void unite(std::vector<uint32_t>& parent, uint32_t a, uint32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

// The corner of `vertex` in the face across the edge (vertex, other) from the face of corner c, or kNone
// when that edge is open. c and the corner of `other` are corners of one face.
uint32_t cornerAcross(const SimplifyContext& ctx, uint32_t cornerOfVertex, uint32_t cornerOfOther) {
  const Connectivity& conn = ctx.conn;
  if (nextCorner(cornerOfVertex) == cornerOfOther) {  // half-edge vertex → other; twin other → vertex
    const uint32_t twin = conn.opposite[cornerOfVertex];
    return isTwin(twin) ? nextCorner(twin) : kNone;
  }
  const uint32_t twin = conn.opposite[cornerOfOther];  // half-edge other → vertex; twin vertex → other
  return isTwin(twin) ? twin : kNone;
}

// Whether a face of smooth `vertex`'s ring other than f1 and f2 remains: at most two of its first three
// corners are theirs (a manifold ring holds each face once).
bool smoothRingSurvives(const Connectivity& conn, uint32_t vertex, uint32_t f1, uint32_t f2) {
  const uint32_t first = conn.firstCorner[vertex];
  uint32_t c = first;
  for (int k = 0; k < 3; ++k, c = conn.nextAroundVertex[c]) {
    if (k > 0 && c == first) return false;
    if (faceOf(c) != f1 && faceOf(c) != f2) return true;
  }
  return false;
}

// Stage 1: the distinct wedges around v1 and v2, whether each keeps a face after the collapse. Two
// smooth vertices (interior, manifold, one wedge each) need no ring walk: their wedges are v1's and v2's,
// and a wedge survives unless all its vertex's faces are f1 and f2 (at most two of any ring's first three
// corners are).
void gatherWedges(const SimplifyContext& ctx, Evaluation& e) {
  Workspace& work = ctx.work;
  const Connectivity& conn = ctx.conn;
  e.wedges.clear();
  e.wedgeAtV1.clear();
  e.wedgeMaterial.clear();
  work.wedgeSurvives.clear();
  if (conn.vertexFlags[e.v1] & conn.vertexFlags[e.v2] & kVertexSmooth) {
    for (uint32_t vertex : {e.v1, e.v2}) {  // unifyWedges needs no local index for these
      e.wedges.push_back(ctx.mesh->cornerWedge[conn.firstCorner[vertex]]);
      e.wedgeAtV1.push_back(vertex == e.v1);
      work.wedgeSurvives.push_back(smoothRingSurvives(conn, vertex, e.f1, e.f2));
    }
    return;
  }
  ++work.stamp;
  for (uint32_t vertex : {e.v1, e.v2}) {
    forEachCorner(conn, vertex, [&](uint32_t c) {
      const uint32_t w = ctx.mesh->cornerWedge[c];
      const uint32_t f = faceOf(c);
      if (work.wedgeStamp[w] != work.stamp) {
        work.wedgeStamp[w] = work.stamp;
        work.wedgeLocal[w] = uint32_t(e.wedges.size());
        e.wedges.push_back(w);
        e.wedgeAtV1.push_back(vertex == e.v1);
        if (ctx.setup.rules.adoptKeptWedges) e.wedgeMaterial.push_back(ctx.mesh->faceMaterial[f]);
        work.wedgeSurvives.push_back(0);
      }
      if (f != e.f1 && f != e.f2) work.wedgeSurvives[work.wedgeLocal[w]] = 1;
    });
  }
}

// Stage 2, Hoppe 1999 Figure 5: after the collapse the faces on either side of a removed face f become
// adjacent along (v, v3). Their wedges wa (at v1) and wb (at v2) are unified when both extended into f,
// i.e. f's own corners at v1 and v2 are wa and wb — then no discontinuity separated them. Zero, one or
// two pairs result; union-find closes them transitively.
void unifyWedges(const SimplifyContext& ctx, Evaluation& e) {
  Workspace& work = ctx.work;
  const uint32_t count = uint32_t(e.wedges.size());
  if (ctx.conn.vertexFlags[e.v1] & ctx.conn.vertexFlags[e.v2] & kVertexSmooth) {
    // Two smooth vertices: f1's corners at v1 and v2 are their only wedges, and so are the corners across
    // (interior, manifold: both outer neighbours exist), so the one pair unifies everything.
    e.wedgeGroup.resize(2);
    e.wedgeGroup[0] = e.wedgeGroup[1] = 0;
    e.groupCount = 1;
    e.groupSurvives.resize(1);
    e.groupSurvives[0] = work.wedgeSurvives[0] | work.wedgeSurvives[1];
    return;
  }
  work.parent.resize(count);
  for (uint32_t i = 0; i < count; ++i) work.parent[i] = i;
  const std::vector<uint32_t>& cornerWedge = ctx.mesh->cornerWedge;
  for (uint32_t f : {e.f1, e.f2}) {
    if (f == kNone) continue;
    uint32_t c1 = kNone, c2 = kNone, c3 = kNone;
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t v = ctx.mesh->cornerVertex(c);
      if (v == e.v1)
        c1 = c;
      else if (v == e.v2)
        c2 = c;
      else
        c3 = c;
    }
    const uint32_t acrossA = cornerAcross(ctx, c1, c3);
    const uint32_t acrossB = cornerAcross(ctx, c2, c3);
    if (acrossA == kNone || acrossB == kNone) continue;
    if (cornerWedge[acrossA] != cornerWedge[c1] || cornerWedge[acrossB] != cornerWedge[c2]) continue;
    unite(work.parent, work.wedgeLocal[cornerWedge[c1]], work.wedgeLocal[cornerWedge[c2]]);
  }
  e.wedgeGroup.resize(count);
  e.groupCount = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t root = findRoot(work.parent, i);
    e.wedgeGroup[i] = root == i ? e.groupCount++ : e.wedgeGroup[root];
  }
  e.groupSurvives.assign(e.groupCount, 0);
  for (uint32_t i = 0; i < count; ++i) e.groupSurvives[e.wedgeGroup[i]] |= work.wedgeSurvives[i];
}

// Stage 3: the quadric of every unified wedge, in the frame of the edge midpoint: the sum of its members'
// stored quadrics (memory-based: of the original faces; memoryless, section 6.1: of the mesh simplified
// so far — a face counts once per corner it has at v1 or v2, equations 3 and 4), moved to the local frame.
template <class Metric>
void assembleGroupQuadrics(const SimplifyContext& ctx, Evaluation& e) {
  const uint32_t size = Metric::size(ctx.setup);
  e.groupQuadrics.resize(size_t(e.groupCount) * size);
  if (e.groupCount == 1 && e.wedges.size() == 2) {  // two wedges, one group
    double* group = e.groupQuadrics.data();
    sumCoefficients(group, &ctx.wedgeQuadrics[size_t(e.wedges[0]) * size],
                    &ctx.wedgeQuadrics[size_t(e.wedges[1]) * size], size);
    Metric::translate(ctx.setup, group, e.origin);
    return;
  }
  std::vector<uint8_t>& started = ctx.work.groupHasKept;  // per group: its first member was copied
  started.assign(e.groupCount, 0);
  for (size_t i = 0; i < e.wedges.size(); ++i) {
    const double* stored = &ctx.wedgeQuadrics[size_t(e.wedges[i]) * size];
    const uint32_t g = e.wedgeGroup[i];
    double* group = &e.groupQuadrics[size_t(g) * size];
    if (!started[g])
      setCoefficients(group, stored, size);
    else
      addCoefficients(group, stored, size);
    started[g] = 1;
  }
  for (uint32_t g = 0; g < e.groupCount; ++g)
    Metric::translate(ctx.setup, &e.groupQuadrics[size_t(g) * size], e.origin);
}

// Colours and weights are clamped to their bounds, normals and tangents renormalized (end of section 4);
// tangent handedness snaps back to ±1 and skin weights are renormalized to sum 1.
void constrainAttributes(const SimplifyContext& ctx, double* scaled) {
  const AttributeRules& rules = ctx.setup.rules;
  for (uint32_t j = 0; j < rules.m; ++j) scaled[j] /= rules.scale[j];
  constrainAttributeValues(rules.groups, scaled);
  for (uint32_t j = 0; j < rules.m; ++j) scaled[j] *= rules.scale[j];
}

// Attributes of every surviving unified wedge at offset x, and the total cost there (`vanished`: the
// reduced quadric of the wedges whose faces all die, null when there are none). With a kept endpoint, a
// group takes the attributes of its member wedge at that endpoint. A group without one (a wedge of the
// dropped endpoint whose faces all survive: a seam's far side, a flat-shaded face) is placed as without a
// kept endpoint when positions are merely locked — a new attribute vector at a kept position — and under
// Endpoints placement, where every output vertex must be an input vertex, it adopts the kept wedge whose
// attributes cost it least (e.groupAdopts; mergeAdoptedGroups joins them), as meshoptimizer moves a
// complex vertex's wedges onto the target's — when the cost sees every attribute (adoptKeptWedges).
// Returns < 0 when the choice is infeasible: two wedges of the kept endpoint would merge, or a group can
// adopt nothing.
template <class Metric>
double placeAttributesAndCost(const SimplifyContext& ctx, Evaluation& e, const Vec3& x, uint32_t kept,
                              const GeometricQuadric* vanished) {
  const Setup& setup = ctx.setup;
  const uint32_t m = setup.rules.m, size = Metric::size(setup);
  e.groupAttributes.resize(size_t(e.groupCount) * m);  // every surviving group's is written below
  const bool endpoints = kept != kNone && setup.options.placement == Placement::Endpoints;
  if (endpoints) e.groupAdopts.assign(e.groupCount, kNone);
  if (kept != kNone) {
    e.groupPlaced.assign(e.groupCount, 1);
    for (size_t i = 0; i < e.wedges.size(); ++i) {
      if ((kept == e.v1) != bool(e.wedgeAtV1[i])) continue;
      const uint32_t g = e.wedgeGroup[i];
      if (!e.groupPlaced[g]) return -1.0;  // two wedges of the kept vertex would merge
      scaledAttributes(ctx, e.wedges[i], setup.rules.quadricWidth, e.groupAttributes.data() + size_t(g) * m);
      e.groupPlaced[g] = 0;
    }
  }
  double cost = vanished ? vanished->evaluate(x) : 0.0;
  for (uint32_t g = 0; g < e.groupCount; ++g) {
    if (!e.groupSurvives[g]) continue;
    const bool placed = kept == kNone || e.groupPlaced[g];
    if (endpoints && placed) {
      if (!setup.rules.adoptKeptWedges) return -1.0;  // it would need a position no input vertex has
      continue;
    }
    const double* q = &e.groupQuadrics[size_t(g) * size];
    double* attributes = e.groupAttributes.data() + size_t(g) * m;
    if (placed) {
      if (!Metric::solveAttributes(setup, q, x,
                                   attributes)) {  // no area behind this wedge: keep its first member's
        for (size_t i = 0; i < e.wedges.size(); ++i)
          if (e.wedgeGroup[i] == g) {
            scaledAttributes(ctx, e.wedges[i], m, attributes);
            break;
          }
      }
      if (m > 0) constrainAttributes(ctx, attributes);
    }
    cost += Metric::evaluate(setup, q, x, attributes);
  }
  if (!endpoints) return std::max(cost, 0.0);
  // A wedge has its faces' one material (wedge_mesh.h), so a group adopts only a wedge of its own. (A
  // smooth pair, whose wedges carry no material here, is one group: it never adopts.)
  std::vector<uint32_t>& material = ctx.work.groupMaterial;
  material.clear();
  for (uint32_t g = 0; g < e.groupCount; ++g) {
    if (!e.groupSurvives[g] || !e.groupPlaced[g]) continue;
    if (material.empty()) {
      material.resize(e.groupCount);
      for (size_t i = 0; i < e.wedges.size(); ++i) material[e.wedgeGroup[i]] = e.wedgeMaterial[i];
    }
    const double* q = &e.groupQuadrics[size_t(g) * size];
    double best = -1.0;
    for (uint32_t h = 0; h < e.groupCount; ++h) {
      if (e.groupPlaced[h] || material[h] != material[g]) continue;  // not a kept wedge of g's material
      const double c = Metric::evaluate(setup, q, x, e.groupAttributes.data() + size_t(h) * m);
      if (best < 0.0 || c < best) {
        best = c;
        e.groupAdopts[g] = h;
      }
    }
    if (best < 0.0) return -1.0;
    std::copy_n(e.groupAttributes.data() + size_t(e.groupAdopts[g]) * m, m,
                e.groupAttributes.data() + size_t(g) * m);
    e.groupPlaced[g] = 0;
    cost += best;
  }
  return std::max(cost, 0.0);
}

// Joins every group that adopted a kept wedge (placeAttributesAndCost) to that wedge's group: members,
// quadric and all, so applyCollapse points its corners at the kept wedge. Groups keep their order.
template <class Metric>
void mergeAdoptedGroups(const SimplifyContext& ctx, Evaluation& e) {
  const uint32_t size = Metric::size(ctx.setup), m = ctx.setup.rules.m;
  bool any = false;
  for (uint32_t g = 0; g < e.groupCount; ++g) any |= e.groupAdopts[g] != kNone;
  if (!any) return;
  std::vector<uint32_t>& renumber = ctx.work.groupRenumber;
  renumber.assign(e.groupCount, kNone);
  uint32_t groups = 0;
  for (uint32_t g = 0; g < e.groupCount; ++g)
    if (e.groupAdopts[g] == kNone) renumber[g] = groups++;
  for (uint32_t g = 0; g < e.groupCount; ++g)
    if (e.groupAdopts[g] != kNone) {
      addCoefficients(&e.groupQuadrics[size_t(e.groupAdopts[g]) * size], &e.groupQuadrics[size_t(g) * size],
                      size);
      renumber[g] = renumber[e.groupAdopts[g]];
    }
  for (uint32_t& g : e.wedgeGroup) g = renumber[g];
  for (uint32_t g = 0; g < e.groupCount; ++g) {
    const uint32_t to = renumber[g];
    if (e.groupAdopts[g] != kNone || to == g) continue;
    std::copy_n(&e.groupQuadrics[size_t(g) * size], size, &e.groupQuadrics[size_t(to) * size]);
    std::copy_n(e.groupAttributes.data() + size_t(g) * m, m, e.groupAttributes.data() + size_t(to) * m);
    e.groupSurvives[to] = e.groupSurvives[g];
    e.groupPlaced[to] = e.groupPlaced[g];
  }
  e.groupCount = groups;
  e.groupSurvives.resize(groups);
  e.groupPlaced.resize(groups);
  e.groupAdopts.assign(groups, kNone);
}

template <class Metric>
double groupArea(const SimplifyContext& ctx, const Evaluation& e) {
  double area = 0.0;
  for (uint32_t g = 0; g < e.groupCount; ++g)
    if (e.groupSurvives[g])
      area += Metric::area(ctx.setup, &e.groupQuadrics[size_t(g) * Metric::size(ctx.setup)]);
  return area;
}

// The two vertices joined to border vertex v by its open border edges; false unless exactly two.
bool borderNeighbours(const SimplifyContext& ctx, uint32_t v, uint32_t ends[2]) {
  int count = 0;
  bool more = false;
  forEachCorner(ctx.conn, v, [&](uint32_t c) {
    for (uint32_t end :
         {ctx.conn.opposite[c] == kBoundary ? ctx.mesh->cornerVertex(nextCorner(c)) : kNone,
          ctx.conn.opposite[prevCorner(c)] == kBoundary ? ctx.mesh->cornerVertex(prevCorner(c)) : kNone}) {
      if (end == kNone) continue;
      if (count < 2)
        ends[count++] = end;
      else
        more = true;
    }
  });
  return count == 2 && !more;
}

// Whether the open border is straight at border vertex v — its two border edges collinear to 1e-6 of
// their lengths, turning back excluded — and then the border's unit direction.
bool straightBorderAt(const SimplifyContext& ctx, uint32_t v, Vec3* direction) {
  uint32_t ends[2];
  if (!borderNeighbours(ctx, v, ends)) return false;
  const Vec3 p = positionOf(ctx, v), a = positionOf(ctx, ends[0]) - p, b = positionOf(ctx, ends[1]) - p;
  const double lengths = a.norm() * b.norm();
  if (!(lengths > 0.0) || a.dot(b) >= 0.0 || a.cross(b).norm() > 1e-6 * lengths) return false;
  *direction = (b - a).normalized();
  return true;
}

// Whether border vertex v is where two straight border runs meet: not straight itself, both border
// neighbours straight (so each run's line passes through v).
bool straightCornerAt(const SimplifyContext& ctx, uint32_t v) {
  uint32_t ends[2];
  Vec3 unused;
  return borderNeighbours(ctx, v, ends) && !straightBorderAt(ctx, v, &unused) &&
         straightBorderAt(ctx, ends[0], &unused) && straightBorderAt(ctx, ends[1], &unused);
}

// SimplifyOptions::keepStraightBorders. An interior edge with one border end: that end's line when the
// border is straight there, the end itself when it is a corner of straight runs. A border edge: the line
// when both ends are straight (collinear then: they share the edge); the other end when only one is.
// Anything else (curved borders, interior edges joining two border vertices, which the link condition
// refuses anyway): no constraint, the boundary quadric decides.
BorderConstraint borderConstraint(const SimplifyContext& ctx, const Evaluation& cand) {
  BorderConstraint border;
  const bool b1 = ctx.conn.vertexFlags[cand.v1] & kVertexBoundary,
             b2 = ctx.conn.vertexFlags[cand.v2] & kVertexBoundary;
  if (!ctx.setup.options.keepStraightBorders || !(b1 || b2) || (b1 && b2 && cand.f2 != kNone)) return border;
  const Vec3 x1 = positionOf(ctx, cand.v1) - cand.origin, x2 = positionOf(ctx, cand.v2) - cand.origin;
  if (b1 != b2) {
    const uint32_t end = b1 ? cand.v1 : cand.v2;
    Vec3 direction;
    if (straightBorderAt(ctx, end, &direction)) {
      border.kind = BorderConstraint::Kind::Line;
      border.direction = direction;
    } else if (straightCornerAt(ctx, end)) {
      border.kind = BorderConstraint::Kind::Corner;
    }
    border.point = b1 ? x1 : x2;
    return border;
  }
  Vec3 d1, d2;
  const bool straight1 = straightBorderAt(ctx, cand.v1, &d1), straight2 = straightBorderAt(ctx, cand.v2, &d2);
  if (straight1 && straight2) {
    border.kind = BorderConstraint::Kind::Line;
    border.point = x1;
    border.direction = d1;
  } else if (straight1 != straight2) {
    border.kind = BorderConstraint::Kind::Corner;
    border.point = straight1 ? x2 : x1;
  }
  return border;
}

// A smooth pair's unified wedge quadric — its two wedges' sum — about `origin`, into q, and that quadric
// with its attributes eliminated into *reduced (zero on entry).
template <class Metric>
void smoothPairQuadric(const SimplifyContext& ctx, uint32_t w1, uint32_t w2, const Vec3& origin, double* q,
                       GeometricQuadric* reduced) {
  const uint32_t size = Metric::size(ctx.setup);
  sumCoefficients(q, &ctx.wedgeQuadrics[size_t(w1) * size], &ctx.wedgeQuadrics[size_t(w2) * size], size);
  Metric::translate(ctx.setup, q, origin);
  Metric::reduce(ctx.setup, q, reduced);
}

// Stages 1–5 for a smooth pair placed freely (both endpoints interior, manifold, one wedge, neither
// locked; optimal placement): the one unified wedge is v1's and v2's, so no ring is walked and no list
// built. The arithmetic is the general path's, step for step, so both give the same bits. With `full`
// the per-wedge fields of *e are filled for the vetoes and applyCollapse; without, only the cost, error,
// offset and path (ranking needs no more), and the quadric and attributes live in the workspace.
template <class Metric>
Veto evaluateSmoothPair(const SimplifyContext& ctx, Evaluation& e, bool full) {
  const Setup& setup = ctx.setup;
  const Connectivity& conn = ctx.conn;
  const uint32_t size = Metric::size(setup), m = setup.rules.m;
  const uint32_t w1 = ctx.mesh->cornerWedge[conn.firstCorner[e.v1]];
  const uint32_t w2 = ctx.mesh->cornerWedge[conn.firstCorner[e.v2]];
  const bool survives = smoothRingSurvives(conn, e.v1, e.f1, e.f2) || smoothRingSurvives(conn, e.v2, e.f1, e.f2);
  double* q = ctx.work.pairQuadric.data();
  double* attributes = ctx.work.pairAttributes.data();
  if (full) {  // element by element, inline: assign() or resize() call out and cost more than this block
    e.wedges.clear();
    e.wedges.push_back(w1);
    e.wedges.push_back(w2);
    e.wedgeAtV1.clear();
    e.wedgeAtV1.push_back(1);
    e.wedgeAtV1.push_back(0);
    e.wedgeMaterial.clear();
    e.wedgeGroup.clear();
    e.wedgeGroup.push_back(0);
    e.wedgeGroup.push_back(0);
    e.groupCount = 1;
    e.groupSurvives.clear();
    e.groupSurvives.push_back(survives);
    e.groupQuadrics.resize(size);
    e.groupAttributes.resize(m);
    q = e.groupQuadrics.data();
    attributes = e.groupAttributes.data();
  }
  GeometricQuadric reduced;
  smoothPairQuadric<Metric>(ctx, w1, w2, e.origin, q, &reduced);
  VolumeConstraint volume;
  if (setup.options.preserveVolume) volume = volumeConstraint(ctx, e);
  e.offset = placePosition(reduced, volume, BorderConstraint{}, &e.path);
  double area = 0.0;
  if (survives) {
    if (!Metric::solveAttributes(setup, q, e.offset, attributes)) scaledAttributes(ctx, w1, m, attributes);
    if (m > 0) constrainAttributes(ctx, attributes);
    e.cost = std::max(Metric::evaluate(setup, q, e.offset, attributes), 0.0);
    area = Metric::area(setup, q);
  } else {  // both wedges vanish: the position's quadric alone, attributes free
    e.cost = std::max(reduced.evaluate(e.offset), 0.0);
  }
  e.error = area > 0.0 ? std::sqrt(e.cost / area) : 0.0;
  if (!std::isfinite(e.cost) || !std::isfinite(e.error) || !e.offset.allFinite()) return Veto::NonFinite;
  return Veto::None;
}

// A lower bound of a smooth pair's cost, placed freely (evaluateSmoothPair's case): the unconstrained
// minimum of its unified wedge's reduced quadric. Whatever the evaluation then does it only raises the
// cost: Q(x*, s*) ≥ min_s Q(x*, s) = reduced(x*) ≥ min_x reduced(x), for the volume-constrained or
// midpoint x* and clamped or renormalized attributes s* alike. False when there is none to give cheaply:
// another case, a veto the flags show, Â ill-conditioned (the fallback decides), a value not finite.
template <class Metric>
bool smoothPairBound(const SimplifyContext& ctx, uint32_t halfEdge, double* bound) {
  const Connectivity& conn = ctx.conn;
  const Setup& setup = ctx.setup;
  if (setup.options.placement == Placement::Endpoints || !isTwin(conn.opposite[halfEdge])) return false;
  const uint32_t v1 = ctx.mesh->cornerVertex(halfEdge), v2 = ctx.mesh->cornerVertex(nextCorner(halfEdge));
  const uint8_t flags1 = conn.vertexFlags[v1], flags2 = conn.vertexFlags[v2];
  constexpr uint8_t kSpecial = kVertexComplex | kVertexHeavy | kVertexLocked | kVertexFrozen;
  if (!(flags1 & flags2 & kVertexSmooth) || ((flags1 | flags2) & kSpecial)) return false;
  GeometricQuadric reduced;
  smoothPairQuadric<Metric>(ctx, ctx.mesh->cornerWedge[conn.firstCorner[v1]],
                            ctx.mesh->cornerWedge[conn.firstCorner[v2]],
                            0.5 * (positionOf(ctx, v1) + positionOf(ctx, v2)), ctx.work.pairQuadric.data(), &reduced);
  SymmetricInverse inverse;
  if (!invertWellConditioned(reduced.A, &inverse)) return false;
  // At the minimum x = −Â⁻¹b̂ the quadric's value is c + b̂ᵀx.
  *bound = std::max(reduced.c - reduced.b.dot(inverse.times(reduced.b)), 0.0);
  return std::isfinite(*bound);
}

template <class Metric>
Veto evaluate(const SimplifyContext& ctx, uint32_t halfEdge, Evaluation* e, bool full) {
  const Connectivity& conn = ctx.conn;
  const Setup& setup = ctx.setup;
  LODKIT_ASSERT(halfEdge < conn.opposite.size() && conn.faceAlive[faceOf(halfEdge)]);
  LODKIT_ASSERT(canonicalHalfEdge(conn, halfEdge) == halfEdge || conn.opposite[halfEdge] == kNonManifold);
  e->halfEdge = halfEdge;
  e->v1 = e->v2 = e->f1 = e->f2 = e->keptEndpoint = kNone;
  e->cost = e->error = 0.0;
  e->path = PlacementPath::Optimal;
  e->groupCount = 0;
  e->wedges.clear();
  const uint32_t twin = conn.opposite[halfEdge];
  if (twin == kNonManifold) return Veto::NonManifold;
  e->v1 = ctx.mesh->cornerVertex(halfEdge);
  e->v2 = ctx.mesh->cornerVertex(nextCorner(halfEdge));
  e->f1 = faceOf(halfEdge);
  e->f2 = isTwin(twin) ? faceOf(twin) : kNone;
  const uint8_t flags1 = conn.vertexFlags[e->v1], flags2 = conn.vertexFlags[e->v2];
  if ((flags1 | flags2) & kVertexComplex) return Veto::NonManifold;
  if ((flags1 | flags2) & kVertexHeavy) return Veto::Valence;
  const bool locked1 = flags1 & kVertexLocked, locked2 = flags2 & kVertexLocked;
  if ((locked1 && locked2) || ((flags1 | flags2) & kVertexFrozen)) return Veto::Locked;

  const Vec3 p1 = positionOf(ctx, e->v1), p2 = positionOf(ctx, e->v2);
  e->origin = 0.5 * (p1 + p2);
  const bool endpoints = setup.options.placement == Placement::Endpoints;
  if ((flags1 & flags2 & kVertexSmooth) && !locked1 && !locked2 && !endpoints)
    return evaluateSmoothPair<Metric>(ctx, *e, full);
  gatherWedges(ctx, *e);
  unifyWedges(ctx, *e);
  assembleGroupQuadrics<Metric>(ctx, *e);
  GeometricQuadric vanished;  // the wedges whose faces all die, with their attributes free
  bool anyVanished = false;
  for (uint32_t g = 0; g < e->groupCount; ++g)
    if (!e->groupSurvives[g]) {
      Metric::reduce(setup, &e->groupQuadrics[size_t(g) * Metric::size(setup)], &vanished);
      anyVanished = true;
    }
  const GeometricQuadric* vanishedOrNull = anyVanished ? &vanished : nullptr;

  const Vec3 x1 = p1 - e->origin, x2 = p2 - e->origin;
  if (locked1 || locked2 || endpoints) {
    // Keep one endpoint: the locked one, or the cheaper of the two feasible ones.
    double best = -1.0;
    for (uint32_t keep : {e->v1, e->v2}) {
      if ((locked1 && keep != e->v1) || (locked2 && keep != e->v2)) continue;
      const Vec3 x = keep == e->v1 ? x1 : x2;
      const double cost = placeAttributesAndCost<Metric>(ctx, *e, x, keep, vanishedOrNull);
      if (cost >= 0.0 && (best < 0.0 || cost < best)) {
        best = cost;
        e->keptEndpoint = keep;
      }
    }
    if (best < 0.0) return locked1 || locked2 ? Veto::Locked : Veto::Seam;
    e->offset = e->keptEndpoint == e->v1 ? x1 : x2;
    // Re-run for the chosen endpoint so the evaluation holds its attributes.
    e->cost = placeAttributesAndCost<Metric>(ctx, *e, e->offset, e->keptEndpoint, vanishedOrNull);
    if (endpoints) mergeAdoptedGroups<Metric>(ctx, *e);
  } else {
    GeometricQuadric reduced = vanished;  // every wedge with its attributes free: the position's quadric
    for (uint32_t g = 0; g < e->groupCount; ++g)
      if (e->groupSurvives[g])
        Metric::reduce(setup, &e->groupQuadrics[size_t(g) * Metric::size(setup)], &reduced);
    VolumeConstraint volume;
    if (setup.options.preserveVolume) volume = volumeConstraint(ctx, *e);
    e->offset = placePosition(reduced, volume, borderConstraint(ctx, *e), &e->path);
    e->cost = placeAttributesAndCost<Metric>(ctx, *e, e->offset, kNone, vanishedOrNull);
  }
  const double area = groupArea<Metric>(ctx, *e);
  e->error = area > 0.0 ? std::sqrt(e->cost / area) : 0.0;
  // Values near the end of the float range (3e38 colours) overflow the quadrics: inf − inf is NaN, and a
  // NaN key would break the heap's order. Such a collapse is refused, the mesh around it kept.
  if (!std::isfinite(e->cost) || !std::isfinite(e->error) || !e->offset.allFinite()) return Veto::NonFinite;
  return Veto::None;
}

}  // namespace

Veto evaluateCandidate(const SimplifyContext& ctx, uint32_t halfEdge, Evaluation* out) {
  return withMetric(ctx.setup, [&](auto metric) { return evaluate<decltype(metric)>(ctx, halfEdge, out, true); });
}

bool lowerBoundOfCost(const SimplifyContext& ctx, uint32_t halfEdge, double* bound) {
  return withMetric(ctx.setup, [&](auto metric) {
    if constexpr (std::is_same_v<decltype(metric), DenseMetric>)
      return false;
    else
      return smoothPairBound<decltype(metric)>(ctx, halfEdge, bound);
  });
}

Veto evaluateCost(const SimplifyContext& ctx, uint32_t halfEdge, Evaluation* out) {
  return withMetric(ctx.setup, [&](auto metric) { return evaluate<decltype(metric)>(ctx, halfEdge, out, false); });
}

}  // namespace lodkit::detail
