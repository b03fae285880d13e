// Quadrics of the current mesh: face frames, edge quadrics, and the memory-based wedge quadrics.
#include <algorithm>
#include <cmath>

#include "assert.h"
#include "collapse_engine.h"
#include "quadric_metric.h"

namespace lodkit::detail {

bool isSharp(const SimplifyContext& ctx, uint32_t c) {
  return isSharpBetween(ctx, c, ctx.mesh->cornerVertex(c), ctx.mesh->cornerVertex(nextCorner(c)));
}

bool isSharpBetween(const SimplifyContext& ctx, uint32_t c, uint32_t from, uint32_t to) {
  if (ctx.conn.vertexFlags[from] & ctx.conn.vertexFlags[to] & kVertexSmooth)
    return false;  // both ends smooth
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
  const SimplifyOptions& options = ctx.setup.options;
  const double weight = ctx.conn.opposite[c] == kBoundary ? options.boundaryWeight : options.sharpEdgeWeight;
  const Vec3 unit = planeNormal / length;
  return planeQuadric(unit, unit.dot(origin - a), weight * edge.squaredNorm());
}

void scaledAttributes(const SimplifyContext& ctx, uint32_t wedge, uint32_t count, double* out) {
  const AttributeRules& rules = ctx.setup.rules;
  const float* raw = ctx.mesh->wedgeAttributes.data() + size_t(wedge) * rules.m;
  for (uint32_t j = 0; j < count; ++j) out[j] = double(raw[j]) * rules.scale[j];
}

namespace {

// Positions and scaled attributes (the quadrics' width, stride m) of face f's corners.
void gatherCorners(const SimplifyContext& ctx, uint32_t f, Vec3 p[3], double* attributes) {
  const uint32_t m = ctx.setup.rules.m;
  for (uint32_t k = 0; k < 3; ++k) {
    p[k] = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + k));
    scaledAttributes(ctx, ctx.mesh->cornerWedge[3 * f + k], ctx.setup.rules.quadricWidth, attributes + k * m);
  }
}

// Face f's frame and its planes' offsets at the origin, anchored at its first corner (so the three
// corners' wedges get the very same planes).
void computeFrameOf(const SimplifyContext& ctx, uint32_t f, float* frame, double* offsets) {
  Vec3 p[3];
  double* attributes = ctx.work.cornerAttributes.data();
  const uint32_t m = ctx.setup.rules.m, width = ctx.setup.rules.quadricWidth;
  gatherCorners(ctx, f, p, attributes);
  computeFaceFrame(p[0], p[1], p[2], attributes, attributes + m, attributes + 2 * m, width, frame);
  faceOffsets(width, FaceFrameView{frame, width}, p[0], attributes, Vec3::Zero(), offsets);
}

// Recomputes face f's cached frame and offsets.
void refreshFace(SimplifyContext& ctx, uint32_t f) {
  const Setup& setup = ctx.setup;
  computeFrameOf(ctx, f, &ctx.faceFrames[size_t(f) * setup.frameSize],
                 &ctx.faceOffsets[size_t(f) * faceOffsetCount(setup.rules.quadricWidth)]);
}

// Section 5: a sharp or boundary half-edge's edge quadric goes to the corners at both its ends — here,
// the half-edges of corner c's face that start (c) and end (prev(c)) at `vertex`.
template <class Metric>
void addEdgeQuadricsAt(const SimplifyContext& ctx, uint32_t vertex, uint32_t c, double* q) {
  const uint32_t next = ctx.mesh->cornerVertex(nextCorner(c)), prev = ctx.mesh->cornerVertex(prevCorner(c));
  const uint8_t* flags = ctx.conn.vertexFlags.data();
  if (flags[vertex] & flags[next] & flags[prev] & kVertexSmooth) return;  // no sharp edge between smooth ends
  if (isSharpBetween(ctx, c, vertex, next))
    Metric::addGeometric(ctx.setup, q, edgeQuadric(ctx, c, Vec3::Zero()));
  if (isSharpBetween(ctx, prevCorner(c), prev, vertex))
    Metric::addGeometric(ctx.setup, q, edgeQuadric(ctx, prevCorner(c), Vec3::Zero()));
}

// Zeroes the quadric of every wedge of `vertex`, each once.
void zeroWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex) {
  const uint32_t size = ctx.setup.quadricSize;
  if (ctx.conn.vertexFlags[vertex] & kVertexSmooth) {  // one wedge
    std::fill_n(&ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[ctx.conn.firstCorner[vertex]]) * size], size,
                0.0);
    return;
  }
  Workspace& work = ctx.work;
  ++work.stamp;
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    const uint32_t w = ctx.mesh->cornerWedge[c];
    if (work.wedgeStamp[w] == work.stamp) return;
    work.wedgeStamp[w] = work.stamp;
    std::fill_n(&ctx.wedgeQuadrics[size_t(w) * size], size, 0.0);
  });
}

// Sparse: area·Q_f of each face around the vertex from its cached frame and offsets (equations 1 and 3).
void refreshWedgeQuadricsOf(SimplifyContext& ctx, SparseMetric, uint32_t vertex) {
  const Setup& setup = ctx.setup;
  const uint32_t size = setup.quadricSize, width = setup.rules.quadricWidth,
                 offsetCount = faceOffsetCount(width);
  LODKIT_ASSERT(ctx.faceFrames.size() == ctx.mesh->faceCount() * size_t(setup.frameSize));
  zeroWedgeQuadrics(ctx, vertex);
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    const uint32_t f = faceOf(c);
    double* q = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[c]) * size];
    const FaceFrameView frame{&ctx.faceFrames[size_t(f) * setup.frameSize], width};
    addFaceQuadricAt(q, width, frame, &ctx.faceOffsets[size_t(f) * offsetCount], setup.rules.inCost.data());
    addEdgeQuadricsAt<SparseMetric>(ctx, vertex, c, q);
  });
}

// Dense (GH98): from the face's corners.
void refreshWedgeQuadricsOf(SimplifyContext& ctx, DenseMetric, uint32_t vertex) {
  const uint32_t size = ctx.setup.quadricSize, m = ctx.setup.rules.m;
  zeroWedgeQuadrics(ctx, vertex);
  double* attributes = ctx.work.cornerAttributes.data();
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    double* q = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[c]) * size];
    Vec3 p[3];
    gatherCorners(ctx, faceOf(c), p, attributes);
    addDenseFaceQuadric(q, m, p[0], p[1], p[2], attributes, attributes + m, attributes + 2 * m, Vec3::Zero());
    addEdgeQuadricsAt<DenseMetric>(ctx, vertex, c, q);
  });
}

}  // namespace

void refreshWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex) {
  withMetric(ctx.setup, [&](auto metric) { refreshWedgeQuadricsOf(ctx, metric, vertex); });
}

void refreshFaceFrames(SimplifyContext& ctx, uint32_t vertex) {
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) { refreshFace(ctx, faceOf(c)); });
}

void fillWedgeQuadrics(SimplifyContext& ctx) {
  const Setup& setup = ctx.setup;
  ctx.wedgeQuadrics.assign(ctx.mesh->wedgeCount() * size_t(setup.quadricSize), 0.0);
  // Frames once per face (a face has three corners); kept for the run when memoryless rebuilds need them.
  if (setup.frameSize > 0) {
    ctx.faceFrames.resize(ctx.mesh->faceCount() * size_t(setup.frameSize));
    ctx.faceOffsets.resize(ctx.mesh->faceCount() * size_t(faceOffsetCount(setup.rules.quadricWidth)));
    for (uint32_t f = 0; f < ctx.mesh->faceCount(); ++f) refreshFace(ctx, f);
  }
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) refreshWedgeQuadrics(ctx, v);
  if (!setup.options.memoryless) {
    std::vector<float>().swap(ctx.faceFrames);
    std::vector<double>().swap(ctx.faceOffsets);
  }
}

}  // namespace lodkit::detail
