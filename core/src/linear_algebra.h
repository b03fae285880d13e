// Small fixed-size linear algebra for the collapse engine, on top of Eigen.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace lodkit::detail {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// A purely geometric quadric xᵀA x + 2bᵀx + c (the GH97 form, 10 numbers), and the target of attribute
// elimination: every metric reduces a candidate collapse to one of these before placing the position.
struct GeometricQuadric {
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  double c = 0.0;

  void add(const GeometricQuadric& o) {
    A += o.A;
    b += o.b;
    c += o.c;
  }
  double evaluate(const Vec3& x) const { return x.dot(A * x) + 2.0 * b.dot(x) + c; }
};

// weight · (mᵀx + d)²: the quadric of one plane with unit normal m.
inline GeometricQuadric planeQuadric(const Vec3& normal, double offset, double weight) {
  GeometricQuadric q;
  q.A = weight * normal * normal.transpose();
  q.b = weight * offset * normal;
  q.c = weight * offset * offset;
  return q;
}

}  // namespace lodkit::detail
