#include "placement.h"

#include <algorithm>
#include <cmath>

namespace lodkit::detail {

double conditionRatio(const Mat3& a) {
  // Closed-form eigenvalues of a symmetric 3×3 matrix (Smith 1961): with q = tr(A)/3 and
  // B = (A − qI)/p, p² = tr((A − qI)²)/6, the eigenvalues are q + 2p·cos(φ + 2πk/3), φ = acos(det(B)/2)/3.
  const double offDiagonal = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  double smallest, largest;
  if (offDiagonal == 0.0) {
    smallest = std::min({a(0, 0), a(1, 1), a(2, 2)});
    largest = std::max({a(0, 0), a(1, 1), a(2, 2)});
  } else {
    const double q = a.trace() / 3.0;
    const double p2 = ((a(0, 0) - q) * (a(0, 0) - q) + (a(1, 1) - q) * (a(1, 1) - q) +
                       (a(2, 2) - q) * (a(2, 2) - q) + 2.0 * offDiagonal) /
                      6.0;
    const double p = std::sqrt(p2);
    const Mat3 b = (a - q * Mat3::Identity()) / p;
    const double r = std::clamp(b.determinant() / 2.0, -1.0, 1.0);
    const double phi = std::acos(r) / 3.0;
    largest = q + 2.0 * p * std::cos(phi);
    smallest = q + 2.0 * p * std::cos(phi + 2.0 * 3.14159265358979323846 / 3.0);
  }
  if (!(largest > 0.0) || !(smallest > 0.0)) return 0.0;
  return smallest / largest;
}

Vec3 placePosition(const GeometricQuadric& reduced, const VolumeConstraint& volume, PlacementPath* path) {
  const double gg = volume.gradient.squaredNorm();
  const bool constrain = volume.active && gg > 0.0;
  if (conditionRatio(reduced.A) >= kIllConditioned) {
    const Mat3 inverse = reduced.A.inverse();
    const Vec3 unconstrained = -(inverse * reduced.b);
    if (!constrain) {
      *path = PlacementPath::Optimal;
      return unconstrained;
    }
    // x = x0 − λ y with y = Â⁻¹g and λ chosen so that gᵀx + d = 0.
    const Vec3 y = inverse * volume.gradient;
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
