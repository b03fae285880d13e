// Property tests on the real meshes in tests/data (a missing file fails its check, shared_data.h):
// manifold in → manifold out, no fold-overs, seams closed, target reached.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "lodkit/simplify.h"
#include "mesh_checks.h"
#include "mesh_files.h"
#include "shared_data.h"

using namespace lodkit;
using test::Topology;
using test::topologyOf;

namespace {

void checkMesh(const std::string& relative) {
  IndexedMesh input;
  if (!test::readSharedMesh(relative, &input)) return;
  for (double ratio : {0.1, 0.01}) {
    CAPTURE(relative);
    CAPTURE(ratio);
    WedgeMesh mesh;
    REQUIRE(buildWedgeMesh(viewOf(input), {}, &mesh, nullptr).ok());
    const Topology before = topologyOf(mesh);
    SimplifyOptions options;
    options.targetRatio = ratio;
    const SimplifyResult result = simplify(&mesh, options);
    REQUIRE(result.status.ok());
    const size_t target = size_t(std::llround(ratio * double(result.initialFaces)));
    // The target is reached, or every remaining collapse was vetoed: pirate.obj has 35 components (its
    // non-manifold vertices split into locked fans, manifold_split.h), so 1 % (50 faces) is beyond reach.
    if (result.stopReason == StopReason::TargetReached) CHECK(result.finalFaces <= target);
    else CHECK((relative == "meshes/pirate.obj" && ratio < 0.05 && result.stopReason == StopReason::NoValidCollapse));
    // In the input's own winding (toIndexedMesh writes back faces the engine turned, orientation.h).
    IndexedMesh output;
    toIndexedMesh(mesh, &output);
    WedgeMesh written;
    REQUIRE(buildWedgeMesh(viewOf(output), {}, &written, nullptr).ok());
    const Topology after = topologyOf(written);
    CHECK(after.nonManifoldEdges <= before.nonManifoldEdges);
    if (before.nonManifoldEdges == 0) CHECK(after.nonManifoldEdges == 0);
    CHECK(after.foldedPairs <= before.foldedPairs);
    CHECK(after.boundaryEdges <= before.boundaryEdges);  // seams closed: no new openings
    for (size_t w = 0; w < mesh.wedgeCount(); ++w)
      for (uint32_t j = 0; j < mesh.attributeWidth(); ++j) CHECK(std::isfinite(mesh.wedgeAttributes[w * mesh.attributeWidth() + j]));
    MESSAGE(relative << " at " << ratio << ": " << result.initialFaces << " → " << result.finalFaces
                     << " faces, max collapse error " << result.maxError << ", vetoes " << result.rejected.total());
  }
}

double surfaceArea(const WedgeMesh& mesh) {
  double area = 0.0;
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f + k))];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}

}  // namespace

// The open surface keeps its extent in both quadric modes: before memory-based quadrics kept the quadric of
// a wedge whose faces all die, memory-based simplification to 10 % lost 29 % of this surface's area.
TEST_CASE("mesh_with_border keeps its area, memoryless and memory-based") {
  IndexedMesh input;
  if (!test::readSharedMesh("meshes/mesh_with_border.off", &input)) return;
  WedgeMesh original;
  REQUIRE(buildWedgeMesh(viewOf(input), {}, &original, nullptr).ok());
  const double area = surfaceArea(original);
  for (bool memoryless : {true, false})
    for (double ratio : {0.1, 0.02}) {
      CAPTURE(memoryless);
      CAPTURE(ratio);
      WedgeMesh mesh = original;
      SimplifyOptions options;
      options.targetRatio = ratio;
      options.memoryless = memoryless;
      REQUIRE(simplify(&mesh, options).status.ok());
      CHECK(std::fabs(surfaceArea(mesh) - area) < 0.01 * area);
    }
}

TEST_CASE("bunny00 stays manifold and reaches its targets") { checkMesh("meshes/bunny00.off"); }
TEST_CASE("fandisk (creases) stays manifold and reaches its targets") { checkMesh("meshes/fandisk.off"); }
TEST_CASE("armadillo stays manifold and reaches its targets") { checkMesh("meshes/armadillo.off"); }
TEST_CASE("pirate.obj keeps its UV and normal seams closed") { checkMesh("meshes/pirate.obj"); }
TEST_CASE("mesh_with_border keeps its boundary") { checkMesh("meshes/mesh_with_border.off"); }
// cow.off has a bow-tie vertex: split into fans that stay welded, which never come to share an edge (the
// welded link condition, collapse_vetoes.cpp) — before it, level 2 of cow's default chain had an edge
// of four faces (tests/pipeline/corpus_invariants.test.mjs).
TEST_CASE("cow (a bow-tie vertex) stays manifold once welded") { checkMesh("meshes/cow.off"); }
