// Quadrics of the current mesh: cached face quadrics, edge quadrics, and the memory-based wedge quadrics.
#include <algorithm>
#include <cmath>
#include <type_traits>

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

namespace {

// Positions and the first `width` scaled attributes (stride m) of face f's corners.
inline void gatherCorners(const SimplifyContext& ctx, uint32_t f, uint32_t width, Vec3 p[3], double* attributes) {
  const uint32_t m = ctx.setup.rules.m;
  for (uint32_t k = 0; k < 3; ++k) {
    p[k] = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + k));
    scaledAttributes(ctx, ctx.mesh->cornerWedge[3 * f + k], width, attributes + k * m);
  }
}

// Face f's area·Q_f (equations 1 and 3, origin at zero) into q: its frame first, anchored at its first
// corner so the three corners' wedges get the very same planes, then the quadric expanded once — a
// wedge rebuild only sums these.
template <class Metric>
void computeFaceQuadric(const SimplifyContext& ctx, uint32_t f, double* q) {
  const Setup& setup = ctx.setup;
  Workspace& work = ctx.work;
  Vec3 p[3];
  double* attributes = work.cornerAttributes.data();
  const uint32_t m = setup.rules.m, width = Metric::width(setup), size = Metric::size(setup);
  gatherCorners(ctx, f, width, p, attributes);
  double* frame = work.faceFrame.data();
  double* offsets = work.faceOffsets.data();
  computeFaceFrame(p[0], p[1], p[2], attributes, attributes + m, attributes + 2 * m, width, frame);
  faceOffsets(width, FaceFrameView{frame, width}, p[0], attributes, Vec3::Zero(), offsets);
  for (uint32_t k = 0; k < size; ++k) q[k] = 0.0;
  addFaceQuadricAt(q, width, FaceFrameView{frame, width}, offsets, setup.rules.inCost.data());
}

// Memoryless: face f's entry of the cache.
template <class Metric>
void refreshFace(SimplifyContext& ctx, uint32_t f) {
  computeFaceQuadric<Metric>(ctx, f, &ctx.faceQuadrics[size_t(f) * Metric::size(ctx.setup)]);
}

// Section 5: a sharp or boundary half-edge's edge quadric goes to the corners at both its ends — here,
// the half-edges of corner c's face that start (c) and end (prev(c)) at `vertex`.
// The test (three flags) is inline, the rare sharp case is not.
template <class Metric>
void addSharpEdgeQuadricsAt(const SimplifyContext& ctx, uint32_t vertex, uint32_t c, uint32_t next, uint32_t prev,
                            double* q) {
  if (isSharpBetween(ctx, c, vertex, next))
    Metric::addGeometric(ctx.setup, q, edgeQuadric(ctx, c, Vec3::Zero()));
  if (isSharpBetween(ctx, prevCorner(c), prev, vertex))
    Metric::addGeometric(ctx.setup, q, edgeQuadric(ctx, prevCorner(c), Vec3::Zero()));
}

template <class Metric>
inline void addEdgeQuadricsAt(const SimplifyContext& ctx, uint32_t vertex, uint32_t c, double* q) {
  const uint32_t next = ctx.mesh->cornerVertex(nextCorner(c)), prev = ctx.mesh->cornerVertex(prevCorner(c));
  const uint8_t* flags = ctx.conn.vertexFlags.data();
  if (flags[vertex] & flags[next] & flags[prev] & kVertexSmooth) return;  // no sharp edge between smooth ends
  addSharpEdgeQuadricsAt<Metric>(ctx, vertex, c, next, prev, q);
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

// The wedge quadrics of `vertex`: the sum of faceQuadric(f) over its faces plus its sharp edges'
// quadrics, in ring order.
template <class Metric, class FaceQuadric>
void sumWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex, FaceQuadric&& faceQuadric) {
  const uint32_t size = Metric::size(ctx.setup);
  const Connectivity& conn = ctx.conn;
  if (conn.vertexFlags[vertex] & kVertexSmooth) {  // one wedge: its quadric starts as the first face's
    const uint32_t first = conn.firstCorner[vertex];
    double* q = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[first]) * size];
    // A smooth vertex's fan is closed, so its corners' next vertices are all its neighbours: when they
    // are smooth too, no edge of the ring is sharp (addEdgeQuadricsAt adds nothing) and the faces alone
    // are summed, in the same order.
    uint8_t ring = kVertexSmooth;
    uint32_t c = first;
    do {
      ring &= conn.vertexFlags[ctx.mesh->cornerVertex(nextCorner(c))];
      c = conn.nextAroundVertex[c];
    } while (c != first);
    if (ring & kVertexSmooth) {
      setCoefficients(q, faceQuadric(faceOf(first)), size);
      for (c = conn.nextAroundVertex[first]; c != first; c = conn.nextAroundVertex[c])
        addCoefficients(q, faceQuadric(faceOf(c)), size);
      return;
    }
    setCoefficients(q, faceQuadric(faceOf(first)), size);
    addEdgeQuadricsAt<Metric>(ctx, vertex, first, q);
    for (c = conn.nextAroundVertex[first]; c != first; c = conn.nextAroundVertex[c]) {
      addCoefficients(q, faceQuadric(faceOf(c)), size);
      addEdgeQuadricsAt<Metric>(ctx, vertex, c, q);
    }
    return;
  }
  zeroWedgeQuadrics(ctx, vertex);
  forEachCorner(conn, vertex, [&](uint32_t c) {
    double* q = &ctx.wedgeQuadrics[size_t(ctx.mesh->cornerWedge[c]) * size];
    addCoefficients(q, faceQuadric(faceOf(c)), size);
    addEdgeQuadricsAt<Metric>(ctx, vertex, c, q);
  });
}

// Sparse: area·Q_f of each face around the vertex — cached (memoryless), else computed here (the
// memory-based fill, which needs each face three times but keeps no cache: 11 + 4m doubles a face would
// more than double its peak) — plus its sharp edges' quadrics.
template <uint32_t W>
void refreshWedgeQuadricsOf(SimplifyContext& ctx, SparseMetricOf<W> metric, uint32_t vertex) {
  using Metric = decltype(metric);
  const uint32_t size = Metric::size(ctx.setup);
  if (!ctx.faceQuadrics.empty()) {
    LODKIT_ASSERT(ctx.faceQuadrics.size() == ctx.mesh->faceCount() * size_t(size));
    const double* cache = ctx.faceQuadrics.data();
    sumWedgeQuadrics<Metric>(ctx, vertex, [&](uint32_t f) { return cache + size_t(f) * size; });
    return;
  }
  double* scratch = ctx.work.faceQuadric.data();
  sumWedgeQuadrics<Metric>(ctx, vertex, [&](uint32_t f) -> const double* {
    computeFaceQuadric<Metric>(ctx, f, scratch);
    return scratch;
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
    gatherCorners(ctx, faceOf(c), ctx.setup.rules.quadricWidth, p, attributes);
    addDenseFaceQuadric(q, m, p[0], p[1], p[2], attributes, attributes + m, attributes + 2 * m, Vec3::Zero());
    addEdgeQuadricsAt<DenseMetric>(ctx, vertex, c, q);
  });
}

}  // namespace

void refreshWedgeQuadrics(SimplifyContext& ctx, uint32_t vertex) {
  withMetric(ctx.setup, [&](auto metric) { refreshWedgeQuadricsOf(ctx, metric, vertex); });
}

void refreshFaceQuadrics(SimplifyContext& ctx, uint32_t vertex) {
  withMetric(ctx.setup, [&](auto metric) {
    if constexpr (!std::is_same_v<decltype(metric), DenseMetric>)
      forEachCorner(ctx.conn, vertex, [&](uint32_t c) { refreshFace<decltype(metric)>(ctx, faceOf(c)); });
  });
}

void fillWedgeQuadrics(SimplifyContext& ctx) {
  const Setup& setup = ctx.setup;
  ctx.wedgeQuadrics.assign(ctx.mesh->wedgeCount() * size_t(setup.quadricSize), 0.0);
  // Memoryless: face quadrics once per face (a face has three corners), kept for the rebuilds.
  if (!setup.dense && setup.options.memoryless) {
    ctx.faceQuadrics.resize(ctx.mesh->faceCount() * size_t(setup.quadricSize));
    withMetric(setup, [&](auto metric) {
      if constexpr (!std::is_same_v<decltype(metric), DenseMetric>)
        for (uint32_t f = 0; f < ctx.mesh->faceCount(); ++f) refreshFace<decltype(metric)>(ctx, f);
    });
  }
  for (uint32_t v = 0; v < ctx.mesh->vertexCount(); ++v) refreshWedgeQuadrics(ctx, v);
}

}  // namespace lodkit::detail
