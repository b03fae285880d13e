// The last resort (core/src/vertex_clustering.h, SimplifyOptions::allowSloppy): vertex clustering to a
// face target, with wedges unified only across continuous edges, and simplify() using it when collapses
// stop short.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "lodkit/simplify.h"
#include "mesh_builders.h"
#include "vertex_clustering.h"

using namespace lodkit;

namespace {

WedgeMesh built(const test::OwnedMesh& input) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  return mesh;
}

// Every face has three distinct vertices, every wedge and vertex is used (compacted).
void checkCompact(const WedgeMesh& mesh) {
  std::vector<uint8_t> wedgeUsed(mesh.wedgeCount(), 0), vertexUsed(mesh.vertexCount(), 0);
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const uint32_t a = mesh.cornerVertex(3 * f), b = mesh.cornerVertex(3 * f + 1), c = mesh.cornerVertex(3 * f + 2);
    CHECK((a != b && b != c && a != c));
    for (size_t k = 0; k < 3; ++k) wedgeUsed[mesh.cornerWedge[3 * f + k]] = 1;
  }
  for (size_t w = 0; w < mesh.wedgeCount(); ++w) vertexUsed[mesh.wedgeVertex[w]] = 1;
  CHECK(std::count(wedgeUsed.begin(), wedgeUsed.end(), 0) == 0);
  CHECK(std::count(vertexUsed.begin(), vertexUsed.end(), 0) == 0);
}

}  // namespace

TEST_CASE("clustering a colour grid: at most the target, flat, colours within the input's, compacted") {
  test::OwnedMesh grid = test::makeGrid(16, 3, [](float x, float y, float* c) {
    c[0] = x;
    c[1] = y;
    c[2] = 0.5f;
  });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  WedgeMesh mesh = built(grid);
  REQUIRE(mesh.faceCount() == 512);
  REQUIRE(detail::clusterToTarget(&mesh, 100));
  CHECK(mesh.faceCount() <= 100);
  CHECK(mesh.faceCount() >= 50);  // the grid's resolution is the largest that fits, not a coarse one
  checkCompact(mesh);
  for (size_t v = 0; v < mesh.vertexCount(); ++v) CHECK(mesh.positions[3 * v + 2] == 0.0);  // the plane's
  for (size_t w = 0; w < mesh.wedgeCount(); ++w) {
    CHECK(mesh.wedgeAttributes[3 * w] >= 0.0f);
    CHECK(mesh.wedgeAttributes[3 * w] <= 1.0f);
    CHECK(mesh.wedgeAttributes[3 * w + 2] == doctest::Approx(0.5f));
  }
  CHECK(mesh.wedgeCount() == mesh.vertexCount());  // smooth: one wedge per cell
}

TEST_CASE("clustering keeps a material border: no wedge serves faces of two materials") {
  test::OwnedMesh grid = test::makeGrid(16, 0, [](float, float, float*) {});
  for (size_t f = 0; f < grid.indices.size() / 3; ++f) grid.materials.push_back(f % 32 < 16 ? 0 : 1);
  WedgeMesh mesh = built(grid);
  REQUIRE(detail::clusterToTarget(&mesh, 64));
  CHECK(mesh.faceCount() <= 64);
  std::vector<uint32_t> material(mesh.wedgeCount(), 99);
  for (size_t c = 0; c < mesh.cornerWedge.size(); ++c) {
    uint32_t& m = material[mesh.cornerWedge[c]];
    if (m == 99) m = mesh.faceMaterial[c / 3];
    CHECK(m == mesh.faceMaterial[c / 3]);
  }
  CHECK(mesh.wedgeCount() > mesh.vertexCount());  // the border's vertices have a wedge per side
}

TEST_CASE("a tetrahedron cannot be clustered below four faces: the mesh is left as it was") {
  WedgeMesh mesh = built(test::makeTetrahedron());
  const std::vector<double> positions = mesh.positions;
  CHECK_FALSE(detail::clusterToTarget(&mesh, 1));
  CHECK(mesh.faceCount() == 4);
  CHECK(mesh.positions == positions);
}

TEST_CASE("allowSloppy finishes a run that collapses cannot: every vertex locked") {
  const test::OwnedMesh grid = test::makeGrid(8, 0, [](float, float, float*) {});
  WedgeMesh mesh = built(grid), plain = built(grid);
  mesh.vertexLocked.assign(mesh.vertexCount(), 1);
  plain.vertexLocked.assign(plain.vertexCount(), 1);
  SimplifyOptions options;
  options.targetFaces = 20;
  const SimplifyResult without = simplify(&plain, options);
  CHECK(without.finalFaces == 128);
  CHECK_FALSE(without.clustered);
  options.allowSloppy = true;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.clustered);
  CHECK(result.greedyFaces == 128);
  CHECK(result.stopReason == StopReason::NoValidCollapse);
  CHECK(result.finalFaces == mesh.faceCount());
  CHECK(result.finalFaces <= 20);
  checkCompact(mesh);
  // Locked cells sit at a member's position: every vertex is a grid point.
  std::set<std::pair<double, double>> points;
  for (size_t k = 0; k < grid.positions.size(); k += 3) points.insert({grid.positions[k], grid.positions[k + 1]});
  for (size_t v = 0; v < mesh.vertexCount(); ++v) CHECK(points.count({mesh.positions[3 * v], mesh.positions[3 * v + 1]}));
  CHECK(describeStop(result).find("; vertex clustering finished at ") != std::string::npos);
  CHECK(describeStop(result).rfind("collapses stopped at 128 faces for a target of 20: ", 0) == 0);
  // Endpoints placement never clusters (its vertices must stay input vertices).
  WedgeMesh endpoints = built(grid);
  endpoints.vertexLocked.assign(endpoints.vertexCount(), 1);
  options.placement = Placement::Endpoints;
  CHECK_FALSE(simplify(&endpoints, options).clustered);
}
