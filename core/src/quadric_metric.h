// The metric as a compile-time policy (STYLE 18): the collapse engine's hot functions are templates on
// one of these, instantiated once per quadric form, so no `dense` branch sits inside them.
//
//   SparseMetric — Hoppe 1999's sparse quadric (sparse_quadric.h), 11 + 4w numbers; also GH97, where the
//                  attributes stay out of the cost (rules.inCost) and follow by projection.
//   DenseMetric  — Garland–Heckbert 1998's dense (3+m)-dimensional quadric (dense_quadric.h).
//
// Each offers the same operations on a flat quadric of size(setup) doubles. The sparse policy also fixes
// the attribute width at compile time for the common widths — 0 (geometry), 3 (normals, or colours),
// 5 (normals and UVs) and 6 (normals and colours) — so the 11 + 4w coefficient loops unroll; other widths
// use SparseMetricOf<kAnyWidth>.
#pragma once

#include "collapse_engine.h"
#include "dense_quadric.h"
#include "sparse_quadric.h"

namespace lodkit::detail {

constexpr uint32_t kAnyWidth = 0xffffffffu;

template <uint32_t W>
struct SparseMetricOf {
  // Attribute floats a quadric carries (and solveAttributes writes).
  static uint32_t width(const Setup& s) {
    if constexpr (W == kAnyWidth)
      return s.rules.quadricWidth;
    else
      return W;
  }
  static uint32_t size(const Setup& s) { return sparseQuadricSize(width(s)); }
  // Re-expresses q, in place, about a new origin.
  static void translate(const Setup& s, double* q, const Vec3& origin) {
    translateQuadricInPlace(q, width(s), origin);
  }
  static void reduce(const Setup& s, const double* q, GeometricQuadric* reduced) {
    reduceQuadric(q, width(s), s.rules.inCost.data(), reduced);
  }
  static bool solveAttributes(const Setup& s, const double* q, const Vec3& x, double* attributes) {
    return lodkit::detail::solveAttributes(q, width(s), x, attributes);
  }
  static double evaluate(const Setup& s, const double* q, const Vec3& x, const double* attributes) {
    return evaluateQuadric(q, width(s), s.rules.inCost.data(), x, attributes);
  }
  static double area(const Setup&, const double* q) { return quadricArea(q); }
  static void addGeometric(const Setup&, double* q, const GeometricQuadric& g) {
    addGeometricToQuadric(q, g);
  }
};

struct DenseMetric {
  static uint32_t width(const Setup& s) { return s.rules.m; }
  static uint32_t size(const Setup& s) { return s.quadricSize; }
  static void translate(const Setup& s, double* q, const Vec3& origin) {
    translateDenseQuadricInPlace(q, s.rules.m, origin);
  }
  static void reduce(const Setup& s, const double* q, GeometricQuadric* reduced) {
    reduceDenseQuadric(q, s.rules.m, reduced);
  }
  static bool solveAttributes(const Setup& s, const double* q, const Vec3& x, double* attributes) {
    return solveDenseAttributes(q, s.rules.m, x, attributes);
  }
  static double evaluate(const Setup& s, const double* q, const Vec3& x, const double* attributes) {
    return evaluateDenseQuadric(q, s.rules.m, x, attributes);
  }
  static double area(const Setup& s, const double* q) { return denseQuadricArea(q, s.rules.m); }
  static void addGeometric(const Setup& s, double* q, const GeometricQuadric& g) {
    addDenseGeometric(q, s.rules.m, g);
  }
};

// Calls f with the run's metric policy: DenseMetric{} or a SparseMetricOf<width>{}.
template <class F>
decltype(auto) withMetric(const Setup& setup, F&& f) {
  if (setup.dense) return f(DenseMetric{});
  switch (setup.rules.quadricWidth) {
    case 0:
      return f(SparseMetricOf<0>{});
    case 3:
      return f(SparseMetricOf<3>{});
    case 5:
      return f(SparseMetricOf<5>{});
    case 6:
      return f(SparseMetricOf<6>{});
    default:
      return f(SparseMetricOf<kAnyWidth>{});
  }
}

}  // namespace lodkit::detail
