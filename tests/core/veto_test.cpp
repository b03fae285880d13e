// The veto predicates and locked vertices, on micro-meshes.
#include <doctest/doctest.h>

#include <cmath>

#include "collapse_engine.h"
#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

WedgeMesh build(const test::OwnedMesh& input) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  return mesh;
}

//   3 ─── 4 ─── 5      top ring      an open triangular tube (a prism without caps): every vertex is on a
//   │ ╲   │ ╲   │ ╲                  boundary loop, so collapsing a side edge would join two boundaries and
//   0 ─── 1 ─── 2 ─(0) bottom ring   collapsing a ring edge would pinch (the third ring vertex is shared).
test::OwnedMesh openTube() {
  test::OwnedMesh mesh;
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * 3.14159265358979 * k / 3.0;
      mesh.positions.insert(mesh.positions.end(), {float(std::cos(angle)), float(std::sin(angle)), float(ring)});
    }
  for (uint32_t k = 0; k < 3; ++k) {
    const uint32_t a = k, b = (k + 1) % 3, c = a + 3, d = b + 3;
    mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
  }
  return mesh;
}

}  // namespace

TEST_CASE("the link condition keeps a tetrahedron a tetrahedron") {
  WedgeMesh mesh = build(test::makeTetrahedron());
  SimplifyOptions options;
  options.targetFaces = 1;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces == 4);
  CHECK(result.collapses == 0);
  CHECK(result.rejected.tetrahedron == 6);  // each of the six edges reached the top once
}

TEST_CASE("the link condition refuses to pinch an open tube") {
  WedgeMesh mesh = build(openTube());
  SimplifyOptions options;
  options.targetFaces = 1;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces == 6);
  CHECK(result.rejected.linkCondition == 12);  // 6 ring edges, 3 side edges, 3 diagonals
}

TEST_CASE("an octahedron simplifies to a closed tetrahedron and no further") {
  test::OwnedMesh octahedron;
  octahedron.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  octahedron.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  WedgeMesh mesh = build(octahedron);
  SimplifyOptions options;
  options.targetFaces = 1;
  options.maxNormalRotationDeg = 180.0;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces == 4);
  CHECK(mesh.vertexCount() == 4);
}

TEST_CASE("a fold-over is refused") {
  // A flat fan around vertex 4 of a 2 × 2 grid; moving the centre far beyond the boundary would flip
  // the faces on the far side.
  test::OwnedMesh grid = test::makeGrid(2, 0, [](float, float, float*) {});
  WedgeMesh mesh = build(grid);
  SimplifyContext ctx;
  REQUIRE(prepareSimplification(&mesh, {}, &ctx).ok());
  uint32_t halfEdge = kNone;
  for (uint32_t c = 0; c < mesh.cornerWedge.size(); ++c)
    if (mesh.wedgeSource[mesh.cornerWedge[c]] == 4 && mesh.wedgeSource[mesh.cornerWedge[nextCorner(c)]] == 5)
      halfEdge = canonicalHalfEdge(ctx.conn, c);
  REQUIRE(halfEdge != kNone);
  Evaluation cand;
  REQUIRE(evaluateCandidate(ctx, halfEdge, &cand) == Veto::None);
  CHECK(checkVetoes(ctx, cand) == Veto::None);  // the optimal placement is fine
  cand.offset = Vec3(-2.0, 0.0, 0.0);           // far left of the grid: faces around vertex 5 flip
  CHECK(checkVetoes(ctx, cand) == Veto::FoldOver);
  cand.offset = positionOf(ctx, mesh.wedgeVertex[mesh.cornerWedge[0]]) - cand.origin;  // onto grid corner 0
  CHECK(checkVetoes(ctx, cand) != Veto::None);
}

TEST_CASE("a locked vertex does not move") {
  test::OwnedMesh grid = test::makeGrid(8, 0, [](float, float, float*) {});
  // Bump the centre so that its collapses would want to move it.
  const uint32_t centre = 4 * 9 + 4;
  grid.positions[3 * centre + 2] = 0.3f;
  grid.locked.assign(grid.positions.size() / 3, 0);
  grid.locked[centre] = 1;
  WedgeMesh mesh = build(grid);
  SimplifyOptions options;
  options.targetFaces = 20;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  bool found = false;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const bool atCentre = mesh.positions[3 * v] == double(grid.positions[3 * centre]) &&
                          mesh.positions[3 * v + 1] == double(grid.positions[3 * centre + 1]) &&
                          mesh.positions[3 * v + 2] == double(0.3f);
    if (atCentre) {
      found = true;
      CHECK(mesh.vertexLocked[v] == 1);
    }
  }
  CHECK(found);
}

TEST_CASE("with lockBorders the boundary vertices keep their exact positions") {
  test::OwnedMesh grid = test::makeGrid(10, 0, [](float, float, float*) {});
  WedgeMesh mesh = build(grid);
  SimplifyOptions options;
  options.targetFaces = 60;
  options.lockBorders = true;
  REQUIRE(simplify(&mesh, options).status.ok());
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1];
    if (x == 0.0 || x == 1.0 || y == 0.0 || y == 1.0) {
      // on the border: must be one of the input grid positions (multiples of 1/10 in float)
      const double along = (x == 0.0 || x == 1.0) ? y : x;
      CHECK(std::fabs(along * 10.0 - std::round(along * 10.0)) < 1e-6);
    }
  }
  // The 40 border vertices of a 10 × 10 grid remain (they are locked and never removed).
  size_t border = 0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1];
    border += (x == 0.0 || x == 1.0 || y == 0.0 || y == 1.0);
  }
  CHECK(border == 40);
}
