// The sparse attribute quadric of Hoppe 1999, section 4 — 11 + 4m numbers (paper, Table 1).
//
// For a face with unit normal n and, per attribute j, the linear field s_j(p) = g_jᵀp + d_j with nᵀg_j = 0
// (the 4×4 system of section 4: the field interpolates the three corners and is constant along n), the
// face quadric measures squared distance to the face plane plus squared attribute deviation at the
// projection of p onto that plane:
//
//   Q_f(p, s) = (nᵀp + d)² + Σ_j (g_jᵀp + d_j − s_j)²
//             = pᵀA p + 2bᵀp + c + α sᵀs − 2 sᵀ(Bᵀp + e)
//   with  A = nnᵀ + Σ g_j g_jᵀ,  b = d n + Σ d_j g_j,  c = d² + Σ d_j²,
//         α = 1 (the identity block), B = [g_1 … g_m] (3×m), e = (d_1 … d_m).
//
// Summed over faces with weight area(f) (equations 1 and 3), A is 6 numbers, b 3, c 1, α 1, B 3m, e m:
// 11 + 4m. Attributes are pre-scaled by their weight α_j (the paper's "simpler approach").
//
// Layout of one quadric in a flat double array:
//   [0..5] A (xx xy xz yy yz zz) · [6..8] b · [9] c · [10] α · [11 .. 11+3m) B by attribute · [11+3m ..
//   11+4m) e
//
// Attributes outside the cost (GH97 mode, or weight 0) still get B and e — they are placed by the same
// projection s_j = (B_jᵀp + e_j)/α — but contribute nothing to A, b, c or the reduction.
#pragma once

#include <algorithm>
#include <cstdint>

#include "linear_algebra.h"

namespace lodkit::detail {

inline uint32_t sparseQuadricSize(uint32_t m) {
  return 11 + 4 * m;
}

// The summed face area of a quadric (its α block, before scaling): the weight of equation 3.
inline double quadricArea(const double* q) {
  return q[10];
}

// The geometry and attribute gradients of one face, which is all its quadric needs besides the values at
// its reference corner: section 6.1's "cached area·Q_f" in factored form (4 + 3m doubles). The engine
// expands it once per face change into the face's cached quadric (mesh_quadrics.cpp).
struct FaceFrameView {
  const double* data;  // [0] area, [1..3] unit normal, [4 .. 4+3m) gradient g_j of each scaled attribute
  uint32_t m;
  double area() const { return data[0]; }
  Vec3 normal() const { return {data[1], data[2], data[3]}; }
  Vec3 gradient(uint32_t j) const { return {data[4 + 3 * j], data[5 + 3 * j], data[6 + 3 * j]}; }
};
inline uint32_t faceFrameSize(uint32_t m) {
  return 4 + 3 * m;
}

// Fills a face frame from the positions and scaled attributes of the face's three corners. The gradient
// solves the section-4 4×4 system in closed form: with e1 = p2 − p1, e2 = p3 − p1 and the dual basis
// u1 = (e2 × n)/(e1·(e2 × n)), u2 = (n × e1)/(e1·(e2 × n)), the field g = Δs_2 u1 + Δs_3 u2 satisfies
// g·e1 = Δs_2, g·e2 = Δs_3 and g·n = 0.
// Writes faceFrameSize(m) doubles to `frame`. (The frames were floats while every face's was cached; as a
// temporary a float buys nothing, and GCC 12 -O3 forwarded the unrounded doubles past the float stores in
// some inlining contexts, so the same source gave different bits in different builds.)
inline void computeFaceFrame(const Vec3& p1, const Vec3& p2, const Vec3& p3, const double* s1, const double* s2,
                             const double* s3, uint32_t m, double* frame);

// area·Q_f in local coordinates x = p − origin, in two steps so the planes' offsets can be kept with the
// frame: faceOffsets writes the plane's value at `origin`, d = nᵀ(origin − reference), to offsets[0] and
// each field's, d_j = s_j(reference) + g_jᵀ(origin − reference), to offsets[1 + j] — `reference` being a
// corner of the face (position and scaled attributes) on its planes; addFaceQuadricAt adds area·Q_f,
// from the frame and those offsets, to quadric q.
inline uint32_t faceOffsetCount(uint32_t m) {
  return 1 + m;
}
void faceOffsets(uint32_t m, const FaceFrameView& frame, const Vec3& reference,
                 const double* referenceAttributes, const Vec3& origin, double* offsets);
void addFaceQuadricAt(double* q, uint32_t m, const FaceFrameView& frame, const double* offsets,
                      const uint8_t* inCost);

// Writes `q` re-expressed about a new origin: p = origin + x. Used to bring stored quadrics into the local
// frame of a collapse, where the numbers are small. The in-place form overwrites q.
void translateQuadric(const double* q, uint32_t m, const Vec3& origin, double* out);
void translateQuadricInPlace(double* q, uint32_t m, const Vec3& origin);

// Eliminates the attributes analytically (their block is α·I): adds to the 3×3 system the quadric
// minimized over s, i.e. A − BBᵀ/α, b − Be/α, c − eᵀe/α (over the attributes in the cost).
void reduceQuadric(const double* q, uint32_t m, const uint8_t* inCost, GeometricQuadric* reduced);

// The optimal (scaled) attributes at position x: s_j = (B_jᵀx + e_j)/α. Returns false when α is 0.
bool solveAttributes(const double* q, uint32_t m, const Vec3& x, double* s);

// Q(x, s) with the attributes outside the cost ignored.
double evaluateQuadric(const double* q, uint32_t m, const uint8_t* inCost, const Vec3& x, const double* s);

}  // namespace lodkit::detail

namespace lodkit::detail {
// Adds a purely geometric quadric (an edge quadric, section 5) to q's position part.
void addGeometricToQuadric(double* q, const GeometricQuadric& g);
}  // namespace lodkit::detail

// Implementation: the kernels of the hot loop, inline so they unroll into their callers.
namespace lodkit::detail {
namespace sparse {

// The layout above, named (nothing outside this header indexes into a quadric).
constexpr int kXX = 0, kXY = 1, kXZ = 2, kYY = 3, kYZ = 4, kZZ = 5, kB = 6, kC = 9, kAlpha = 10;

inline void addOuter(double* a, const Vec3& u, const Vec3& v, double w) {
  a[kXX] += w * u.x() * v.x();
  a[kXY] += w * u.x() * v.y();
  a[kXZ] += w * u.x() * v.z();
  a[kYY] += w * u.y() * v.y();
  a[kYZ] += w * u.y() * v.z();
  a[kZZ] += w * u.z() * v.z();
}

inline Vec3 gradientOf(const double* q, uint32_t j) {
  return {q[11 + 3 * j], q[12 + 3 * j], q[13 + 3 * j]};
}

inline Vec3 times(const double* q, const Vec3& x) {
  return {q[kXX] * x.x() + q[kXY] * x.y() + q[kXZ] * x.z(), q[kXY] * x.x() + q[kYY] * x.y() + q[kYZ] * x.z(),
          q[kXZ] * x.x() + q[kYZ] * x.y() + q[kZZ] * x.z()};
}

}  // namespace sparse

inline void computeFaceFrame(const Vec3& p1, const Vec3& p2, const Vec3& p3, const double* s1, const double* s2,
                             const double* s3, uint32_t m, double* frame) {
  const Vec3 e1 = p2 - p1, e2 = p3 - p1;
  const Vec3 cross = e1.cross(e2);
  const double twiceArea = cross.norm();
  frame[0] = 0.5 * twiceArea;
  const Vec3 n = twiceArea > 0.0 ? Vec3(cross / twiceArea) : Vec3::Zero();
  for (int k = 0; k < 3; ++k) frame[1 + k] = n[k];
  // e1·(e2 × n) = (e1 × e2)·n = |e1 × e2|.
  const Vec3 u1 = twiceArea > 0.0 ? Vec3(e2.cross(n) / twiceArea) : Vec3::Zero();
  const Vec3 u2 = twiceArea > 0.0 ? Vec3(n.cross(e1) / twiceArea) : Vec3::Zero();
  for (uint32_t j = 0; j < m; ++j) {
    const Vec3 g = (s2[j] - s1[j]) * u1 + (s3[j] - s1[j]) * u2;
    for (int k = 0; k < 3; ++k) frame[4 + 3 * j + k] = g[k];
  }
}

inline void faceOffsets(uint32_t m, const FaceFrameView& frame, const Vec3& reference,
                        const double* referenceAttributes, const Vec3& origin, double* offsets) {
  const Vec3 offset = origin - reference;  // the planes pass through the reference corner
  offsets[0] = frame.normal().dot(offset);
  for (uint32_t j = 0; j < m; ++j) offsets[1 + j] = referenceAttributes[j] + frame.gradient(j).dot(offset);
}

inline void addFaceQuadricAt(double* q, uint32_t m, const FaceFrameView& frame, const double* offsets,
                             const uint8_t* inCost) {
  const double area = frame.area();
  const Vec3 n = frame.normal();
  const double d = offsets[0];
  sparse::addOuter(q, n, n, area);
  for (int k = 0; k < 3; ++k) q[sparse::kB + k] += area * d * n[k];
  q[sparse::kC] += area * d * d;
  q[sparse::kAlpha] += area;
  double* B = q + 11;
  double* e = q + 11 + 3 * m;
  for (uint32_t j = 0; j < m; ++j) {
    const Vec3 g = frame.gradient(j);
    const double dj = offsets[1 + j];
    for (int k = 0; k < 3; ++k) B[3 * j + k] += area * g[k];
    e[j] += area * dj;
    if (!inCost[j]) continue;
    sparse::addOuter(q, g, g, area);
    for (int k = 0; k < 3; ++k) q[sparse::kB + k] += area * dj * g[k];
    q[sparse::kC] += area * dj * dj;
  }
}

inline void translateQuadricInPlace(double* q, uint32_t m, const Vec3& origin) {
  // p = origin + x:  pᵀAp + 2bᵀp + c = xᵀAx + 2(A·origin + b)ᵀx + (originᵀA·origin + 2bᵀorigin + c).
  const Vec3 Ao = sparse::times(q, origin);
  const Vec3 b(q[sparse::kB], q[sparse::kB + 1], q[sparse::kB + 2]);
  q[sparse::kC] = origin.dot(Ao) + 2.0 * b.dot(origin) + q[sparse::kC];
  for (int k = 0; k < 3; ++k) q[sparse::kB + k] = Ao[k] + b[k];
  // s_j field: B_jᵀp + e_j = B_jᵀx + (B_jᵀorigin + e_j).
  for (uint32_t j = 0; j < m; ++j)
    q[11 + 3 * m + j] = sparse::gradientOf(q, j).dot(origin) + q[11 + 3 * m + j];
}

inline void translateQuadric(const double* q, uint32_t m, const Vec3& origin, double* out) {
  std::copy_n(q, sparseQuadricSize(m), out);
  translateQuadricInPlace(out, m, origin);
}

inline void reduceQuadric(const double* q, uint32_t m, const uint8_t* inCost, GeometricQuadric* reduced) {
  reduced->A(0, 0) += q[sparse::kXX];
  reduced->A(0, 1) += q[sparse::kXY];
  reduced->A(0, 2) += q[sparse::kXZ];
  reduced->A(1, 1) += q[sparse::kYY];
  reduced->A(1, 2) += q[sparse::kYZ];
  reduced->A(2, 2) += q[sparse::kZZ];
  for (int k = 0; k < 3; ++k) reduced->b[k] += q[sparse::kB + k];
  reduced->c += q[sparse::kC];
  const double alpha = q[sparse::kAlpha];
  if (alpha > 0.0) {
    // Minimizing α s_j² − 2 s_j (B_jᵀx + e_j) over s_j leaves −(B_jᵀx + e_j)²/α.
    for (uint32_t j = 0; j < m; ++j) {
      if (!inCost[j]) continue;
      const Vec3 g = sparse::gradientOf(q, j);
      const double e = q[11 + 3 * m + j];
      reduced->A(0, 0) -= g.x() * g.x() / alpha;
      reduced->A(0, 1) -= g.x() * g.y() / alpha;
      reduced->A(0, 2) -= g.x() * g.z() / alpha;
      reduced->A(1, 1) -= g.y() * g.y() / alpha;
      reduced->A(1, 2) -= g.y() * g.z() / alpha;
      reduced->A(2, 2) -= g.z() * g.z() / alpha;
      reduced->b -= g * (e / alpha);
      reduced->c -= e * e / alpha;
    }
  }
  reduced->A(1, 0) = reduced->A(0, 1);
  reduced->A(2, 0) = reduced->A(0, 2);
  reduced->A(2, 1) = reduced->A(1, 2);
}

inline bool solveAttributes(const double* q, uint32_t m, const Vec3& x, double* s) {
  const double alpha = q[sparse::kAlpha];
  if (!(alpha > 0.0)) return false;
  for (uint32_t j = 0; j < m; ++j) s[j] = (sparse::gradientOf(q, j).dot(x) + q[11 + 3 * m + j]) / alpha;
  return true;
}

inline double evaluateQuadric(const double* q, uint32_t m, const uint8_t* inCost, const Vec3& x,
                              const double* s) {
  const Vec3 b(q[sparse::kB], q[sparse::kB + 1], q[sparse::kB + 2]);
  double value = x.dot(sparse::times(q, x)) + 2.0 * b.dot(x) + q[sparse::kC];
  const double alpha = q[sparse::kAlpha];
  for (uint32_t j = 0; j < m; ++j) {
    if (!inCost[j]) continue;
    value += alpha * s[j] * s[j] - 2.0 * s[j] * (sparse::gradientOf(q, j).dot(x) + q[11 + 3 * m + j]);
  }
  return value;
}

inline void addGeometricToQuadric(double* q, const GeometricQuadric& g) {
  q[0] += g.A(0, 0);
  q[1] += g.A(0, 1);
  q[2] += g.A(0, 2);
  q[3] += g.A(1, 1);
  q[4] += g.A(1, 2);
  q[5] += g.A(2, 2);
  for (int k = 0; k < 3; ++k) q[6 + k] += g.b[k];
  q[9] += g.c;
}

}  // namespace lodkit::detail
