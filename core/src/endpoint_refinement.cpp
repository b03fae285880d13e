// Stage "refine endpoints" (Endpoints placement only; ours, not the paper's): after the last collapse,
// each surviving vertex may take the position and attributes of any input vertex merged into it — all of
// them are input vertices, so the output still names input vertices only.
//
// A move is taken when it is a Pareto improvement of two measures, and among those the one with the
// lowest first measure:
//  - E_dist of Hoppe et al., "Mesh optimization" (1993), locally and with attributes the section-7 way:
//    over the input vertices merged into v and into its neighbours, the squared distance to the closest
//    point of the faces around them plus the squared deviation of the attributes interpolated there
//    (scaled by their weights) — how well the simplified surface covers the input (input → simplified);
//  - the memory-based quadric of the merged input faces at the vertex (equation 4 with every merged
//    wedge's quadric): how close the vertex and its attributes stay to the input (simplified → input).
// E_dist alone moves vertices off creases (fandisk at 1/2: rms ×30, measured); the quadric alone is
// memory-based simplification's measure, worse than memoryless with endpoints (bunny, armadillo +3–8 %).
//
// A vertex is moved only when it has one wedge and faces of one material, and the input vertex it moves
// to had one wedge and faces of that material only: with seams the wedges would need input vertices that
// share one position, and a caller that keeps one vertex buffer per material (glTF primitives) must find
// the vertex in the right one.
#include <algorithm>
#include <cmath>

#include "bvh.h"
#include "collapse_engine.h"
#include "dense_quadric.h"

namespace lodkit::detail {
namespace {

uint32_t survivorOf(std::vector<uint32_t>& mergedInto, uint32_t v) {
  uint32_t root = v;
  while (mergedInto[root] != kNone) root = mergedInto[root];
  while (mergedInto[v] != kNone) {  // path compression
    const uint32_t next = mergedInto[v];
    mergedInto[v] = root;
    v = next;
  }
  return root;
}

// A face's corners placed, with a bounding sphere for a quick rejection.
struct PlacedFace {
  double corner[3][3];
  Vec3 center;
  double radius;
  uint32_t face;
};

struct Refinement {
  std::vector<std::vector<uint32_t>> members;  // per surviving vertex: the input vertices merged into it
  std::vector<std::vector<uint32_t>> wedges;   // per surviving vertex: the input wedges merged into it
  std::vector<uint32_t> wedgeStart, wedgeList; // per input vertex: its input wedges (CSR)
  std::vector<double> scaled;                  // per input wedge: its scaled attributes, 0 where not in cost
  std::vector<uint32_t> carried;               // per wedge: the input wedge whose attributes it carries now
  // Scratch for one vertex.
  std::vector<uint32_t> candidates, ring, points, fan, others;
  std::vector<PlacedFace> placedFan, placedOthers;
  Vec3 fanLow, fanHigh;  // bounds of the fan's corners other than v
  std::vector<double> otherDistance, otherEnergy;  // per point, against the faces that do not move
  std::vector<double> quadric;
};

Vec3 inputPosition(const SimplifyContext& ctx, uint32_t u) {
  const double* p = &ctx.input.positions[3 * size_t(u)];
  return {p[0], p[1], p[2]};
}

PlacedFace placeFace(const SimplifyContext& ctx, uint32_t f, uint32_t moved, const Vec3& target) {
  PlacedFace placed;
  placed.face = f;
  Vec3 x[3];
  for (uint32_t k = 0; k < 3; ++k) {
    const uint32_t w = ctx.mesh->cornerVertex(3 * f + k);
    x[k] = w == moved ? target : positionOf(ctx, w);
    for (int a = 0; a < 3; ++a) placed.corner[k][a] = x[k][a];
  }
  placed.center = (x[0] + x[1] + x[2]) / 3.0;
  placed.radius = std::sqrt(std::max({(x[0] - placed.center).squaredNorm(), (x[1] - placed.center).squaredNorm(),
                                      (x[2] - placed.center).squaredNorm()}));
  return placed;
}

// The closest point of a placed face to input vertex u, if nearer than `nearest`.
struct Closest {
  double distance = HUGE_VAL;  // squared
  double barycentric[3] = {0.0, 0.0, 0.0};
  uint32_t face = kNone;
};

void closestOnFace(const SimplifyContext& ctx, uint32_t u, const PlacedFace& placed, Closest* nearest) {
  const double* p = &ctx.input.positions[3 * size_t(u)];
  const Vec3 point(p[0], p[1], p[2]);
  const double gap = (point - placed.center).norm() - placed.radius;
  if (gap > 0.0 && gap * gap >= nearest->distance) return;
  double closest[3], barycentric[3];
  closestPointOnTriangle(p, placed.corner[0], placed.corner[1], placed.corner[2], closest, barycentric);
  const double distance = (Vec3(closest[0], closest[1], closest[2]) - point).squaredNorm();
  if (!(distance < nearest->distance)) return;
  nearest->distance = distance;
  std::copy_n(barycentric, 3, nearest->barycentric);
  nearest->face = placed.face;
}

// The section-7 deviation of input vertex u at its closest point: the squared distance plus the squared
// deviation of the (scaled, in-cost) attributes interpolated there from the nearest of u's wedges'.
// `moved` carries input wedge `movedWedge`'s attributes.
double deviation(const SimplifyContext& ctx, const Refinement& r, uint32_t u, const Closest& nearest,
                 uint32_t moved, uint32_t movedWedge) {
  const uint32_t m = ctx.setup.rules.m;
  if (m == 0) return nearest.distance;
  const double* attributes[3];
  for (uint32_t k = 0; k < 3; ++k) {
    const uint32_t c = 3 * nearest.face + k;
    const uint32_t wedge = ctx.mesh->cornerVertex(c) == moved ? movedWedge : r.carried[ctx.mesh->cornerWedge[c]];
    attributes[k] = &r.scaled[size_t(wedge) * m];
  }
  const double* b = nearest.barycentric;
  double attributeDeviation = HUGE_VAL;
  for (uint32_t i = r.wedgeStart[u]; i < r.wedgeStart[u + 1]; ++i) {
    const double* own = &r.scaled[size_t(r.wedgeList[i]) * m];
    double sum = 0.0;
    for (uint32_t j = 0; j < m; ++j) {
      const double d = b[0] * attributes[0][j] + b[1] * attributes[1][j] + b[2] * attributes[2][j] - own[j];
      sum += d * d;
    }
    attributeDeviation = std::min(attributeDeviation, sum);
  }
  return nearest.distance + attributeDeviation;
}

// Whether moving `vertex` to `target` keeps every face around it within the fold-over veto's limits.
bool moveKeepsFaces(const SimplifyContext& ctx, uint32_t vertex, const Vec3& target) {
  const double cosLimit = ctx.setup.foldOverCos;
  const Vec3 old = positionOf(ctx, vertex);
  bool ok = true;
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    Vec3 normal, before;
    ok = ok && checkMovedFace(positionOf(ctx, ctx.mesh->cornerVertex(nextCorner(c))),
                              positionOf(ctx, ctx.mesh->cornerVertex(prevCorner(c))), old, target, cosLimit,
                              &normal, &before) == Veto::None;
  });
  return ok;
}

void groupByVertex(SimplifyContext& ctx, Refinement& r) {
  const size_t vertices = ctx.mesh->vertexCount(), wedges = ctx.input.wedgeVertex.size();
  const uint32_t m = ctx.setup.rules.m;
  r.members.assign(vertices, {});
  r.wedges.assign(vertices, {});
  for (uint32_t u = 0; u < vertices; ++u) r.members[survivorOf(ctx.input.mergedInto, u)].push_back(u);
  r.wedgeStart.assign(vertices + 1, 0);
  for (uint32_t w = 0; w < wedges; ++w) {
    const uint32_t u = ctx.input.wedgeVertex[w];
    ++r.wedgeStart[u + 1];
    r.wedges[survivorOf(ctx.input.mergedInto, u)].push_back(w);
  }
  for (size_t u = 0; u < vertices; ++u) r.wedgeStart[u + 1] += r.wedgeStart[u];
  r.wedgeList.resize(wedges);
  std::vector<uint32_t> fill(r.wedgeStart.begin(), r.wedgeStart.end() - 1);
  for (uint32_t w = 0; w < wedges; ++w) r.wedgeList[fill[ctx.input.wedgeVertex[w]]++] = w;
  r.scaled.assign(wedges * m, 0.0);
  for (uint32_t w = 0; w < wedges; ++w) {
    scaledAttributes(ctx, w, m, r.scaled.data() + size_t(w) * m);  // data(): m may be 0, the vector empty
    for (uint32_t j = 0; j < m; ++j)
      if (!ctx.setup.rules.inCost[j]) r.scaled[size_t(w) * m + j] = 0.0;
  }
  r.carried.resize(wedges);
  for (uint32_t w = 0; w < wedges; ++w) r.carried[w] = w;
  r.quadric.assign(ctx.setup.quadricSize, 0.0);
}

// The memory-based quadric of v's merged wedges at input vertex u's position and attributes.
// (Attributes outside the cost are 0 in r.scaled; both evaluations ignore them: GH98 has none.)
double quadricFit(const SimplifyContext& ctx, const Refinement& r, uint32_t u) {
  const double* s = r.scaled.data() + size_t(r.wedgeList[r.wedgeStart[u]]) * ctx.setup.rules.m;
  const Vec3 x = inputPosition(ctx, u);
  return ctx.setup.dense ? evaluateDenseQuadric(r.quadric.data(), ctx.setup.rules.m, x, s)
                   : evaluateQuadric(r.quadric.data(), ctx.setup.rules.quadricWidth, ctx.setup.rules.inCost.data(), x, s);
}

// Local E_dist with v at `target` carrying `wedge`'s attributes: only the faces around v move, the rest
// was measured once. A point farther from the moved fan's bounding box than from the faces that stay
// keeps its deviation.
double distanceEnergy(const SimplifyContext& ctx, Refinement& r, uint32_t v, const Vec3& target, uint32_t wedge) {
  const Vec3 low = r.fanLow.cwiseMin(target), high = r.fanHigh.cwiseMax(target);
  r.placedFan.clear();
  for (uint32_t f : r.fan) r.placedFan.push_back(placeFace(ctx, f, v, target));
  double sum = 0.0;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const uint32_t u = r.points[i];
    const Vec3 p = inputPosition(ctx, u);
    if (((low - p).cwiseMax(p - high).cwiseMax(0.0)).squaredNorm() >= r.otherDistance[i]) {
      sum += r.otherEnergy[i];
      continue;
    }
    Closest nearest;
    nearest.distance = r.otherDistance[i];
    for (const PlacedFace& placed : r.placedFan) closestOnFace(ctx, u, placed, &nearest);
    sum += nearest.face == kNone ? r.otherEnergy[i] : deviation(ctx, r, u, nearest, v, wedge);
  }
  return sum;
}

// Collects v's ring, the input vertices merged into it (the points), the faces around v (which move) and
// around its neighbours (which do not), and each point's deviation from the latter.
void gatherNeighbourhood(SimplifyContext& ctx, Refinement& r, uint32_t v) {
  const WedgeMesh& mesh = *ctx.mesh;
  auto& stamp = ctx.work.vertexStamp;
  const uint32_t mark = ++ctx.work.vertexMark;
  r.ring.assign(1, v);
  stamp[v] = mark;
  r.fan.clear();
  r.fanLow = Vec3::Constant(HUGE_VAL);
  r.fanHigh = Vec3::Constant(-HUGE_VAL);
  forEachCorner(ctx.conn, v, [&](uint32_t c) {
    r.fan.push_back(faceOf(c));
    for (uint32_t u : {mesh.cornerVertex(nextCorner(c)), mesh.cornerVertex(prevCorner(c))}) {
      r.fanLow = r.fanLow.cwiseMin(positionOf(ctx, u));
      r.fanHigh = r.fanHigh.cwiseMax(positionOf(ctx, u));
      if (stamp[u] != mark) {
        stamp[u] = mark;
        r.ring.push_back(u);
      }
    }
  });
  r.points.clear();
  r.others.clear();
  for (uint32_t u : r.ring) {
    r.points.insert(r.points.end(), r.members[u].begin(), r.members[u].end());
    if (u == v) continue;
    forEachCorner(ctx.conn, u, [&](uint32_t c) {
      const uint32_t f = faceOf(c);
      if (std::find(r.fan.begin(), r.fan.end(), f) == r.fan.end()) r.others.push_back(f);
    });
  }
  std::sort(r.others.begin(), r.others.end());
  r.others.erase(std::unique(r.others.begin(), r.others.end()), r.others.end());
  r.otherDistance.assign(r.points.size(), HUGE_VAL);
  r.otherEnergy.assign(r.points.size(), HUGE_VAL);
  r.placedOthers.clear();
  for (uint32_t f : r.others) r.placedOthers.push_back(placeFace(ctx, f, kNone, Vec3::Zero()));
  for (size_t i = 0; i < r.points.size(); ++i) {
    Closest nearest;
    for (const PlacedFace& placed : r.placedOthers) closestOnFace(ctx, r.points[i], placed, &nearest);
    if (nearest.face == kNone) continue;
    r.otherDistance[i] = nearest.distance;
    r.otherEnergy[i] = deviation(ctx, r, r.points[i], nearest, kNone, kNone);
  }
}

// The one material of the faces around v, or kNone when they have several (or v has none).
uint32_t fanMaterial(const SimplifyContext& ctx, uint32_t v) {
  if (ctx.conn.firstCorner[v] == kNone) return kNone;
  const uint32_t material = ctx.mesh->faceMaterial[faceOf(ctx.conn.firstCorner[v])];
  bool one = true;
  forEachCorner(ctx.conn, v, [&](uint32_t c) { one &= ctx.mesh->faceMaterial[faceOf(c)] == material; });
  return one ? material : kNone;
}

// v's single wedge, or kNone when its corners point at several.
uint32_t onlyWedge(const SimplifyContext& ctx, uint32_t v) {
  const uint32_t w = ctx.mesh->cornerWedge[ctx.conn.firstCorner[v]];
  bool one = true;
  forEachCorner(ctx.conn, v, [&](uint32_t c) { one &= ctx.mesh->cornerWedge[c] == w; });
  return one ? w : kNone;
}

void refineVertex(SimplifyContext& ctx, Refinement& r, uint32_t v) {
  const uint32_t w = onlyWedge(ctx, v), material = fanMaterial(ctx, v);
  if (w == kNone || material == kNone) return;
  std::fill(r.quadric.begin(), r.quadric.end(), 0.0);
  for (uint32_t iw : r.wedges[v]) {  // coefficient-wise, so for the sparse and the dense (GH98) form alike
    const double* stored = &ctx.input.quadrics[size_t(iw) * ctx.setup.quadricSize];
    for (uint32_t k = 0; k < ctx.setup.quadricSize; ++k) r.quadric[k] += stored[k];
  }
  const uint32_t current = ctx.positionSource[v];
  const double currentFit = quadricFit(ctx, r, current);
  r.candidates.clear();
  for (uint32_t u : r.members[v])
    if (u != current && r.wedgeStart[u + 1] - r.wedgeStart[u] == 1 && ctx.input.material[u] == material &&
        quadricFit(ctx, r, u) <= currentFit)
      r.candidates.push_back(u);
  if (r.candidates.empty()) return;
  gatherNeighbourhood(ctx, r, v);
  double best = distanceEnergy(ctx, r, v, positionOf(ctx, v), w);
  uint32_t chosen = current;
  for (uint32_t u : r.candidates) {
    const Vec3 x = inputPosition(ctx, u);
    const double energy = distanceEnergy(ctx, r, v, x, r.wedgeList[r.wedgeStart[u]]);
    if (energy < best && moveKeepsFaces(ctx, v, x)) {
      best = energy;
      chosen = u;
    }
  }
  if (chosen == current) return;
  const Vec3 x = inputPosition(ctx, chosen);
  for (int k = 0; k < 3; ++k) ctx.positions[3 * size_t(v) + k] = x[k];
  ctx.positionSource[v] = chosen;
  const uint32_t m = ctx.setup.rules.m, from = r.wedgeList[r.wedgeStart[chosen]];
  WedgeMesh& mesh = *ctx.mesh;
  std::copy_n(mesh.wedgeAttributes.data() + size_t(from) * m, m, mesh.wedgeAttributes.data() + size_t(w) * m);
  r.carried[w] = from;  // w's row of r.scaled stays the input's: w's input vertex is a point of later vertices
  mesh.wedgeSource[w] = mesh.wedgeSource[from];
  ++ctx.refinedVertices;
}

}  // namespace

void recordInputForRefinement(SimplifyContext& ctx) {
  ctx.input.mergedInto.assign(ctx.mesh->vertexCount(), kNone);
  ctx.input.wedgeVertex = ctx.mesh->wedgeVertex;
  ctx.input.material.assign(ctx.mesh->vertexCount(), kNone);
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) ctx.input.material[v] = fanMaterial(ctx, v);
  ctx.input.quadrics = ctx.wedgeQuadrics;
  ctx.input.positions = ctx.positions;
}

void refineEndpoints(SimplifyContext& ctx) {
  Refinement r;
  groupByVertex(ctx, r);
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) {
    if ((ctx.conn.vertexFlags[v] & (kVertexDead | kVertexLocked | kVertexComplex)) || r.members[v].size() < 2) continue;
    if (ctx.conn.firstCorner[v] == kNone) continue;
    refineVertex(ctx, r, v);
  }
}

}  // namespace lodkit::detail
