// The closest-point BVH (core/src/bvh.h): exact region cases, structure invariants, and agreement with
// brute force on random soups and on the bunny.
#include "bvh.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh_files.h"
#include "sampling.h"
#include "shared_data.h"

namespace lodkit::detail {
namespace {

struct Projection {
  double point[3];
  double barycentric[3];
};

Projection project(std::initializer_list<double> p, std::initializer_list<double> a,
                   std::initializer_list<double> b, std::initializer_list<double> c) {
  Projection result{};
  closestPointOnTriangle(p.begin(), a.begin(), b.begin(), c.begin(), result.point, result.barycentric);
  return result;
}

void checkProjection(const Projection& got, std::initializer_list<double> point,
                     std::initializer_list<double> barycentric) {
  for (int axis = 0; axis < 3; ++axis)
    CHECK(got.point[axis] == doctest::Approx(point.begin()[axis]).epsilon(1e-15));
  for (int k = 0; k < 3; ++k)
    CHECK(got.barycentric[k] == doctest::Approx(barycentric.begin()[k]).epsilon(1e-15));
}

TEST_CASE("closest point on a triangle, one query per Voronoi region") {
  // c = (0,1,0)
  //   | \
  //   |   \
  //   a --- b = (1,0,0)
  const std::initializer_list<double> a = {0, 0, 0}, b = {1, 0, 0}, c = {0, 1, 0};
  checkProjection(project({0.25, 0.25, 1}, a, b, c), {0.25, 0.25, 0}, {0.5, 0.25, 0.25});  // face
  checkProjection(project({-1, -1, 0.5}, a, b, c), {0, 0, 0}, {1, 0, 0});                  // vertex a
  checkProjection(project({2, -1, 3}, a, b, c), {1, 0, 0}, {0, 1, 0});                     // vertex b
  checkProjection(project({-1, 2, 0}, a, b, c), {0, 1, 0}, {0, 0, 1});                     // vertex c
  checkProjection(project({0.5, -1, 0}, a, b, c), {0.5, 0, 0}, {0.5, 0.5, 0});             // edge ab
  checkProjection(project({-1, 0.75, -2}, a, b, c), {0, 0.75, 0}, {0.25, 0, 0.75});        // edge ac
  checkProjection(project({1, 1, 0}, a, b, c), {0.5, 0.5, 0}, {0, 0.5, 0.5});              // edge bc
}

TEST_CASE("closest point on degenerate triangles falls back to the edges") {
  // a = b: the triangle is the segment a–c.
  checkProjection(project({1, 1, 0}, {0, 0, 0}, {0, 0, 0}, {2, 0, 0}), {1, 0, 0}, {0, 0.5, 0.5});
  // Collinear, c between a and b.
  checkProjection(project({0.5, 3, 0}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}), {0.5, 0, 0}, {0.75, 0.25, 0});
  // A point.
  checkProjection(project({1, 2, 3}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}), {1, 1, 1}, {1, 0, 0});
}

struct Soup {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  size_t faceCount() const { return indices.size() / 3; }
};

// Random triangles of random sizes in the unit cube (each corner within `size` of the first).
Soup randomSoup(size_t faceCount, double size, uint64_t seed) {
  SplitMix64 rng{seed};
  Soup soup;
  for (size_t face = 0; face < faceCount; ++face) {
    double first[3];
    for (double& coordinate : first) coordinate = rng.nextUnit();
    for (int corner = 0; corner < 3; ++corner) {
      for (int axis = 0; axis < 3; ++axis)
        soup.positions.push_back(
            static_cast<float>(corner == 0 ? first[axis] : first[axis] + size * (rng.nextUnit() - 0.5)));
      soup.indices.push_back(static_cast<uint32_t>(soup.indices.size()));
    }
  }
  return soup;
}

double bruteForceSquaredDistance(const std::vector<float>& positions, const std::vector<uint32_t>& indices,
                                 const double query[3]) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t face = 0; face < indices.size() / 3; ++face) {
    double corners[3][3];
    for (int corner = 0; corner < 3; ++corner)
      for (int axis = 0; axis < 3; ++axis)
        corners[corner][axis] = positions[3 * indices[3 * face + corner] + axis];
    double point[3], barycentric[3];
    closestPointOnTriangle(query, corners[0], corners[1], corners[2], point, barycentric);
    double distance = 0.0;
    for (int axis = 0; axis < 3; ++axis)
      distance += (query[axis] - point[axis]) * (query[axis] - point[axis]);
    best = std::min(best, distance);
  }
  return best;
}

// Every face in exactly one slot; children inside parents; leaves small and bounding their triangles.
void checkStructure(const TriangleBvh& bvh, size_t faceCount) {
  REQUIRE(bvh.slotFace.size() == faceCount);
  std::vector<int> seen(faceCount, 0);
  for (uint32_t face : bvh.slotFace) ++seen[face];
  CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<std::ptrdiff_t>(faceCount));

  size_t leafSlots = 0;
  for (const BvhNode& node : bvh.nodes) {
    if (node.count > 0) {
      CHECK(node.count <= 8);
      leafSlots += node.count;
      for (uint32_t slot = node.first; slot < node.first + node.count; ++slot)
        for (int k = 0; k < 9; ++k) {
          const float value = bvh.slotCorners[9 * slot + k];
          CHECK(value >= node.boundsMin[k % 3]);
          CHECK(value <= node.boundsMax[k % 3]);
        }
    } else {
      for (uint32_t child = node.first; child < node.first + 2; ++child)
        for (int axis = 0; axis < 3; ++axis) {
          CHECK(bvh.nodes[child].boundsMin[axis] >= node.boundsMin[axis]);
          CHECK(bvh.nodes[child].boundsMax[axis] <= node.boundsMax[axis]);
        }
    }
  }
  CHECK(leafSlots == faceCount);
}

TEST_CASE("BVH queries agree exactly with brute force on random soups") {
  for (const double size : {0.02, 0.3}) {
    const Soup soup = randomSoup(3000, size, 7);
    TriangleBvh bvh;
    buildTriangleBvh(soup.positions.data(), soup.indices.data(), soup.faceCount(), &bvh);
    checkStructure(bvh, soup.faceCount());

    SplitMix64 rng{11};
    for (int i = 0; i < 400; ++i) {
      // Inside the cube and up to half a cube outside it.
      const double query[3] = {2 * rng.nextUnit() - 0.5, 2 * rng.nextUnit() - 0.5, 2 * rng.nextUnit() - 0.5};
      const double expected = bruteForceSquaredDistance(soup.positions, soup.indices, query);
      const uint32_t hint = static_cast<uint32_t>(rng.next() % soup.faceCount());
      const ClosestPoint withHint = findClosestPoint(bvh, query, hint);
      const ClosestPoint withoutHint = findClosestPoint(bvh, query, 0);
      CHECK(withHint.squaredDistance == expected);
      CHECK(withoutHint.squaredDistance == expected);
      CHECK(bvh.slotFace[withHint.slot] == withHint.face);
      // The reported point is the barycentric combination of the reported face's corners.
      for (int axis = 0; axis < 3; ++axis) {
        double combined = 0.0;
        for (int corner = 0; corner < 3; ++corner)
          combined += withHint.barycentric[corner] *
                      soup.positions[3 * soup.indices[3 * withHint.face + corner] + axis];
        CHECK(combined == doctest::Approx(withHint.point[axis]).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("BVH over many identical triangles stays shallow enough and answers") {
  // Centroids that cannot be separated force halving by count; the traversal stack must suffice.
  Soup soup;
  for (uint32_t face = 0; face < 5000; ++face) {
    soup.positions.insert(soup.positions.end(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
    soup.indices.insert(soup.indices.end(), {3 * face, 3 * face + 1, 3 * face + 2});
  }
  TriangleBvh bvh;
  buildTriangleBvh(soup.positions.data(), soup.indices.data(), soup.faceCount(), &bvh);
  checkStructure(bvh, soup.faceCount());
  const double query[3] = {0.25, 0.25, 2.0};
  const ClosestPoint closest = findClosestPoint(bvh, query, 0);
  CHECK(closest.squaredDistance == 4.0);
  CHECK(closest.point[0] == 0.25);
  CHECK(closest.point[1] == 0.25);
}

TEST_CASE("BVH queries agree exactly with brute force on the bunny") {
  IndexedMesh bunny;
  if (!lodkit::test::readSharedMesh("meshes/bunny00.off", &bunny)) return;
  const size_t faceCount = bunny.indices.size() / 3;
  TriangleBvh bvh;
  buildTriangleBvh(bunny.positions.data(), bunny.indices.data(), faceCount, &bvh);
  checkStructure(bvh, faceCount);

  // Points near the surface (sampled on it, then pushed off by up to 1 % of the box) and far away.
  std::vector<double> area;
  buildCumulativeArea(bunny.positions.data(), bunny.indices.data(), faceCount, &area);
  SplitMix64 rng{5};
  const double extent = bvh.nodes[0].boundsMax[0] - bvh.nodes[0].boundsMin[0];
  for (int i = 0; i < 300; ++i) {
    SurfaceSample sample = drawSurfaceSample(bunny.positions.data(), bunny.indices.data(), area, &rng);
    const double push = i < 250 ? 0.01 * extent : 2.0 * extent;
    for (double& coordinate : sample.point) coordinate += push * (rng.nextUnit() - 0.5);
    const ClosestPoint closest = findClosestPoint(bvh, sample.point, static_cast<uint32_t>(i));
    CHECK(closest.squaredDistance == bruteForceSquaredDistance(bunny.positions, bunny.indices, sample.point));
  }
}

}  // namespace
}  // namespace lodkit::detail
