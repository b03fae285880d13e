// The quadrics against their definitions (Hoppe 1999, sections 3 and 4).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "dense_quadric.h"
#include "sparse_quadric.h"

using namespace lodkit::detail;

namespace {

// A small deterministic generator for the random faces and points.
struct Random {
  uint64_t state = 0x9e3779b97f4a7c15ull;
  double next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0;
  }
  Vec3 vec() { return {next(), next(), next()}; }
};

// Squared distance to the face plane plus Σ_j (s_j(p') − s_j)², p' the projection of p onto the plane,
// s_j(p') the face's linear interpolation at p' — the definition, computed by barycentrics.
double definition(const Vec3 p[3], const double s[3][4], uint32_t m, const Vec3& point,
                  const double* attributes) {
  const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  const double distance = n.dot(point - p[0]);
  const Vec3 projected = point - distance * n;
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], r = projected - p[0];
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), r1 = r.dot(e1), r2 = r.dot(e2);
  const double det = d11 * d22 - d12 * d12;
  const double b1 = (d22 * r1 - d12 * r2) / det, b2 = (d11 * r2 - d12 * r1) / det, b0 = 1 - b1 - b2;
  double value = distance * distance;
  for (uint32_t j = 0; j < m; ++j) {
    const double interpolated = b0 * s[0][j] + b1 * s[1][j] + b2 * s[2][j];
    value += (interpolated - attributes[j]) * (interpolated - attributes[j]);
  }
  return value;
}

}  // namespace

TEST_CASE("the sparse quadric has 11 + 4m coefficients (paper, Table 1)") {
  CHECK(sparseQuadricSize(0) == 11);
  CHECK(sparseQuadricSize(3) == 23);
  CHECK(sparseQuadricSize(6) == 35);
  CHECK(sparseQuadricSize(8) == 43);
}

TEST_CASE("Q_f(v) is the squared distance to the plane plus the attribute deviation at the projection") {
  Random random;
  const uint32_t m = 4;
  const uint8_t inCost[m] = {1, 1, 1, 1};
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 p[3] = {random.vec(), random.vec(), random.vec()};
    double s[3][4];
    for (auto& corner : s)
      for (double& value : corner) value = random.next();
    std::vector<double> frameData(faceFrameSize(m));
    FaceFrameView frame{frameData.data(), m};
    computeFaceFrame(p[0], p[1], p[2], s[0], s[1], s[2], m, frameData.data());
    std::vector<double> q(sparseQuadricSize(m), 0.0);
    const Vec3 origin = random.vec() * 0.1;
    {
      std::vector<double> offsets(faceOffsetCount(m));
      faceOffsets(m, frame, p[0], s[0], origin, offsets.data());
      addFaceQuadricAt(q.data(), m, frame, offsets.data(), inCost);
    }
    const Vec3 point = random.vec();
    double attributes[m];
    for (double& value : attributes) value = random.next();
    const double expected = frame.area() * definition(p, s, m, point, attributes);
    const double actual = evaluateQuadric(q.data(), m, inCost, point - origin, attributes);
    // Frames are cached in float (factored form, section 6.1), so agreement is to float precision.
    CHECK(actual == doctest::Approx(expected).epsilon(1e-5));
  }
}

TEST_CASE("with exact frames the quadric matches its definition to 1e-9 relative") {
  // The same identity with the face frame rebuilt in double precision: the algebra itself is exact.
  Random random;
  const uint32_t m = 3;
  const uint8_t inCost[m] = {1, 1, 1};
  for (int trial = 0; trial < 200; ++trial) {
    // Float-representable inputs make the float frame exact for the normal's plane test below.
    Vec3 p[3] = {random.vec(), random.vec(), random.vec()};
    double s[3][4];
    for (auto& corner : s)
      for (double& value : corner) value = random.next();
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    // g_j from the 4×4 system of section 4, solved directly.
    Eigen::Matrix4d system;
    for (int i = 0; i < 3; ++i) system.row(i) << p[i].x(), p[i].y(), p[i].z(), 1.0;
    system.row(3) << n.x(), n.y(), n.z(), 0.0;
    std::vector<double> q(sparseQuadricSize(m), 0.0);
    const double d = -n.dot(p[0]);
    // Assemble (A, b, c, α, B, e) exactly as the paper's summed Q_f (about the origin).
    double* B = q.data() + 11;
    double* e = q.data() + 11 + 3 * m;
    Eigen::Matrix3d A = n * n.transpose();
    Vec3 b = d * n;
    double c = d * d;
    for (uint32_t j = 0; j < m; ++j) {
      const Eigen::Vector4d solution =
          system.fullPivLu().solve(Eigen::Vector4d(s[0][j], s[1][j], s[2][j], 0.0));
      const Vec3 g = solution.head<3>();
      const double dj = solution[3];
      A += g * g.transpose();
      b += dj * g;
      c += dj * dj;
      for (int k = 0; k < 3; ++k) B[3 * j + k] = area * g[k];
      e[j] = area * dj;
    }
    A *= area;
    b *= area;
    c *= area;
    q[0] = A(0, 0), q[1] = A(0, 1), q[2] = A(0, 2), q[3] = A(1, 1), q[4] = A(1, 2), q[5] = A(2, 2);
    q[6] = b.x(), q[7] = b.y(), q[8] = b.z(), q[9] = c, q[10] = area;
    const Vec3 point = random.vec();
    double attributes[m];
    for (double& value : attributes) value = random.next();
    CHECK(evaluateQuadric(q.data(), m, inCost, point, attributes) ==
          doctest::Approx(area * definition(p, s, m, point, attributes)).epsilon(1e-9));
    // translateQuadric re-expresses the same function about another origin.
    const Vec3 origin = random.vec();
    std::vector<double> moved(q.size());
    translateQuadric(q.data(), m, origin, moved.data());
    CHECK(evaluateQuadric(moved.data(), m, inCost, point - origin, attributes) ==
          doctest::Approx(evaluateQuadric(q.data(), m, inCost, point, attributes)).epsilon(1e-9));
  }
}

TEST_CASE("eliminating the attributes leaves the quadric minimized over s") {
  Random random;
  const uint32_t m = 2;
  const uint8_t inCost[m] = {1, 1};
  std::vector<double> q(sparseQuadricSize(m), 0.0);
  std::vector<double> frameData(faceFrameSize(m));
  for (int face = 0; face < 5; ++face) {
    Vec3 p[3] = {random.vec(), random.vec(), random.vec()};
    double s[3][2];
    for (auto& corner : s)
      for (double& value : corner) value = random.next();
    FaceFrameView frame{frameData.data(), m};
    computeFaceFrame(p[0], p[1], p[2], s[0], s[1], s[2], m, frameData.data());
    std::vector<double> offsets(faceOffsetCount(m));
    faceOffsets(m, frame, p[0], s[0], Vec3::Zero(), offsets.data());
    addFaceQuadricAt(q.data(), m, frame, offsets.data(), inCost);
  }
  GeometricQuadric reduced;
  reduceQuadric(q.data(), m, inCost, &reduced);
  const Vec3 x = random.vec();
  double best[m];
  REQUIRE(solveAttributes(q.data(), m, x, best));
  const double minimum = evaluateQuadric(q.data(), m, inCost, x, best);
  CHECK(reduced.evaluate(x) == doctest::Approx(minimum).epsilon(1e-9));
  for (int k = 0; k < 10; ++k) {  // any other attributes cost more
    double other[m] = {best[0] + 0.01 * random.next(), best[1] + 0.01 * random.next()};
    CHECK(evaluateQuadric(q.data(), m, inCost, x, other) >= minimum);
  }
}

TEST_CASE("on a planar face the GH98 attribute error tends to the new metric's as alpha -> 0") {
  // Paper, section 4: "for planar geometry, the previous QEM obtains progressively better results as α
  // is decreased, converging to our QEM". With attributes scaled by α, both quadrics measure α²·(attribute
  // deviation) on the plane; GH98 measures it orthogonally to a tilted 2-plane, the new metric at the
  // projection in R³. The ratio tends to 1.
  const Vec3 p[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const double raw[3] = {0.2, 0.9, 0.5};
  const uint8_t inCost[1] = {1};
  const Vec3 point(0.3, 0.2, 0.0);
  const double attribute = 0.1;
  double previousGap = INFINITY;
  for (double alpha : {1.0, 0.1, 0.01, 0.001}) {
    const double s0[1] = {alpha * raw[0]}, s1[1] = {alpha * raw[1]}, s2[1] = {alpha * raw[2]};
    std::vector<double> dense(denseQuadricSize(1), 0.0);
    addDenseFaceQuadric(dense.data(), 1, p[0], p[1], p[2], s0, s1, s2, Vec3::Zero());
    std::vector<double> frameData(faceFrameSize(1));
    FaceFrameView frame{frameData.data(), 1};
    computeFaceFrame(p[0], p[1], p[2], s0, s1, s2, 1, frameData.data());
    std::vector<double> sparse(sparseQuadricSize(1), 0.0);
    double offsets[2];
    faceOffsets(1, frame, p[0], s0, Vec3::Zero(), offsets);
    addFaceQuadricAt(sparse.data(), 1, frame, offsets, inCost);
    const double s[1] = {alpha * attribute};
    const double gap = std::fabs(evaluateDenseQuadric(dense.data(), 1, point, s) /
                                     evaluateQuadric(sparse.data(), 1, inCost, point, s) -
                                 1.0);
    CHECK(gap < previousGap);
    previousGap = gap;
  }
  CHECK(previousGap < 1e-5);
}
