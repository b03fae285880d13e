#include "placement.h"

#include <algorithm>
#include <cmath>

namespace lodkit::detail {

bool invertWellConditioned(const Mat3& a, SymmetricInverse* inverse) {
  // Â is symmetric (every quadric stores one triangle), so is its adjugate: six cofactors. Positive
  // semidefinite, so det ≤ 0 means singular.
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2), c01 = a(1, 2) * a(0, 2) - a(0, 1) * a(2, 2),
               c02 = a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2), c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2),
               c12 = a(0, 2) * a(0, 1) - a(0, 0) * a(1, 2), c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1);
  const double det = a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02;
  if (!(det > 0.0) || !std::isfinite(det)) return false;
  const double i00 = c00 / det, i01 = c01 / det, i02 = c02 / det, i11 = c11 / det, i12 = c12 / det,
               i22 = c22 / det;
  *inverse = {i00, i01, i02, i11, i12, i22};
  // ‖Â‖_F²·‖Â⁻¹‖_F² ≤ kMaxConditionNumber², without the square roots.
  const double normA = a(0, 0) * a(0, 0) + a(1, 1) * a(1, 1) + a(2, 2) * a(2, 2) +
                       2.0 * (a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2));
  const double normInverse = i00 * i00 + i11 * i11 + i22 * i22 + 2.0 * (i01 * i01 + i02 * i02 + i12 * i12);
  return normA * normInverse <= kMaxConditionNumber * kMaxConditionNumber;
}

Vec3 placePosition(const GeometricQuadric& reduced, const VolumeConstraint& volume,
                   const BorderConstraint& border, PlacementPath* path) {
  if (border.kind == BorderConstraint::Kind::Corner) {
    *path = PlacementPath::BorderCorner;
    return border.point;
  }
  if (border.kind == BorderConstraint::Kind::Line) {
    // Minimize (p + t d)ᵀÂ(p + t d) + 2b̂ᵀ(p + t d) over t: t = −dᵀ(Âp + b̂) / dᵀÂd.
    *path = PlacementPath::BorderLine;
    const Vec3& p = border.point;
    const Vec3& d = border.direction;
    const double curvature = d.dot(reduced.A * d);
    if (curvature > reduced.A.trace() / kMaxConditionNumber)
      return p - d * (d.dot(reduced.A * p + reduced.b) / curvature);
    return p - d * d.dot(p);
  }
  const double gg = volume.gradient.squaredNorm();
  const bool constrain = volume.active && gg > 0.0;
  SymmetricInverse inverse;
  if (invertWellConditioned(reduced.A, &inverse)) {
    const Vec3 unconstrained = -inverse.times(reduced.b);
    if (!constrain) {
      *path = PlacementPath::Optimal;
      return unconstrained;
    }
    // x = x0 − λ y with y = Â⁻¹g and λ chosen so that gᵀx + d = 0.
    const Vec3 y = inverse.times(volume.gradient);
    const double gy = volume.gradient.dot(y);
    if (gy > 0.0) {
      const double lambda = (volume.gradient.dot(unconstrained) + volume.offset) / gy;
      *path = PlacementPath::VolumeConstrained;
      return unconstrained - lambda * y;
    }
  }
  *path = PlacementPath::Midpoint;
  if (!constrain) return Vec3::Zero();
  return -volume.gradient * (volume.offset / gg);
}

}  // namespace lodkit::detail
