#include <doctest/doctest.h>

#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;

TEST_CASE("smoke: a coloured grid simplifies to its target") {
  test::OwnedMesh grid = test::makeGrid(20, 3, [](float x, float y, float* c) {
    c[0] = x;
    c[1] = y;
    c[2] = x * y;
  });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(grid.view(), {}, &mesh, nullptr).ok());
  SimplifyOptions options;
  options.targetFaces = 100;
  const SimplifyResult result = simplify(&mesh, options);
  CHECK(result.status.ok());
  MESSAGE("faces " << result.finalFaces << " collapses " << result.collapses << " maxError " << result.maxError
                   << " rejected " << result.rejected.total());
  CHECK(result.finalFaces <= 100);
}
