// Consistent orientation (core/src/orientation.h): faces wound against their neighbours are turned for the
// engine and written back with their own winding.
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "collapse_engine.h"
#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;

namespace {

// Reverses the winding of the given input faces.
test::OwnedMesh withFlipped(test::OwnedMesh mesh, std::initializer_list<size_t> faces) {
  for (size_t f : faces) std::swap(mesh.indices[3 * f + 1], mesh.indices[3 * f + 2]);
  return mesh;
}

size_t nonManifoldHalfEdges(const WedgeMesh& mesh) {
  detail::Connectivity conn;
  detail::buildConnectivity(mesh, false, nullptr, &conn);
  return size_t(std::count(conn.opposite.begin(), conn.opposite.end(), detail::kNonManifold));
}

// The wedge mesh of `input` as the engine prepares it (orientation included), with nothing collapsed.
WedgeMesh prepared(const test::OwnedMesh& input) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  detail::SimplifyContext ctx;
  REQUIRE(detail::prepareSimplification(&mesh, SimplifyOptions{}, &ctx).ok());
  detail::finishSimplification(&ctx);
  return mesh;
}

// Each output face's positions, starting at its smallest, in its own cyclic order.
std::vector<std::vector<float>> windings(const std::vector<float>& positions, const std::vector<uint32_t>& indices) {
  std::vector<std::vector<float>> faces;
  for (size_t f = 0; 3 * f < indices.size(); ++f) {
    std::vector<std::vector<float>> corners;
    for (int k = 0; k < 3; ++k)
      corners.push_back({positions[3 * indices[3 * f + k]], positions[3 * indices[3 * f + k] + 1],
                         positions[3 * indices[3 * f + k] + 2]});
    const size_t first = size_t(std::min_element(corners.begin(), corners.end()) - corners.begin());
    std::vector<float> face;
    for (size_t k = 0; k < 3; ++k) face.insert(face.end(), corners[(first + k) % 3].begin(), corners[(first + k) % 3].end());
    faces.push_back(face);
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

}  // namespace

TEST_CASE("a face wound against its neighbours is turned for the engine and written back as it was") {
  const test::OwnedMesh input = withFlipped(test::makeTetrahedron(), {2});
  WedgeMesh built;
  REQUIRE(buildWedgeMesh(input.view(), {}, &built, nullptr).ok());
  CHECK(nonManifoldHalfEdges(built) == 6);  // the flipped face's three edges, two halves each
  const WedgeMesh mesh = prepared(input);
  CHECK(mesh.faceFlipped == std::vector<uint8_t>{0, 0, 1, 0});
  CHECK(nonManifoldHalfEdges(mesh) == 0);
  IndexedMesh out;
  toIndexedMesh(mesh, &out);
  CHECK(windings(out.positions, out.indices) == windings(input.positions, input.indices));
}

TEST_CASE("the minority is turned; a consistently wound part, even inside out, is left alone") {
  CHECK(prepared(withFlipped(test::makeTetrahedron(), {0, 1, 3})).faceFlipped == std::vector<uint8_t>{0, 0, 1, 0});
  CHECK(prepared(withFlipped(test::makeTetrahedron(), {0, 1, 2, 3})).faceFlipped.empty());
  CHECK(prepared(test::makeTetrahedron()).faceFlipped.empty());
}

TEST_CASE("a sphere with flipped faces simplifies like a consistent one and keeps their winding") {
  test::OwnedMesh sphere = test::makeSphere(24, 32, 1.0f, false);
  const size_t faces = sphere.indices.size() / 3;
  test::OwnedMesh flipped = sphere;
  for (size_t f = 7; f < faces; f += 50) std::swap(flipped.indices[3 * f + 1], flipped.indices[3 * f + 2]);
  WedgeMesh a, b;
  REQUIRE(buildWedgeMesh(sphere.view(), {}, &a, nullptr).ok());
  REQUIRE(buildWedgeMesh(flipped.view(), {}, &b, nullptr).ok());
  SimplifyOptions options;
  options.targetRatio = 0.5;
  const SimplifyResult ra = simplify(&a, options), rb = simplify(&b, options);
  REQUIRE(ra.status.ok());
  REQUIRE(rb.status.ok());
  // The engine saw the same mesh: the same collapses, the same surface.
  CHECK(rb.collapses == ra.collapses);
  CHECK(rb.finalFaces == ra.finalFaces);
  CHECK(b.positions == a.positions);
  CHECK(nonManifoldHalfEdges(b) == 0);
  // Faces that came from flipped input faces (by their flag) are written reversed against the rest.
  size_t reversed = 0;
  for (uint8_t f : b.faceFlipped) reversed += f;
  CHECK(reversed > 0);
  IndexedMesh outA, outB;
  toIndexedMesh(a, &outA);
  toIndexedMesh(b, &outB);
  size_t differing = 0;
  for (size_t f = 0; 3 * f < outA.indices.size(); ++f)
    differing += outA.indices[3 * f + 1] != outB.indices[3 * f + 1];
  CHECK(differing == reversed);
}
