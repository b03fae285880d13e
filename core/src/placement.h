// Placing the unified vertex of a collapse: the explicit fallback chain of Hoppe 1999, section 6.2.
//
//   1. optimal          solve Â x = −b̂ (equation 2 after eliminating the attributes);
//   2. volume           with preserveVolume, minimize subject to g_VOLᵀx + d_VOL = 0 with one Lagrange
//                       multiplier: [Â g; gᵀ 0][x; λ] = [−b̂; −d], solved through the Schur complement;
//   3. midpoint         when Â is ill-conditioned (planar or cylindrical neighbourhoods: "we set
//                       p = (p1 + p2)/2"), projected onto the volume plane when volume is preserved, so the
//                       constraint still holds (the projection is our addition: the paper leaves it open).
// All coordinates are local to the collapse: the origin is the edge midpoint.
#pragma once

#include <cstdint>

#include "linear_algebra.h"

namespace lodkit::detail {

enum class PlacementPath : uint8_t { Optimal, VolumeConstrained, Midpoint, BorderLine, BorderCorner };

struct VolumeConstraint {
  bool active = false;
  Vec3 gradient = Vec3::Zero();  // g_VOL: Σ over the faces around the edge of (area/3)·n
  double offset = 0.0;           // d_VOL in local coordinates
};

// Â counts as ill-conditioned when its condition number exceeds this. A curved neighbourhood of edge
// length h on a surface of radius R has λmin/λmax ≈ (h/R)²: 1e8 keeps optimal placement down to
// h/R ≈ 1e-4, while floating-point noise on a plane (ratio ≈ 1e-14) falls back. Measured as the
// Frobenius condition number ‖Â‖·‖Â⁻¹‖, which bounds the spectral one within a factor of 3 for 3×3
// and comes for free with the inverse the solve needs anyway.
constexpr double kMaxConditionNumber = 1e8;

// A straight open border's restriction of the position (ours, not the paper's): on the border's line
// (x = point + t·direction), or at a corner where a straight border ends (x = point). Local coordinates.
struct BorderConstraint {
  enum class Kind : uint8_t { None, Line, Corner };
  Kind kind = Kind::None;
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::Zero();  // unit, for Line
};

// The chosen position (local coordinates) and which step of the chain produced it. A border constraint
// replaces the chain: the corner itself, or the quadric's minimum along the line (1-D, so the volume
// constraint, a second condition, is given up there), or — when the quadric is flat along the line —
// the point of the line nearest the edge midpoint.
Vec3 placePosition(const GeometricQuadric& reduced, const VolumeConstraint& volume,
                   const BorderConstraint& border, PlacementPath* path);

// The inverse of a symmetric 3×3 matrix, its upper triangle by rows.
struct SymmetricInverse {
  double xx, xy, xz, yy, yz, zz;
  // The product with v, each row summed as a0 + (a1 + a2).
  Vec3 times(const Vec3& v) const {
    return {xx * v.x() + (xy * v.y() + xz * v.z()), xy * v.x() + (yy * v.y() + yz * v.z()),
            xz * v.x() + (yz * v.y() + zz * v.z())};
  }
};

// Inverts a symmetric 3×3 matrix (only its upper triangle is read) when it is well-conditioned (Frobenius
// condition number at most kMaxConditionNumber, determinant > 0); returns false otherwise.
bool invertWellConditioned(const Mat3& a, SymmetricInverse* inverse);

}  // namespace lodkit::detail
