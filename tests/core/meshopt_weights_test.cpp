// SimplifyOptions::meshoptWeights: meshoptimizer weights become α = w·√(A₀ / √r) (simplifier.cpp,
// meshoptWeightScale). Exact factors on a micro-mesh, and the run equals one with that α given directly.
#include <doctest/doctest.h>

#include <cmath>

#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;

namespace {

// A 4 × 4 grid on [0, 1]² (32 faces, 25 vertices, area 1) with a colour ramp, scaled by `size`.
test::OwnedMesh colourGrid(float size) {
  test::OwnedMesh grid = test::makeGrid(4, 3, [](float x, float y, float* rgb) {
    rgb[0] = x;
    rgb[1] = y;
    rgb[2] = 0.5f * x * y;
  });
  for (float& coordinate : grid.positions) coordinate *= size;
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  return grid;
}

SimplifyResult run(const test::OwnedMesh& input, const SimplifyOptions& options, WedgeMesh* mesh) {
  REQUIRE(buildWedgeMesh(input.view(), {}, mesh, nullptr).ok());
  return simplify(mesh, options);
}

}  // namespace

TEST_CASE("meshoptimizer weights are scaled by the root of the mean vertex fan over the root of the ratio") {
  // A₀ = 3 · area / vertices = 3 / 25 in the unit cube, whatever the mesh's size.
  const double meanFan = 3.0 / 25.0;
  for (float size : {1.0f, 10.0f}) {
    CAPTURE(size);
    SimplifyOptions options;
    options.attributeWeights = {1.0f};
    options.meshoptWeights = true;
    WedgeMesh mesh;

    options.targetFaces = 8;  // r = 1/4
    CHECK(run(colourGrid(size), options, &mesh).attributeWeightScale ==
          doctest::Approx(std::sqrt(meanFan / 0.5)).epsilon(1e-12));

    options.targetFaces = 0;  // no target count: r = 1
    options.maxError = 0.01;
    CHECK(run(colourGrid(size), options, &mesh).attributeWeightScale ==
          doctest::Approx(std::sqrt(meanFan)).epsilon(1e-12));
  }
}

TEST_CASE("meshoptimizer weights change only α: the run equals one given that α") {
  SimplifyOptions meshopt;
  meshopt.targetFaces = 8;
  meshopt.attributeWeights = {2.0f};
  meshopt.meshoptWeights = true;
  WedgeMesh viaMeshopt, viaAlpha;
  const SimplifyResult a = run(colourGrid(1.0f), meshopt, &viaMeshopt);

  SimplifyOptions direct = meshopt;
  direct.meshoptWeights = false;
  direct.attributeWeights = {float(2.0 * a.attributeWeightScale)};
  const SimplifyResult b = run(colourGrid(1.0f), direct, &viaAlpha);
  REQUIRE(a.status.ok());
  REQUIRE(b.status.ok());
  CHECK(b.attributeWeightScale == 1.0);
  CHECK(a.finalFaces == b.finalFaces);
  CHECK(viaMeshopt.cornerWedge == viaAlpha.cornerWedge);
  CHECK(viaMeshopt.positions == viaAlpha.positions);
  CHECK(viaMeshopt.wedgeAttributes == viaAlpha.wedgeAttributes);
  CHECK(a.maxError == b.maxError);
}

TEST_CASE("without given weights meshoptWeights changes nothing: the defaults are α") {
  SimplifyOptions options;
  options.targetFaces = 8;
  options.meshoptWeights = true;
  WedgeMesh mesh;
  CHECK(run(colourGrid(1.0f), options, &mesh).attributeWeightScale == 1.0);
}
