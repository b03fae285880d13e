#include "sparse_quadric.h"

namespace lodkit::detail {
namespace {

// Indices into the packed symmetric 3×3 block.
constexpr int kXX = 0, kXY = 1, kXZ = 2, kYY = 3, kYZ = 4, kZZ = 5, kB = 6, kC = 9, kAlpha = 10;

inline void addOuter(double* a, const Vec3& u, const Vec3& v, double w) {
  a[kXX] += w * u.x() * v.x();
  a[kXY] += w * u.x() * v.y();
  a[kXZ] += w * u.x() * v.z();
  a[kYY] += w * u.y() * v.y();
  a[kYZ] += w * u.y() * v.z();
  a[kZZ] += w * u.z() * v.z();
}

inline Vec3 gradientOf(const double* q, uint32_t j) { return {q[11 + 3 * j], q[12 + 3 * j], q[13 + 3 * j]}; }

inline Vec3 times(const double* q, const Vec3& x) {
  return {q[kXX] * x.x() + q[kXY] * x.y() + q[kXZ] * x.z(), q[kXY] * x.x() + q[kYY] * x.y() + q[kYZ] * x.z(),
          q[kXZ] * x.x() + q[kYZ] * x.y() + q[kZZ] * x.z()};
}

}  // namespace

void computeFaceFrame(const Vec3& p1, const Vec3& p2, const Vec3& p3, const double* s1, const double* s2,
                      const double* s3, uint32_t m, float* frame) {
  const Vec3 e1 = p2 - p1, e2 = p3 - p1;
  const Vec3 cross = e1.cross(e2);
  const double twiceArea = cross.norm();
  frame[0] = float(0.5 * twiceArea);
  const Vec3 n = twiceArea > 0.0 ? Vec3(cross / twiceArea) : Vec3::Zero();
  for (int k = 0; k < 3; ++k) frame[1 + k] = float(n[k]);
  // e1·(e2 × n) = (e1 × e2)·n = |e1 × e2|.
  const Vec3 u1 = twiceArea > 0.0 ? Vec3(e2.cross(n) / twiceArea) : Vec3::Zero();
  const Vec3 u2 = twiceArea > 0.0 ? Vec3(n.cross(e1) / twiceArea) : Vec3::Zero();
  for (uint32_t j = 0; j < m; ++j) {
    const Vec3 g = (s2[j] - s1[j]) * u1 + (s3[j] - s1[j]) * u2;
    for (int k = 0; k < 3; ++k) frame[4 + 3 * j + k] = float(g[k]);
  }
}

void addFaceQuadric(double* q, uint32_t m, const FaceFrameView& frame, const Vec3& reference,
                    const double* referenceAttributes, const Vec3& origin, const uint8_t* inCost) {
  const double area = frame.area();
  const Vec3 n = frame.normal();
  const Vec3 offset = origin - reference;  // the planes pass through the reference corner
  const double d = n.dot(offset);
  addOuter(q, n, n, area);
  for (int k = 0; k < 3; ++k) q[kB + k] += area * d * n[k];
  q[kC] += area * d * d;
  q[kAlpha] += area;
  double* B = q + 11;
  double* e = q + 11 + 3 * m;
  for (uint32_t j = 0; j < m; ++j) {
    const Vec3 g = frame.gradient(j);
    const double dj = referenceAttributes[j] + g.dot(offset);
    for (int k = 0; k < 3; ++k) B[3 * j + k] += area * g[k];
    e[j] += area * dj;
    if (!inCost[j]) continue;
    addOuter(q, g, g, area);
    for (int k = 0; k < 3; ++k) q[kB + k] += area * dj * g[k];
    q[kC] += area * dj * dj;
  }
}

void translateQuadric(const double* q, uint32_t m, const Vec3& origin, double* out) {
  const uint32_t size = sparseQuadricSize(m);
  for (uint32_t i = 0; i < size; ++i) out[i] = q[i];
  // p = origin + x:  pᵀAp + 2bᵀp + c = xᵀAx + 2(A·origin + b)ᵀx + (originᵀA·origin + 2bᵀorigin + c).
  const Vec3 Ao = times(q, origin);
  const Vec3 b(q[kB], q[kB + 1], q[kB + 2]);
  for (int k = 0; k < 3; ++k) out[kB + k] = Ao[k] + b[k];
  out[kC] = origin.dot(Ao) + 2.0 * b.dot(origin) + q[kC];
  // s_j field: B_jᵀp + e_j = B_jᵀx + (B_jᵀorigin + e_j).
  for (uint32_t j = 0; j < m; ++j) out[11 + 3 * m + j] = gradientOf(q, j).dot(origin) + q[11 + 3 * m + j];
}

void reduceQuadric(const double* q, uint32_t m, const uint8_t* inCost, GeometricQuadric* reduced) {
  reduced->A(0, 0) += q[kXX];
  reduced->A(0, 1) += q[kXY];
  reduced->A(0, 2) += q[kXZ];
  reduced->A(1, 1) += q[kYY];
  reduced->A(1, 2) += q[kYZ];
  reduced->A(2, 2) += q[kZZ];
  for (int k = 0; k < 3; ++k) reduced->b[k] += q[kB + k];
  reduced->c += q[kC];
  const double alpha = q[kAlpha];
  if (alpha > 0.0) {
    // Minimizing α s_j² − 2 s_j (B_jᵀx + e_j) over s_j leaves −(B_jᵀx + e_j)²/α.
    for (uint32_t j = 0; j < m; ++j) {
      if (!inCost[j]) continue;
      const Vec3 g = gradientOf(q, j);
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

bool solveAttributes(const double* q, uint32_t m, const Vec3& x, double* s) {
  const double alpha = q[kAlpha];
  if (!(alpha > 0.0)) return false;
  for (uint32_t j = 0; j < m; ++j) s[j] = (gradientOf(q, j).dot(x) + q[11 + 3 * m + j]) / alpha;
  return true;
}

double evaluateQuadric(const double* q, uint32_t m, const uint8_t* inCost, const Vec3& x, const double* s) {
  const Vec3 b(q[kB], q[kB + 1], q[kB + 2]);
  double value = x.dot(times(q, x)) + 2.0 * b.dot(x) + q[kC];
  const double alpha = q[kAlpha];
  for (uint32_t j = 0; j < m; ++j) {
    if (!inCost[j]) continue;
    value += alpha * s[j] * s[j] - 2.0 * s[j] * (gradientOf(q, j).dot(x) + q[11 + 3 * m + j]);
  }
  return value;
}

}  // namespace lodkit::detail

namespace lodkit::detail {
void addGeometricToQuadric(double* q, const GeometricQuadric& g) {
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
