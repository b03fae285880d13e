// The seeded area sampler (core/src/sampling.h).
#include "sampling.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

namespace lodkit::detail {
namespace {

TEST_CASE("splitmix64 gives the published reference stream") {
  // Reference outputs for seed 0 (Vigna's splitmix64.c; also java.util.SplittableRandom's mix).
  SplitMix64 rng{0};
  CHECK(rng.next() == 0xE220A8397B1DCDAFull);
  CHECK(rng.next() == 0x6E789E6AA1B965F4ull);
  CHECK(rng.next() == 0x06C45D188009454Full);
}

TEST_CASE("nextUnit stays in [0, 1) with the right mean") {
  SplitMix64 rng{42};
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.nextUnit();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  // σ of the mean is √(1/12 / 10⁵) ≈ 0.0009; allow 5σ.
  CHECK(std::fabs(sum / 100000 - 0.5) < 0.0046);
}

// Three triangles in the plane z = 0: face 0 of area 1/2, face 1 of area 0 (collinear), face 2 of
// area 3/2 (the first scaled by √3 in each direction and moved away).
struct ThreeFaces {
  std::vector<float> positions = {0,  0, 0,  1,
                                  0,  0, 0,  1,
                                  0,  // face 0
                                  5,  5, 0,  6,
                                  5,  0, 7,  5,
                                  0,  // face 1, degenerate
                                  10, 0, 0,  10 + 1.7320508f,
                                  0,  0, 10, 1.7320508f,
                                  0};  // face 2
  std::vector<uint32_t> indices = {0, 1, 2, 3, 4, 5, 6, 7, 8};
};

TEST_CASE("faces are chosen in proportion to area; zero-area faces never") {
  const ThreeFaces mesh;
  std::vector<double> cumulative;
  buildCumulativeArea(mesh.positions.data(), mesh.indices.data(), 3, &cumulative);
  REQUIRE(cumulative.size() == 3);
  CHECK(cumulative[0] == 0.5);
  CHECK(cumulative[1] == 0.5);
  CHECK(cumulative[2] == doctest::Approx(2.0).epsilon(1e-6));

  SplitMix64 rng{3};
  const int count = 200000;
  int perFace[3] = {0, 0, 0};
  double centroidFace0[3] = {0, 0, 0};
  int centralQuarter = 0;
  for (int i = 0; i < count; ++i) {
    const SurfaceSample sample =
        drawSurfaceSample(mesh.positions.data(), mesh.indices.data(), cumulative, &rng);
    ++perFace[sample.face];
    // Barycentrics are a partition of unity, non-negative, and give the point.
    CHECK(sample.barycentric[0] >= 0.0);
    CHECK(sample.barycentric[1] >= 0.0);
    CHECK(sample.barycentric[2] >= 0.0);
    REQUIRE(std::fabs(sample.barycentric[0] + sample.barycentric[1] + sample.barycentric[2] - 1.0) < 1e-15);
    if (sample.face == 0) {
      for (int axis = 0; axis < 3; ++axis) centroidFace0[axis] += sample.point[axis];
      // The triangle of edge midpoints holds a quarter of the area: all barycentrics below ½.
      if (sample.barycentric[0] < 0.5 && sample.barycentric[1] < 0.5 && sample.barycentric[2] < 0.5)
        ++centralQuarter;
    }
  }
  CHECK(perFace[1] == 0);
  // Expected share of face 0: 1/4, σ = √(¼·¾/n) ≈ 0.001; allow 5σ.
  CHECK(std::fabs(perFace[0] / double(count) - 0.25) < 0.005);
  // Uniform density: the mean point is the centroid (1/3, 1/3, 0); σ per axis ≈ 0.236/√n₀ ≈ 0.001.
  CHECK(std::fabs(centroidFace0[0] / perFace[0] - 1.0 / 3.0) < 0.005);
  CHECK(std::fabs(centroidFace0[1] / perFace[0] - 1.0 / 3.0) < 0.005);
  CHECK(centroidFace0[2] == 0.0);
  // σ of the quarter share ≈ √(¼·¾/n₀) ≈ 0.002.
  CHECK(std::fabs(centralQuarter / double(perFace[0]) - 0.25) < 0.01);
}

TEST_CASE("the same seed gives the same samples") {
  const ThreeFaces mesh;
  std::vector<double> cumulative;
  buildCumulativeArea(mesh.positions.data(), mesh.indices.data(), 3, &cumulative);
  SplitMix64 first{9}, second{9};
  for (int i = 0; i < 1000; ++i) {
    const SurfaceSample a = drawSurfaceSample(mesh.positions.data(), mesh.indices.data(), cumulative, &first);
    const SurfaceSample b =
        drawSurfaceSample(mesh.positions.data(), mesh.indices.data(), cumulative, &second);
    REQUIRE(a.face == b.face);
    for (int axis = 0; axis < 3; ++axis) REQUIRE(a.point[axis] == b.point[axis]);
  }
}

TEST_CASE("drawing a block gives exactly the samples of drawing one at a time") {
  // 2,000 faces of random sizes, every fifth of zero area (a repeated corner).
  SplitMix64 shape{17};
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  for (uint32_t face = 0; face < 2000; ++face) {
    for (int corner = 0; corner < 3; ++corner) {
      for (int axis = 0; axis < 3; ++axis) positions.push_back(static_cast<float>(shape.nextUnit()));
      indices.push_back(face % 5 == 0 && corner == 2 ? 3 * face : 3 * face + corner);
    }
  }
  std::vector<double> cumulative;
  buildCumulativeArea(positions.data(), indices.data(), 2000, &cumulative);

  SplitMix64 single{23}, block{23};
  std::vector<SurfaceSample> drawn(5000);
  std::vector<PendingSample> pending;
  for (int round = 0; round < 3; ++round) {
    drawSurfaceSamples(positions.data(), indices.data(), cumulative, &block, drawn.size(), drawn.data(),
                       &pending);
    for (const SurfaceSample& fromBlock : drawn) {
      const SurfaceSample expected = drawSurfaceSample(positions.data(), indices.data(), cumulative, &single);
      REQUIRE(fromBlock.face == expected.face);
      REQUIRE(fromBlock.face % 5 != 0);
      for (int k = 0; k < 3; ++k) {
        REQUIRE(fromBlock.point[k] == expected.point[k]);
        REQUIRE(fromBlock.barycentric[k] == expected.barycentric[k]);
      }
    }
  }
  CHECK(single.state == block.state);
}

}  // namespace
}  // namespace lodkit::detail
