#include "sparse_quadric.h"

namespace lodkit::detail {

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

}  // namespace lodkit::detail
