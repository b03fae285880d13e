// meshopt_api_test.cpp — liblodkit_meshopt's meshoptimizer API (engine_integration/meshopt/
// meshopt_simplifier.h, the 1.x signatures): each function on micro-meshes with exact or bounded
// expectations, and misuse answered by 0 and a message instead of meshoptimizer's assertions.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "meshopt_simplifier.h"

namespace {

// meshopt_Simplify* option bits (meshoptimizer.h 1.x; the same as lodkit.h's lodkit_Simplify*).
constexpr unsigned kLockBorder = 1u << 0;

// An n × n grid of quads over [0, 1]², each split along its diagonal, at height z = amplitude ·
// sin(2πx) · sin(2πy) (0 for a flat grid). Vertex (i, j) is j · (n + 1) + i.
struct Grid {
  std::vector<float> positions;
  std::vector<unsigned int> indices;
  size_t vertexCount() const { return positions.size() / 3; }
};

Grid makeGrid(int n, float amplitude) {
  Grid grid;
  const float pi = 3.14159265f;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float x = float(i) / n, y = float(j) / n;
      grid.positions.insert(grid.positions.end(),
                            {x, y, amplitude * std::sin(2 * pi * x) * std::sin(2 * pi * y)});
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const unsigned a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      grid.indices.insert(grid.indices.end(), {a, b, c, a, c, d});
    }
  }
  return grid;
}

void requireValidTriangles(const std::vector<unsigned int>& indices, size_t count, size_t vertexCount) {
  REQUIRE(count % 3 == 0);
  std::set<std::vector<unsigned int>> seen;
  for (size_t f = 0; f < count; f += 3) {
    const unsigned a = indices[f], b = indices[f + 1], c = indices[f + 2];
    REQUIRE(a < vertexCount);
    REQUIRE(b < vertexCount);
    REQUIRE(c < vertexCount);
    REQUIRE((a != b && b != c && a != c));
    std::vector<unsigned int> rotated = {a, b, c};
    std::rotate(rotated.begin(), std::min_element(rotated.begin(), rotated.end()), rotated.end());
    REQUIRE(seen.insert(rotated).second);  // no face twice
  }
}

}  // namespace

TEST_CASE("meshopt_simplifyScale is the bounding box's largest side") {
  const std::vector<float> box = {-1, 0, 2, 1, 3, 2, 0, 1, 7};
  CHECK(meshopt_simplifyScale(box.data(), 3, 12) == doctest::Approx(5.0));
  CHECK(meshopt_simplifyScale(box.data(), 1, 12) == 0.0f);
}

TEST_CASE("meshopt_simplify takes a flat grid down to its two corner triangles, with caller indices") {
  Grid grid = makeGrid(8, 0.0f);
  std::vector<unsigned int> out(grid.indices.size());
  float error = -1.0f;
  const size_t count = meshopt_simplify(out.data(), grid.indices.data(), grid.indices.size(),
                                        grid.positions.data(), grid.vertexCount(), 12, 6, 1e-2f, 0, &error);
  REQUIRE(count == 6);
  requireValidTriangles(out, count, grid.vertexCount());
  const std::set<unsigned int> corners(out.begin(), out.begin() + count);
  CHECK(corners == std::set<unsigned int>{0, 8, 72, 80});
  CHECK(error == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(std::string(lodkit_simplify_last_error()).empty());
}

TEST_CASE("meshopt_simplifyWithUpdate places kept vertices optimally and leaves the others alone") {
  Grid grid = makeGrid(16, 0.2f);
  const Grid original = grid;
  // One attribute, the height: the optimal placement solves it with the position (paper, section 4),
  // as the heights of the position's projections on the faces around it — within a few per cent of
  // the amplitude of the placed vertex's own height (0.0038 of 0.2 here).
  std::vector<float> height(grid.vertexCount());
  for (size_t v = 0; v < grid.vertexCount(); ++v) height[v] = grid.positions[3 * v + 2];
  const float weight = 1.0f;
  float error = -1.0f;
  const size_t target = grid.indices.size() / 4;
  const size_t count = meshopt_simplifyWithUpdate(
      grid.indices.data(), grid.indices.size(), grid.positions.data(), grid.vertexCount(), 12, height.data(),
      4, &weight, 1, nullptr, target, 1.0f, kLockBorder, &error);
  REQUIRE(count > 0);
  CHECK(count <= target);
  std::vector<unsigned int> kept(grid.indices.begin(), grid.indices.begin() + count);
  requireValidTriangles(kept, count, grid.vertexCount());
  const std::set<unsigned int> used(kept.begin(), kept.end());
  size_t moved = 0;
  double worstHeight = 0.0;
  for (size_t v = 0; v < grid.vertexCount(); ++v) {
    const bool same = std::equal(grid.positions.data() + 3 * v, grid.positions.data() + 3 * v + 3,
                                 original.positions.data() + 3 * v);
    if (!used.count(unsigned(v))) {
      CHECK(same);  // not in the result: untouched
      CHECK(height[v] == original.positions[3 * v + 2]);
      continue;
    }
    moved += same ? 0 : 1;
    CHECK(std::isfinite(grid.positions[3 * v + 2]));
    worstHeight = std::max(worstHeight, double(std::fabs(height[v] - grid.positions[3 * v + 2])));
  }
  CHECK(moved > 0);
  CHECK(worstHeight < 0.01);
  CHECK(error >= 0.0f);
  CHECK(error <= 1.0f);
}

TEST_CASE("meshopt_simplifySloppy clusters to at most the target, keeps locked vertices, drops repeats") {
  Grid grid = makeGrid(40, 0.1f);
  // A locked 3 × 3 block of vertices around (20, 20): each is a cell of its own, so the block's eight
  // triangles come out as they went in.
  std::vector<unsigned char> lock(grid.vertexCount(), 0);
  for (unsigned j = 19; j <= 21; ++j)
    for (unsigned i = 19; i <= 21; ++i) lock[j * 41 + i] = 1;
  std::set<std::vector<unsigned int>> block;
  for (size_t f = 0; f < grid.indices.size(); f += 3) {
    std::vector<unsigned int> face(grid.indices.begin() + f, grid.indices.begin() + f + 3);
    if (lock[face[0]] && lock[face[1]] && lock[face[2]]) block.insert(face);
  }
  REQUIRE(block.size() == 8);
  std::vector<unsigned int> out(grid.indices.size());
  float error = -1.0f;
  const size_t target = grid.indices.size() / 10;
  const size_t count =
      meshopt_simplifySloppy(out.data(), grid.indices.data(), grid.indices.size(), grid.positions.data(),
                             grid.vertexCount(), 12, lock.data(), target, 1.0f, &error);
  REQUIRE(count > target / 2);
  CHECK(count <= target);
  requireValidTriangles(out, count, grid.vertexCount());
  for (size_t f = 0; f < count; f += 3)
    block.erase(std::vector<unsigned int>(out.begin() + f, out.begin() + f + 3));
  CHECK(block.empty());
  CHECK(error > 0.0f);
  CHECK(error < 0.1f);
}

TEST_CASE("meshopt_simplifySloppy keeps the error bound over the target") {
  Grid grid = makeGrid(40, 0.1f);
  std::vector<unsigned int> out(grid.indices.size());
  float error = -1.0f;
  const size_t count =
      meshopt_simplifySloppy(out.data(), grid.indices.data(), grid.indices.size(), grid.positions.data(),
                             grid.vertexCount(), 12, nullptr, 3, 0.01f, &error);
  // Cells no wider than 1/99 of the extent on a 40 × 40 grid: every vertex its own cell.
  CHECK(count == grid.indices.size());
  CHECK(error == doctest::Approx(0.0).scale(1.0).epsilon(1e-6));
}

TEST_CASE("meshopt_simplifyPrune removes the components smaller than the error, keeps the rest in order") {
  Grid big = makeGrid(4, 0.0f);
  const size_t bigVertices = big.vertexCount(), bigIndices = big.indices.size();
  // A tiny triangle far away: radius ~0.006 of an extent of 100.
  big.positions.insert(big.positions.end(), {99.99f, 0, 0, 100, 0, 0, 100, 0.01f, 0});
  big.indices.insert(big.indices.end(),
                     {unsigned(bigVertices), unsigned(bigVertices + 1), unsigned(bigVertices + 2)});
  std::vector<unsigned int> out(big.indices.size());
  const size_t count = meshopt_simplifyPrune(out.data(), big.indices.data(), big.indices.size(),
                                             big.positions.data(), big.vertexCount(), 12, 0.001f);
  REQUIRE(count == bigIndices);
  CHECK(std::equal(out.begin(), out.begin() + count, big.indices.begin()));
  CHECK(meshopt_simplifyPrune(out.data(), big.indices.data(), big.indices.size(), big.positions.data(),
                              big.vertexCount(), 12, 0.0f) == big.indices.size());
}

TEST_CASE("meshopt_simplifyPoints keeps at most the target, each point once, colours taken into account") {
  std::vector<float> positions, colors;
  for (int k = 0; k < 1000; ++k) {
    positions.insert(positions.end(), {float(k % 10), float(k / 10 % 10), float(k / 100)});
    colors.insert(colors.end(), {float(k % 2), 0.0f, float(1 - k % 2)});
  }
  std::vector<unsigned int> out(1000);
  const size_t count =
      meshopt_simplifyPoints(out.data(), positions.data(), 1000, 12, colors.data(), 12, 1.0f, 100);
  REQUIRE(count > 50);
  CHECK(count <= 100);
  std::set<unsigned int> distinct(out.begin(), out.begin() + count);
  CHECK(distinct.size() == count);
  CHECK(*distinct.rbegin() < 1000);
  CHECK(meshopt_simplifyPoints(out.data(), positions.data(), 1000, 12, nullptr, 0, 0.0f, 2000) == 1000);
  // A target of one point is met too (every point in one cell; found by fuzz_meshopt).
  CHECK(meshopt_simplifyPoints(out.data(), positions.data(), 1000, 12, colors.data(), 12, 1.0f, 1) == 1);
}

TEST_CASE("misuse returns 0 and names what is wrong") {
  Grid grid = makeGrid(2, 0.0f);
  std::vector<unsigned int> out(grid.indices.size(), 12345u);
  float error = -1.0f;
  CHECK(meshopt_simplify(out.data(), grid.indices.data(), grid.indices.size(), grid.positions.data(),
                         grid.vertexCount(), 8, 3, 1.0f, 0, &error) == 0);
  CHECK(std::string(lodkit_simplify_last_error()).find("vertex_positions_stride = 8") != std::string::npos);
  CHECK(error == 0.0f);
  grid.indices[4] = 99;
  CHECK(meshopt_simplifySloppy(out.data(), grid.indices.data(), grid.indices.size(), grid.positions.data(),
                               grid.vertexCount(), 12, nullptr, 3, 1.0f, &error) == 0);
  CHECK(std::string(lodkit_simplify_last_error()).find("indices[4] = 99") != std::string::npos);
  grid.indices[4] = 1;
  grid.positions[5] = std::numeric_limits<float>::quiet_NaN();
  CHECK(meshopt_simplifyPrune(out.data(), grid.indices.data(), grid.indices.size(), grid.positions.data(),
                              grid.vertexCount(), 12, 0.5f) == 0);
  CHECK(std::string(lodkit_simplify_last_error()).find("vertex 1: position") != std::string::npos);
  CHECK(std::all_of(out.begin(), out.end(), [](unsigned int i) { return i == 12345u; }));
}
