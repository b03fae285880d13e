// Quadrics of the current mesh: face frames, edge quadrics, and the memory-based wedge quadrics.
#include <algorithm>
#include <cmath>

#include "collapse_engine.h"
#include "dense_quadric.h"

namespace lodkit::detail {

bool isSharp(const SimplifyContext& ctx, uint32_t c) {
  return isSharpBetween(ctx, c, ctx.mesh->cornerVertex(c), ctx.mesh->cornerVertex(nextCorner(c)));
}

bool isSharpBetween(const SimplifyContext& ctx, uint32_t c, uint32_t from, uint32_t to) {
  if (ctx.conn.vertexFlags[from] & ctx.conn.vertexFlags[to] & kVertexSmooth) return false;  // both ends smooth
  const uint32_t twin = ctx.conn.opposite[c];
  if (!isTwin(twin)) return true;
  const std::vector<uint32_t>& wedge = ctx.mesh->cornerWedge;
  // Half-edge a → b at c; the twin runs b → a, so its corner at a is next(twin) and at b is twin.
  return wedge[c] != wedge[nextCorner(twin)] || wedge[nextCorner(c)] != wedge[twin];
}

GeometricQuadric edgeQuadric(const SimplifyContext& ctx, uint32_t c, const Vec3& origin) {
  const Vec3 a = positionOf(ctx, ctx.mesh->cornerVertex(c));
  const Vec3 b = positionOf(ctx, ctx.mesh->cornerVertex(nextCorner(c)));
  const Vec3 apex = positionOf(ctx, ctx.mesh->cornerVertex(prevCorner(c)));
  const Vec3 edge = b - a;
  const Vec3 faceNormal = edge.cross(apex - a);
  // The plane through the edge perpendicular to the face (GH98); weighted by the squared edge length so
  // it scales like the area-weighted face quadrics it competes with.
  const Vec3 planeNormal = edge.cross(faceNormal);
  const double length = planeNormal.norm();
  if (!(length > 0.0)) return {};
  const double weight = ctx.conn.opposite[c] == kBoundary ? ctx.options.boundaryWeight : ctx.options.sharpEdgeWeight;
  const Vec3 unit = planeNormal / length;
  return planeQuadric(unit, unit.dot(origin - a), weight * edge.squaredNorm());
}

void scaledAttributes(const SimplifyContext& ctx, uint32_t wedge, uint32_t count, double* out) {
  const float* raw = ctx.mesh->wedgeAttributes.data() + size_t(wedge) * ctx.rules.m;
  for (uint32_t j = 0; j < count; ++j) out[j] = double(raw[j]) * ctx.rules.scale[j];
}

// area·Q_f of face f (equations 1 and 3; the dense GH98 form with the dense metric), in normalized
// coordinates, added to q.
void addNormalizedFaceQuadric(SimplifyContext& ctx, uint32_t f, double* q) {
  const uint32_t m = ctx.rules.m;
  double* attr = ctx.scratch.cornerAttributes.data();
  const Vec3 origin = Vec3::Zero();
  Vec3 p[3];
  for (uint32_t k = 0; k < 3; ++k) {
    p[k] = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + k));
    scaledAttributes(ctx, ctx.mesh->cornerWedge[3 * f + k], ctx.rules.quadricWidth, attr + k * m);
  }
  if (ctx.dense) {
    addDenseFaceQuadric(q, m, p[0], p[1], p[2], attr, attr + m, attr + 2 * m, origin);
    return;
  }
  const FaceFrameView frame{ctx.scratch.faceFrame.data(), ctx.rules.quadricWidth};
  computeFaceFrame(p[0], p[1], p[2], attr, attr + m, attr + 2 * m, frame);
  addFaceQuadric(q, ctx.rules.quadricWidth, frame, p[0], attr, origin, ctx.rules.inCost.data());
}

void refreshWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex) {
  const uint32_t size = ctx.quadricSize, m = ctx.rules.m;
  const std::vector<uint32_t>& cornerWedge = ctx.mesh->cornerWedge;
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    std::fill_n(&ctx.wedgeQuadrics[size_t(cornerWedge[c]) * size], size, 0.0);
  });
  const Vec3 origin = Vec3::Zero();
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    double* q = &ctx.wedgeQuadrics[size_t(cornerWedge[c]) * size];
    addNormalizedFaceQuadric(ctx, faceOf(c), q);
    // Section 5: a sharp or boundary half-edge's edge quadric goes to the corners at both its ends —
    // here, the half-edges of this face that start (c) and end (prev(c)) at this corner.
    const uint32_t next = ctx.mesh->cornerVertex(nextCorner(c)), prev = ctx.mesh->cornerVertex(prevCorner(c));
    for (uint32_t h : {c, prevCorner(c)}) {
      if (!(h == c ? isSharpBetween(ctx, h, vertex, next) : isSharpBetween(ctx, h, prev, vertex))) continue;
      const GeometricQuadric edge = edgeQuadric(ctx, h, origin);
      if (ctx.dense) addDenseGeometric(q, m, edge);
      else addGeometricToQuadric(q, edge);
    }
  });
}

void fillWedgeQuadrics(SimplifyContext& ctx) {
  ctx.wedgeQuadrics.assign(ctx.mesh->wedgeCount() * size_t(ctx.quadricSize), 0.0);
  ctx.scratch.faceFrame.assign(faceFrameSize(ctx.rules.quadricWidth), 0.0f);
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) refreshWedgeQuadrics(ctx, v);
}

}  // namespace lodkit::detail
