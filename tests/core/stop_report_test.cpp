// Why a run stopped, in the words reports use (lodkit/simplify.h: stopReasonName, missedTarget,
// describeStop), and that simplify() fills what they read.
#include <doctest/doctest.h>

#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;

TEST_CASE("stop reasons and vetoes have their report names") {
  CHECK(std::string(stopReasonName(StopReason::TargetReached)) == "targetReached");
  CHECK(std::string(stopReasonName(StopReason::ErrorBound)) == "errorBound");
  CHECK(std::string(stopReasonName(StopReason::NoValidCollapse)) == "noValidCollapse");
  CHECK(std::string(stopReasonName(StopReason::Cancelled)) == "cancelled");
  CHECK(std::string(stopReasonName(StopReason::TopologyLimit)) == "topologyLimit");
  RejectionCounts counts;
  counts.seam = 1210;
  counts.foldOver = 88;
  const auto named = namedRejections(counts);
  CHECK(std::string(named[1].name) == "foldOver");
  CHECK(named[1].count == 88);
  CHECK(std::string(named[7].name) == "seam");
  CHECK(named[7].count == 1210);
  RejectionCounts sum = counts;
  sum.add(counts);
  CHECK(sum.seam == 2420);
  CHECK(sum.total() == 2 * 1298);
}

TEST_CASE("a run more than 5 % above its target is described; one within 5 % or without a target is not") {
  SimplifyResult result;
  result.stopReason = StopReason::NoValidCollapse;
  result.targetFaces = 1545;
  result.finalFaces = 2942;
  result.rejected.seam = 1210;
  result.rejected.foldOver = 88;
  CHECK(missedTarget(result));
  CHECK(describeStop(result) ==
        "stopped at 2,942 faces for a target of 1,545: every remaining collapse was vetoed (88 fold-over, "
        "1,210 seam)");
  result.finalFaces = 1622;  // 4.98 % above
  CHECK_FALSE(missedTarget(result));
  CHECK(describeStop(result).empty());
  result.finalFaces = 1623;
  result.stopReason = StopReason::ErrorBound;
  result.rejected = {};
  CHECK(describeStop(result) ==
        "stopped at 1,623 faces for a target of 1,545: every remaining collapse would exceed the error bound");
  result.targetFaces = 0;  // an error bound only
  CHECK(describeStop(result).empty());
}

TEST_CASE("simplify() reports its target; a tetrahedron asked for one face stops at four, a topology limit") {
  const test::OwnedMesh tetrahedron = test::makeTetrahedron();
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(tetrahedron.view(), {}, &mesh, nullptr).ok());
  SimplifyOptions options;
  options.targetFaces = 1;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.targetFaces == 1);
  CHECK(result.finalFaces == 4);
  CHECK(result.stopReason == StopReason::TopologyLimit);
  CHECK(result.rejected.tetrahedron == 6);
  CHECK(result.rejected.total() == 6);
  CHECK(result.blocking.tetrahedron == 6);  // each of the six edges, once
  CHECK(result.blocking.total() == 6);
  CHECK(describeStop(result) == "stopped at 4 faces for a target of 1: every remaining collapse would change "
                                "the surface's topology (6 tetrahedron)");
}

TEST_CASE("a run stopped by locks counts what blocks each remaining edge once, and is no topology limit") {
  const test::OwnedMesh grid = test::makeGrid(4, 0, [](float, float, float*) {});
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(grid.view(), {}, &mesh, nullptr).ok());
  mesh.vertexLocked.assign(mesh.vertexCount(), 1);
  SimplifyOptions options;
  options.targetFaces = 2;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces == 32);
  CHECK(result.stopReason == StopReason::NoValidCollapse);
  CHECK(result.blocking.locked == 56);  // a grid of 4 × 4 cells: 20 + 20 edges and 16 diagonals
  CHECK(result.blocking.total() == 56);
  CHECK(describeStop(result) ==
        "stopped at 32 faces for a target of 2: every remaining collapse was vetoed (56 locked)");
}
