// The metric as a compile-time policy (STYLE 18): the collapse engine's hot functions are templates on
// one of these, instantiated once per quadric form, so no `dense` branch sits inside them.
//
//   SparseMetric — Hoppe 1999's sparse quadric (sparse_quadric.h), 11 + 4w numbers; also GH97, where the
//                  attributes stay out of the cost (rules.inCost) and follow by projection.
//   DenseMetric  — Garland–Heckbert 1998's dense (3+m)-dimensional quadric (dense_quadric.h).
//
// Each offers the same operations on a flat quadric of setup.quadricSize doubles.
#pragma once

#include "collapse_engine.h"
#include "dense_quadric.h"
#include "sparse_quadric.h"

namespace lodkit::detail {

struct SparseMetric {
  // Attribute floats a quadric carries (and solveAttributes writes).
  static uint32_t width(const Setup& s) { return s.rules.quadricWidth; }
  // Re-expresses q, in place, about a new origin.
  static void translate(const Setup& s, double* q, const Vec3& origin) {
    translateQuadricInPlace(q, s.rules.quadricWidth, origin);
  }
  static void reduce(const Setup& s, const double* q, GeometricQuadric* reduced) {
    reduceQuadric(q, s.rules.quadricWidth, s.rules.inCost.data(), reduced);
  }
  static bool solveAttributes(const Setup& s, const double* q, const Vec3& x, double* attributes) {
    return lodkit::detail::solveAttributes(q, s.rules.quadricWidth, x, attributes);
  }
  static double evaluate(const Setup& s, const double* q, const Vec3& x, const double* attributes) {
    return evaluateQuadric(q, s.rules.quadricWidth, s.rules.inCost.data(), x, attributes);
  }
  static double area(const Setup&, const double* q) { return quadricArea(q); }
  static void addGeometric(const Setup&, double* q, const GeometricQuadric& g) {
    addGeometricToQuadric(q, g);
  }
};

struct DenseMetric {
  static uint32_t width(const Setup& s) { return s.rules.m; }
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

// Calls f(SparseMetric{}) or f(DenseMetric{}) as the run's metric is.
template <class F>
decltype(auto) withMetric(const Setup& setup, F&& f) {
  return setup.dense ? f(DenseMetric{}) : f(SparseMetric{});
}

}  // namespace lodkit::detail
