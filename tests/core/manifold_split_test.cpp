// Non-manifold input split into manifold fans (core/src/manifold_split.h), and wedges with no counterpart
// at a kept endpoint adopting a kept wedge under Endpoints placement (collapse_evaluation.cpp): the two
// ways issue 14 lets meshes reach their targets that once froze.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "collapse_engine.h"
#include "lodkit/simplify.h"
#include "manifold_split.h"
#include "mesh_builders.h"

using namespace lodkit;

namespace {

// Two n × n grids (one scalar attribute, x + 2y) on [0,1]² and [1,2]², touching only at (1, 1, 0).
test::OwnedMesh bowTie(int n) {
  test::OwnedMesh mesh = test::makeGrid(n, 1, [](float x, float y, float* a) { a[0] = x + 2 * y; });
  mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Generic, 1));
  const test::OwnedMesh other = mesh;
  const uint32_t base = uint32_t(mesh.positions.size() / 3);
  for (size_t k = 0; k < other.positions.size(); k += 3) {
    mesh.positions.insert(mesh.positions.end(), {other.positions[k] + 1, other.positions[k + 1] + 1, 0.0f});
    mesh.attributes.push_back(other.attributes[k / 3] + 3);
  }
  for (uint32_t index : other.indices) mesh.indices.push_back(base + index);
  return mesh;
}

WedgeMesh built(const test::OwnedMesh& input) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  return mesh;
}

size_t complexVertices(const WedgeMesh& mesh) {
  detail::Connectivity conn;
  detail::buildConnectivity(mesh, false, nullptr, &conn);
  return size_t(std::count_if(conn.vertexFlags.begin(), conn.vertexFlags.end(),
                              [](uint8_t flags) { return flags & detail::kVertexComplex; }));
}

// The input vertex (position and attributes) of every output corner, when there is one.
bool everyCornerIsAnInputVertex(const test::OwnedMesh& input, const WedgeMesh& output) {
  const uint32_t m = output.attributeWidth();
  std::set<std::vector<float>> vertices;
  for (size_t v = 0; v < input.positions.size() / 3; ++v) {
    std::vector<float> key(input.positions.begin() + long(3 * v), input.positions.begin() + long(3 * v + 3));
    key.insert(key.end(), input.attributes.begin() + long(m * v), input.attributes.begin() + long(m * v + m));
    vertices.insert(key);
  }
  for (uint32_t w : output.cornerWedge) {
    std::vector<float> key;
    for (int k = 0; k < 3; ++k) key.push_back(float(output.positions[3 * size_t(output.wedgeVertex[w]) + k]));
    key.insert(key.end(), output.wedgeAttributes.begin() + long(m * w),
               output.wedgeAttributes.begin() + long(m * w + m));
    if (!vertices.count(key)) return false;
  }
  return true;
}

// A UV sphere drawn flat-shaded: three vertices per face, each with the face's normal.
test::OwnedMesh flatShaded(const test::OwnedMesh& smooth) {
  test::OwnedMesh flat;
  flat.schema.groups.push_back(makeAttributeGroup(AttributeKind::Normal, 3));
  for (size_t f = 0; f < smooth.indices.size() / 3; ++f) {
    const float* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &smooth.positions[3 * size_t(smooth.indices[3 * f + k])];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) {
      flat.indices.push_back(uint32_t(flat.positions.size() / 3));
      flat.positions.insert(flat.positions.end(), p[k], p[k] + 3);
      for (double c : n) flat.attributes.push_back(float(c / length));
    }
  }
  return flat;
}

}  // namespace

TEST_CASE("a bow-tie vertex is split into one locked vertex per fan, its wedges copied") {
  const test::OwnedMesh input = bowTie(2);
  WedgeMesh mesh = built(input);
  REQUIRE(complexVertices(mesh) == 1);
  const size_t vertices = mesh.vertexCount(), wedges = mesh.wedgeCount();
  const uint32_t junction = 8;  // (1, 1) is the first grid's last vertex: 3 × 3 vertices, index 8
  REQUIRE(mesh.positions[3 * junction] == 1.0);
  REQUIRE(mesh.positions[3 * junction + 1] == 1.0);
  // The second grid's first face starts at its corner (0, 0), the junction; both grids give it the
  // attribute 3 there, so one wedge serves both fans before the split.
  const uint32_t secondFanCorner = 3 * 8, shared = mesh.cornerWedge[secondFanCorner];
  REQUIRE(mesh.cornerVertex(secondFanCorner) == junction);
  CHECK(detail::splitNonManifoldVertices(&mesh, detail::edgePartners(mesh), nullptr) == 1);
  REQUIRE(mesh.vertexCount() == vertices + 1);
  REQUIRE(mesh.wedgeCount() == wedges + 1);
  const uint32_t copy = uint32_t(vertices);
  for (int k = 0; k < 3; ++k) CHECK(mesh.positions[3 * copy + k] == mesh.positions[3 * junction + k]);
  for (size_t v = 0; v < mesh.vertexCount(); ++v) CHECK(bool(mesh.vertexLocked[v]) == (v == junction || v == copy));
  // The second grid's faces (8..15) reach the junction through the copy, with the same attributes.
  size_t atCopy = 0;
  for (size_t c = 0; c < mesh.cornerWedge.size(); ++c) {
    const uint32_t v = mesh.cornerVertex(c);
    if (v != junction && v != copy) continue;
    CHECK((v == copy) == (c / 3 >= 8));
    atCopy += v == copy;
  }
  CHECK(atCopy == 2);  // the grid's corner (0, 0) has two faces (the quad's diagonal starts there)
  CHECK(mesh.cornerWedge[secondFanCorner] == wedges);
  CHECK(mesh.wedgeVertex[wedges] == copy);
  CHECK(mesh.wedgeAttributes[wedges] == mesh.wedgeAttributes[shared]);
  CHECK(mesh.wedgeSource[wedges] == mesh.wedgeSource[shared]);
  CHECK(mesh.wedgeVertex[shared] == junction);
  CHECK(complexVertices(mesh) == 0);
  // Nothing left to split: a second pass adds nothing.
  CHECK(detail::splitNonManifoldVertices(&mesh, detail::edgePartners(mesh), nullptr) == 0);
}

TEST_CASE("three faces on one edge: each endpoint split per sheet, every sheet's edge open") {
  test::OwnedMesh book;
  book.positions = {0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, -1, 0, 0.5f, 0, 1};
  book.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  WedgeMesh mesh = built(book);
  CHECK(complexVertices(mesh) == 2);
  CHECK(detail::splitNonManifoldVertices(&mesh, detail::edgePartners(mesh), nullptr) == 4);
  CHECK(mesh.vertexCount() == 9);
  CHECK(complexVertices(mesh) == 0);
  const std::vector<uint32_t> partner = detail::edgePartners(mesh);
  CHECK(std::count(partner.begin(), partner.end(), detail::kBoundary) == 9);  // three open triangles
  // A frozen vertex (a region's border) is never split.
  WedgeMesh again = built(book);
  const uint8_t frozen[5] = {1, 1, 0, 0, 0};
  CHECK(detail::splitNonManifoldVertices(&again, detail::edgePartners(again), frozen) == 0);
}

TEST_CASE("a bow-tie mesh simplifies around its junction and keeps it where it was") {
  const test::OwnedMesh input = bowTie(8);
  WedgeMesh mesh = built(input);
  SimplifyOptions options;
  options.targetRatio = 0.125;
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.splitVertices == 1);
  CHECK(result.finalFaces <= size_t(1.05 * double(result.targetFaces)));
  // Both fans still meet at (1, 1, 0): two vertices there, each with faces.
  size_t atJunction = 0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v)
    atJunction += mesh.positions[3 * v] == 1.0 && mesh.positions[3 * v + 1] == 1.0 && mesh.positions[3 * v + 2] == 0.0;
  CHECK(atJunction == 2);
}

TEST_CASE("Endpoints placement collapses a flat-shaded mesh onto input vertices, when the cost sees them") {
  const test::OwnedMesh input = flatShaded(test::makeSphere(8, 12, 1.0f, false));
  WedgeMesh mesh = built(input);
  const size_t faces = mesh.faceCount();
  REQUIRE(mesh.wedgeCount() > 2 * faces);  // faces share wedges only within a planar quad
  SimplifyOptions options;
  options.placement = Placement::Endpoints;
  options.targetRatio = 0.25;
  SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces <= size_t(1.05 * double(result.targetFaces)));
  CHECK(everyCornerIsAnInputVertex(input, mesh));
  // With the normals out of the cost (weight 0) a wedge may not take another's: the cost could not see
  // it, so every collapse stays infeasible.
  WedgeMesh unweighted = built(input);
  options.attributeWeights = {0.0f};
  result = simplify(&unweighted, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces == faces);
  CHECK(result.stopReason == StopReason::NoValidCollapse);
  CHECK(result.blocking.seam > 0);
  // Permissive (meshopt_SimplifyPermissive) allows it anyway: the unseen normals change unmeasured.
  options.permissive = true;
  result = simplify(&unweighted, options);
  REQUIRE(result.status.ok());
  CHECK(result.finalFaces <= size_t(1.05 * double(result.targetFaces)));
  CHECK(everyCornerIsAnInputVertex(input, unweighted));
}
