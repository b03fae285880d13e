// The dense attribute quadric of Garland & Heckbert 1998, kept for the paper's comparisons (Tables 2, 3).
//
// A face spans an affine 2-plane in R^(3+m) through its corners q_i = (p_i, s_i). With an orthonormal
// basis e1, e2 of that plane (Gram–Schmidt on q2 − q1, q3 − q1), the squared distance of v to it is
//   Q(v) = vᵀ(I − e1e1ᵀ − e2e2ᵀ)v + 2((q1·e1)e1 + (q1·e2)e2 − q1)ᵀv + q1·q1 − (q1·e1)² − (q1·e2)²,
// a dense (3+m)×(3+m) matrix: (4+m)(5+m)/2 numbers (paper, section 3 and Table 1). Weighted by area(f).
//
// Layout: packed upper triangle of A row by row (D(D+1)/2, D = 3+m), then b (D), c, total area.
#pragma once

#include <cstdint>

#include "linear_algebra.h"

namespace lodkit::detail {

constexpr uint32_t kMaxDenseAttributes = 16;

inline uint32_t denseQuadricSize(uint32_t m) {
  const uint32_t d = 3 + m;
  return d * (d + 1) / 2 + d + 2;
}

// Adds area·Q_f to q for the face with corners (p_i − origin, s_i) in R^(3+m) (attributes pre-scaled).
void addDenseFaceQuadric(double* q, uint32_t m, const Vec3& p1, const Vec3& p2, const Vec3& p3, const double* s1,
                         const double* s2, const double* s3, const Vec3& origin);

// Adds a purely geometric quadric (an edge quadric) to the position block.
void addDenseGeometric(double* q, uint32_t m, const GeometricQuadric& g);

void addDenseQuadric(double* q, const double* other, uint32_t m);

// Re-expresses q, in place, about a new origin in the position coordinates (attributes unchanged).
void translateDenseQuadricInPlace(double* q, uint32_t m, const Vec3& origin);

// Eliminates the attribute block S: adds P − R S⁻¹Rᵀ, b_p − R S⁻¹ b_s, c − b_sᵀS⁻¹b_s to `reduced`.
void reduceDenseQuadric(const double* q, uint32_t m, GeometricQuadric* reduced);

// The optimal attributes at position x: s = −S⁻¹(Rᵀx + b_s).
bool solveDenseAttributes(const double* q, uint32_t m, const Vec3& x, double* s);

double evaluateDenseQuadric(const double* q, uint32_t m, const Vec3& x, const double* s);

double denseQuadricArea(const double* q, uint32_t m);

}  // namespace lodkit::detail
