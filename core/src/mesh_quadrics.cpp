// Quadrics of the current mesh: face frames, edge quadrics, and the memory-based wedge quadrics.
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

void scaledAttributes(const SimplifyContext& ctx, uint32_t wedge, double* out) {
  const uint32_t m = ctx.rules.m;
  const float* raw = ctx.mesh->wedgeAttributes.data() + size_t(wedge) * m;
  for (uint32_t j = 0; j < m; ++j) out[j] = double(raw[j]) * ctx.rules.scale[j];
}

void updateFaceFrame(SimplifyContext& ctx, uint32_t f) {
  const uint32_t m = ctx.rules.m;
  double* attr = ctx.scratch.cornerAttributes.data();
  Vec3 p[3];
  for (uint32_t k = 0; k < 3; ++k) {
    p[k] = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + k));
    scaledAttributes(ctx, ctx.mesh->cornerWedge[3 * f + k], attr + k * m);
  }
  computeFaceFrame(p[0], p[1], p[2], attr, attr + m, attr + 2 * m,
                   FaceFrameView{&ctx.faceFrames[size_t(f) * faceFrameSize(m)], m});
}

void fillWedgeQuadrics(SimplifyContext& ctx) {
  const uint32_t m = ctx.rules.m, size = ctx.quadricSize;
  const size_t faces = ctx.mesh->faceCount();
  ctx.wedgeQuadrics.assign(ctx.mesh->wedgeCount() * size, 0.0);
  std::vector<double> face(size);
  std::vector<float> frameData(faceFrameSize(m));
  double* attr = ctx.scratch.cornerAttributes.data();
  const Vec3 origin = Vec3::Zero();
  for (uint32_t f = 0; f < faces; ++f) {
    Vec3 p[3];
    for (uint32_t k = 0; k < 3; ++k) {
      p[k] = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + k));
      scaledAttributes(ctx, ctx.mesh->cornerWedge[3 * f + k], attr + k * m);
    }
    std::fill(face.begin(), face.end(), 0.0);
    if (ctx.dense) {
      addDenseFaceQuadric(face.data(), m, p[0], p[1], p[2], attr, attr + m, attr + 2 * m, origin);
    } else {
      FaceFrameView frame{frameData.data(), m};
      computeFaceFrame(p[0], p[1], p[2], attr, attr + m, attr + 2 * m, frame);
      addFaceQuadric(face.data(), m, frame, p[0], attr, origin, ctx.rules.inCost.data());
    }
    for (uint32_t k = 0; k < 3; ++k) {
      double* wedge = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[3 * f + k]) * size];
      for (uint32_t i = 0; i < size; ++i) wedge[i] += face[i];
    }
  }
  // Section 5: the edge quadric of a sharp or boundary edge goes to the face's corners at its two ends.
  for (uint32_t c = 0; c < 3 * faces; ++c) {
    if (!isSharp(ctx, c)) continue;
    const GeometricQuadric edge = edgeQuadric(ctx, c, origin);
    for (uint32_t corner : {c, nextCorner(c)}) {
      double* wedge = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[corner]) * size];
      if (ctx.dense) addDenseGeometric(wedge, m, edge);
      else addGeometricToQuadric(wedge, edge);
    }
  }
}

}  // namespace lodkit::detail
