#include "dense_quadric.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace lodkit::detail {
namespace {

constexpr int kMaxD = 3 + int(kMaxDenseAttributes);
using VecD = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxD, 1>;
using MatD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxD, kMaxD>;
using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, int(kMaxDenseAttributes),
                           int(kMaxDenseAttributes)>;

inline uint32_t packedIndex(uint32_t d, uint32_t row, uint32_t col) {  // row <= col
  return row * d - row * (row - 1) / 2 + (col - row);
}

inline double entry(const double* q, uint32_t d, uint32_t r, uint32_t c) {
  return r <= c ? q[packedIndex(d, r, c)] : q[packedIndex(d, c, r)];
}

MatD unpackA(const double* q, uint32_t d) {
  MatD a(d, d);
  for (uint32_t r = 0; r < d; ++r)
    for (uint32_t c = 0; c < d; ++c) a(r, c) = entry(q, d, r, c);
  return a;
}

inline double* bOf(double* q, uint32_t d) {
  return q + d * (d + 1) / 2;
}
inline const double* bOf(const double* q, uint32_t d) {
  return q + d * (d + 1) / 2;
}

// The attribute block S with a relative floor on its diagonal: S is positive semidefinite and singular
// only for a face with collinear positions (dropped at build time), so the floor only guards roundoff.
Eigen::LDLT<MatS> factorS(const MatD& a, uint32_t m) {
  MatS s = a.bottomRightCorner(m, m);
  const double floor = 1e-12 * (s.trace() / double(m) + 1e-300);
  for (uint32_t j = 0; j < m; ++j) s(j, j) += floor;
  return Eigen::LDLT<MatS>(s);
}

}  // namespace

void addDenseFaceQuadric(double* q, uint32_t m, const Vec3& p1, const Vec3& p2, const Vec3& p3,
                         const double* s1, const double* s2, const double* s3, const Vec3& origin) {
  const uint32_t d = 3 + m;
  VecD q1(d), q2(d), q3(d);
  for (int k = 0; k < 3; ++k) {
    q1[k] = p1[k] - origin[k];
    q2[k] = p2[k] - origin[k];
    q3[k] = p3[k] - origin[k];
  }
  for (uint32_t j = 0; j < m; ++j) {
    q1[3 + j] = s1[j];
    q2[3 + j] = s2[j];
    q3[3 + j] = s3[j];
  }
  const double area = 0.5 * (p2 - p1).cross(p3 - p1).norm();
  VecD e1 = q2 - q1;
  const double n1 = e1.norm();
  if (!(n1 > 0.0)) return;
  e1 /= n1;
  VecD e2 = q3 - q1;
  e2 -= e1.dot(e2) * e1;
  const double n2 = e2.norm();
  if (!(n2 > 0.0)) return;
  e2 /= n2;
  const double a1 = q1.dot(e1), a2 = q1.dot(e2);
  for (uint32_t r = 0; r < d; ++r)
    for (uint32_t c = r; c < d; ++c)
      q[packedIndex(d, r, c)] += area * ((r == c ? 1.0 : 0.0) - e1[r] * e1[c] - e2[r] * e2[c]);
  double* b = bOf(q, d);
  for (uint32_t r = 0; r < d; ++r) b[r] += area * (a1 * e1[r] + a2 * e2[r] - q1[r]);
  b[d] += area * (q1.squaredNorm() - a1 * a1 - a2 * a2);
  b[d + 1] += area;
}

void addDenseGeometric(double* q, uint32_t m, const GeometricQuadric& g) {
  const uint32_t d = 3 + m;
  for (uint32_t r = 0; r < 3; ++r)
    for (uint32_t c = r; c < 3; ++c) q[packedIndex(d, r, c)] += g.A(r, c);
  double* b = bOf(q, d);
  for (int k = 0; k < 3; ++k) b[k] += g.b[k];
  b[d] += g.c;
}

void addDenseQuadric(double* q, const double* other, uint32_t m) {
  const uint32_t size = denseQuadricSize(m);
  for (uint32_t i = 0; i < size; ++i) q[i] += other[i];
}

void translateDenseQuadricInPlace(double* q, uint32_t m, const Vec3& origin) {
  const uint32_t d = 3 + m;
  double* b = bOf(q, d);
  // v = o' + x with o' = (origin, 0): b' = A o' + b, c' = o'ᵀA o' + 2 bᵀo' + c (c from the old b first).
  double ao[kMaxD];
  double quadratic = 0.0;
  for (uint32_t r = 0; r < d; ++r) {
    ao[r] = 0.0;
    for (int k = 0; k < 3; ++k) ao[r] += entry(q, d, r, k) * origin[k];
    if (r < 3) quadratic += origin[r] * ao[r];
  }
  b[d] = quadratic + 2.0 * (b[0] * origin[0] + b[1] * origin[1] + b[2] * origin[2]) + b[d];
  for (uint32_t r = 0; r < d; ++r) b[r] = ao[r] + b[r];
}

void reduceDenseQuadric(const double* q, uint32_t m, GeometricQuadric* reduced) {
  const uint32_t d = 3 + m;
  const MatD a = unpackA(q, d);
  const double* b = bOf(q, d);
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, int(kMaxDenseAttributes)> r = a.topRightCorner(3, m);
  VecD bs(m);
  for (uint32_t j = 0; j < m; ++j) bs[j] = b[3 + j];
  const Eigen::LDLT<MatS> s = factorS(a, m);
  const MatS sInvRt = s.solve(MatS(r.transpose()));
  const VecD sInvBs = s.solve(bs);
  reduced->A += a.topLeftCorner(3, 3) - r * sInvRt;
  reduced->b += Vec3(b[0], b[1], b[2]) - r * sInvBs;
  reduced->c += b[d] - bs.dot(sInvBs);
}

bool solveDenseAttributes(const double* q, uint32_t m, const Vec3& x, double* s) {
  const uint32_t d = 3 + m;
  const MatD a = unpackA(q, d);
  const double* b = bOf(q, d);
  VecD rhs(m);
  for (uint32_t j = 0; j < m; ++j) rhs[j] = -(a.block(0, 3 + j, 3, 1).col(0).dot(x) + b[3 + j]);
  const VecD solution = factorS(a, m).solve(rhs);
  for (uint32_t j = 0; j < m; ++j) {
    if (!std::isfinite(solution[j])) return false;
    s[j] = solution[j];
  }
  return true;
}

double evaluateDenseQuadric(const double* q, uint32_t m, const Vec3& x, const double* s) {
  const uint32_t d = 3 + m;
  VecD v(d);
  for (int k = 0; k < 3; ++k) v[k] = x[k];
  for (uint32_t j = 0; j < m; ++j) v[3 + j] = s[j];
  const double* b = bOf(q, d);
  double value = b[d];
  for (uint32_t r = 0; r < d; ++r) {
    value += 2.0 * b[r] * v[r];
    for (uint32_t c = 0; c < d; ++c) value += v[r] * entry(q, d, r, c) * v[c];
  }
  return value;
}

double denseQuadricArea(const double* q, uint32_t m) {
  const uint32_t d = 3 + m;
  return bOf(q, d)[d + 1];
}

}  // namespace lodkit::detail
