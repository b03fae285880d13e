// Building the wedge mesh: vertex splits become wedges, bad input is named, degenerate faces dropped.
#include <doctest/doctest.h>

#include <cmath>

#include "lodkit/wedge_mesh.h"
#include "mesh_builders.h"

using namespace lodkit;

namespace {

//   3 ──── 2 ≡ 5 ──── 4        two quads sharing the edge 2–1 ≡ 5–6? No: positions 1≡6 and 2≡5 coincide;
//   │  A    │    B   │         face group A is red, B is blue: the shared edge is a colour seam.
//   0 ──── 1 ≡ 6 ──── 7
test::OwnedMesh twoColouredQuads() {
  test::OwnedMesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 1, 0, 1, 1, 0, 1, 0, 0, 2, 0, 0};
  for (int v = 0; v < 8; ++v) {
    const bool red = v < 4;
    mesh.attributes.insert(mesh.attributes.end(), {red ? 1.0f : 0.0f, 0.0f, red ? 0.0f : 1.0f});
  }
  mesh.indices = {0, 1, 2, 0, 2, 3, 6, 7, 4, 6, 4, 5};
  mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  return mesh;
}

}  // namespace

TEST_CASE("vertex splits at one position become wedges of one vertex") {
  const test::OwnedMesh input = twoColouredQuads();
  WedgeMesh mesh;
  BuildReport report;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, &report).ok());
  CHECK(report.inputVertices == 8);
  CHECK(report.vertices == 6);  // 1≡6 and 2≡5 welded
  CHECK(report.wedges == 8);    // but each keeps its own colour
  CHECK(report.faces == 4);
  CHECK(mesh.wedgeVertex[mesh.cornerWedge[1]] == mesh.wedgeVertex[mesh.cornerWedge[6]]);  // corners at 1 and 6
  CHECK(mesh.cornerWedge[1] != mesh.cornerWedge[6]);
}

TEST_CASE("equal attributes at one position merge into one wedge") {
  test::OwnedMesh input = twoColouredQuads();
  for (float& value : input.attributes) value = 0.5f;
  WedgeMesh mesh;
  BuildReport report;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, &report).ok());
  CHECK(report.wedges == 6);
}

TEST_CASE("a material border separates wedges even with equal attributes") {
  test::OwnedMesh input = twoColouredQuads();
  for (float& value : input.attributes) value = 0.5f;
  input.materials = {0, 0, 1, 1};
  WedgeMesh mesh;
  BuildReport report;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, &report).ok());
  CHECK(report.wedges == 8);
}

TEST_CASE("epsilon welding joins nearly coincident positions") {
  test::OwnedMesh input = twoColouredQuads();
  input.positions[3 * 6 + 0] += 1e-5f;  // vertex 6 is now 1e-5 away from vertex 1
  WedgeMesh mesh;
  BuildReport report;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, &report).ok());
  CHECK(report.vertices == 7);
  WeldOptions weld;
  weld.epsilon = 1e-4;
  REQUIRE(buildWedgeMesh(input.view(), weld, &mesh, &report).ok());
  CHECK(report.vertices == 6);
}

TEST_CASE("bad input returns a status naming what and where") {
  test::OwnedMesh input = twoColouredQuads();
  WedgeMesh mesh;
  SUBCASE("index out of range") {
    input.indices[4] = 99;
    const Status status = buildWedgeMesh(input.view(), {}, &mesh, nullptr);
    CHECK(status.code == StatusCode::IndexOutOfRange);
    CHECK(status.message == "indices[4] = 99 but there are 8 vertices");
  }
  SUBCASE("non-finite position") {
    input.positions[3 * 2 + 1] = NAN;
    const Status status = buildWedgeMesh(input.view(), {}, &mesh, nullptr);
    CHECK(status.code == StatusCode::NonFinite);
    CHECK(status.message == "positions[2].y is not finite");
  }
  SUBCASE("non-finite attribute") {
    input.attributes[3 * 5 + 2] = INFINITY;
    const Status status = buildWedgeMesh(input.view(), {}, &mesh, nullptr);
    CHECK(status.code == StatusCode::NonFinite);
    CHECK(status.message == "attributes of vertex 5, float 2 is not finite");
  }
  SUBCASE("index count not a multiple of 3") {
    input.indices.pop_back();
    CHECK(buildWedgeMesh(input.view(), {}, &mesh, nullptr).code == StatusCode::SizeMismatch);
  }
  SUBCASE("missing attributes") {
    IndexedMeshView view = input.view();
    view.attributes = nullptr;
    CHECK(buildWedgeMesh(view, {}, &mesh, nullptr).code == StatusCode::InvalidArgument);
  }
  CHECK(mesh.faceCount() == 0);
}

TEST_CASE("degenerate faces are dropped and counted") {
  test::OwnedMesh input = twoColouredQuads();
  input.indices.insert(input.indices.end(), {0, 0, 1, 1, 6, 2, 0, 1, 7});  // repeated, welded, collinear
  WedgeMesh mesh;
  BuildReport report;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, &report).ok());
  CHECK(report.degenerateFaces == 3);
  CHECK(report.faces == 4);
}

TEST_CASE("toIndexedMesh gives one vertex per wedge and keeps the source vertex") {
  const test::OwnedMesh input = twoColouredQuads();
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  IndexedMesh out;
  toIndexedMesh(mesh, &out);
  CHECK(out.vertexCount() == 8);
  CHECK(out.indices.size() == 12);
  for (size_t i = 0; i < out.indices.size(); ++i) CHECK(out.sourceVertex[out.indices[i]] == input.indices[i]);
}
