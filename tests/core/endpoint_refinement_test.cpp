// Endpoint refinement (endpoint_refinement.cpp): an exact expectation on a micro-mesh, then properties on
// the shared real meshes — output vertices stay input vertices, and the section-7 error goes down.
#include <doctest/doctest.h>

#include <cstring>

#include "collapse_engine.h"
#include "lodkit/measure.h"
#include "mesh_builders.h"
#include "mesh_files.h"
#include "shared_data.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

// A 4 × 4 grid in z = 0 with vertex P = (2, 2) lifted to z = 0.2 (index j·5 + i, see collapse_test.cpp).
constexpr uint32_t kLifted = 12, kFlatNeighbour = 13;  // P and Q = (3, 2)
constexpr float kHeight = 0.2f;

// With `colour`, an RGB field (x, y, 0.5) on the grid, so the quadrics carry attributes.
test::OwnedMesh liftedGrid(bool colour) {
  test::OwnedMesh grid = test::makeGrid(4, colour ? 3 : 0, [colour](float x, float y, float* rgb) {
    if (!colour) return;
    rgb[0] = x;
    rgb[1] = y;
    rgb[2] = 0.5f;
  });
  if (colour) grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  grid.positions[3 * kLifted + 2] = kHeight;
  return grid;
}

// Collapses P–Q keeping Q's flat position (a choice the engine would not make here, forced so the
// refinement has something to mend), then finishes. Returns the z of the vertex that replaced P and Q.
double collapseKeepingFlat(bool refine, size_t* refined, Metric metric = Metric::Hoppe99,
                           bool colour = false) {
  const test::OwnedMesh grid = liftedGrid(colour);
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(grid.view(), {}, &mesh, nullptr).ok());
  SimplifyOptions options;
  options.placement = Placement::Endpoints;
  options.refineEndpoints = refine;
  options.metric = metric;
  SimplifyContext ctx;
  REQUIRE(prepareSimplification(&mesh, options, &ctx).ok());
  uint32_t halfEdge = kNone;
  for (uint32_t c = 0; c < mesh.cornerWedge.size() && halfEdge == kNone; ++c) {
    const uint32_t a = mesh.wedgeSource[mesh.cornerWedge[c]],
                   b = mesh.wedgeSource[mesh.cornerWedge[nextCorner(c)]];
    if ((a == kLifted && b == kFlatNeighbour) || (a == kFlatNeighbour && b == kLifted))
      halfEdge = canonicalHalfEdge(ctx.conn, c);
  }
  REQUIRE(halfEdge != kNone);
  Evaluation candidate;
  REQUIRE(evaluateCandidate(ctx, halfEdge, &candidate) == Veto::None);
  candidate.keptEndpoint = mesh.positions[3 * size_t(candidate.v1) + 2] == 0.0 ? candidate.v1 : candidate.v2;
  REQUIRE(checkVetoes(ctx, candidate) == Veto::None);
  applyCollapse(ctx, candidate);
  finishSimplification(&ctx);
  *refined = ctx.refinedVertices;
  double highest = 0.0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) highest = std::max(highest, mesh.positions[3 * v + 2]);
  return highest;
}

}  // namespace

TEST_CASE("refinement moves a forced flat endpoint back to the lifted input vertex it merged") {
  // Kept flat, the result is the plane z = 0 and the lifted input vertex lies 0.2 from it (E_dist 0.04);
  // moved to P, the result is a tent over the plane that passes through P and lies about 0.1 above Q
  // (E_dist ≈ 0.01), and the merged faces' quadric is lower there too.
  size_t refined = 0;
  CHECK(collapseKeepingFlat(false, &refined) == 0.0);
  CHECK(refined == 0);
  CHECK(collapseKeepingFlat(true, &refined) == double(kHeight));
  CHECK(refined == 1);
}

TEST_CASE("refinement mends the forced endpoint with a colour field, under every metric") {
  // The merged quadric is summed whole whatever its form (GH98's dense one: 29 numbers with three
  // attributes, the sparse one 23).
  for (Metric metric : {Metric::Hoppe99, Metric::GH98, Metric::GH97}) {
    CAPTURE(int(metric));
    size_t refined = 0;
    CHECK(collapseKeepingFlat(false, &refined, metric, true) == 0.0);
    CHECK(collapseKeepingFlat(true, &refined, metric, true) == double(kHeight));
    CHECK(refined == 1);
  }
}

namespace {

struct EndpointRun {
  IndexedMesh output;
  SimplifyResult result;
};

EndpointRun simplifyWithEndpoints(const IndexedMesh& input, double ratio, bool refine) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(viewOf(input), {}, &mesh, nullptr).ok());
  SimplifyOptions options;
  options.placement = Placement::Endpoints;
  options.targetRatio = ratio;
  options.refineEndpoints = refine;
  EndpointRun run;
  run.result = simplify(&mesh, options);
  REQUIRE(run.result.status.ok());
  toIndexedMesh(mesh, &run.output);
  return run;
}

}  // namespace

TEST_CASE("refined output vertices are input vertices, attributes and all (pirate.obj: seams, materials)") {
  IndexedMesh input;
  if (!test::readSharedMesh("meshes/pirate.obj", &input)) return;
  const uint32_t m = input.schema.totalWidth();
  for (double ratio : {0.5, 0.1}) {
    CAPTURE(ratio);
    const EndpointRun run = simplifyWithEndpoints(input, ratio, true);
    CHECK(run.result.refinedVertices > 0);
    for (size_t v = 0; v < run.output.vertexCount(); ++v) {
      const uint32_t source = run.output.sourceVertex[v];
      REQUIRE(source < input.vertexCount());
      CHECK(std::memcmp(&run.output.positions[3 * v], &input.positions[3 * size_t(source)],
                        3 * sizeof(float)) == 0);
      CHECK(std::memcmp(&run.output.attributes[m * v], &input.attributes[m * size_t(source)],
                        m * sizeof(float)) == 0);
    }
  }
}

// Measured before this test was written (section-7 rms, 100k samples per side, ours with / without):
// the refinement lowers the error at 1/10 and 1/50 on every shared mesh by 2–22 %; at 1/2 it changes it
// by −0.3 … +1.2 %.
TEST_CASE("refinement lowers the section-7 error of endpoint simplification on the shared meshes") {
  for (const char* name :
       {"meshes/cow.off", "meshes/bunny00.off", "meshes/fandisk.off", "meshes/mesh_with_border.off"}) {
    IndexedMesh input;
    if (!test::readSharedMesh(name, &input)) return;
    for (double ratio : {0.1, 0.02}) {
      CAPTURE(name);
      CAPTURE(ratio);
      MeasureOptions measure;
      measure.samples = 100'000;
      const EndpointRun plain = simplifyWithEndpoints(input, ratio, false);
      const EndpointRun refined = simplifyWithEndpoints(input, ratio, true);
      CHECK(refined.output.indices.size() == plain.output.indices.size());
      const MeasureResult before = measureDeviation(input, plain.output, measure);
      const MeasureResult after = measureDeviation(input, refined.output, measure);
      REQUIRE(before.status.ok());
      REQUIRE(after.status.ok());
      CHECK(after.rmsDistance < before.rmsDistance);
      MESSAGE(std::string(name) << " at " << ratio << ": rms " << before.rmsDistance << " → "
                                << after.rmsDistance << ", " << refined.result.refinedVertices
                                << " vertices moved");
    }
  }
}
