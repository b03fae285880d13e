// Placement and the properties it promises: linear fields reproduced, volume kept, boundaries kept,
// runs bit-identical.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lodkit/simplify.h"
#include "mesh_builders.h"

using namespace lodkit;

namespace {

WedgeMesh build(const test::OwnedMesh& input) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
  return mesh;
}

// Signed area of a mesh in the z = 0 plane (counter-clockwise faces count positive).
double planarArea(const WedgeMesh& mesh) {
  double area = 0.0;
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const double* a = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f))];
    const double* b = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f + 1))];
    const double* c = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f + 2))];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return area;
}

double enclosedVolume(const WedgeMesh& mesh) {
  double volume = 0.0;
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f + k))];
    volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) - p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
               p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
              6.0;
  }
  return volume;
}

float linearColour(float x, float y, int channel) { return 0.2f + 0.3f * x + 0.1f * float(channel) * y; }

}  // namespace

TEST_CASE("on a plane with a linear attribute field, collapses reproduce the field exactly") {
  test::OwnedMesh grid = test::makeGrid(12, 3, [](float x, float y, float* c) {
    for (int k = 0; k < 3; ++k) c[k] = linearColour(x, y, k);
  });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  for (bool memoryless : {false, true}) {
    WedgeMesh mesh = build(grid);
    SimplifyOptions options;
    options.memoryless = memoryless;
    options.targetFaces = 40;
    const SimplifyResult result = simplify(&mesh, options);
    REQUIRE(result.status.ok());
    CHECK(result.finalFaces <= 40);
    CHECK(result.maxError < 1e-6);
    for (size_t w = 0; w < mesh.wedgeCount(); ++w) {
      const double* p = &mesh.positions[3 * size_t(mesh.wedgeVertex[w])];
      CHECK(std::fabs(p[2]) < 1e-9);  // still on the plane
      for (int k = 0; k < 3; ++k)
        CHECK(mesh.wedgeAttributes[3 * w + k] == doctest::Approx(linearColour(float(p[0]), float(p[1]), k)).epsilon(1e-5));
    }
  }
}

TEST_CASE("each volume-preserving collapse keeps the enclosed volume to 1e-9") {
  const test::OwnedMesh sphere = test::makeSphere(12, 16, 1.0f, true);
  WedgeMesh mesh = build(sphere);
  const size_t initial = mesh.faceCount();
  for (size_t target = initial - 2; target >= initial - 60; target -= 2) {
    const double before = enclosedVolume(mesh);
    SimplifyOptions options;
    options.targetFaces = target;
    const SimplifyResult result = simplify(&mesh, options);
    REQUIRE(result.status.ok());
    REQUIRE(result.collapses == 1);
    CHECK(std::fabs(enclosedVolume(mesh) - before) < 1e-9 * before);
  }
}

TEST_CASE("without volume preservation the same collapses shrink the sphere") {
  const test::OwnedMesh sphere = test::makeSphere(12, 16, 1.0f, true);
  WedgeMesh kept = build(sphere), free = build(sphere);
  SimplifyOptions options;
  options.targetFaces = 60;
  const double volume = enclosedVolume(kept);
  REQUIRE(simplify(&kept, options).status.ok());
  options.preserveVolume = false;
  REQUIRE(simplify(&free, options).status.ok());
  CHECK(std::fabs(enclosedVolume(kept) - volume) < std::fabs(enclosedVolume(free) - volume));
}

// Memory-based too: a border vertex with only the two dying faces keeps its accumulated quadric in the
// cost (collapse_engine.h); before that fix the memory-based grid lost its corners.
TEST_CASE("a boundary keeps its shape, memoryless and memory-based, with every metric") {
  const test::OwnedMesh grid = test::makeGrid(16, 0, [](float, float, float*) {});
  for (bool memoryless : {true, false})
    for (Metric metric : {Metric::Hoppe99, Metric::GH98, Metric::GH97}) {
      CAPTURE(memoryless);
      CAPTURE(int(metric));
      WedgeMesh mesh = build(grid);
      SimplifyOptions options;
      options.targetFaces = 24;
      options.memoryless = memoryless;
      options.metric = metric;
      const SimplifyResult result = simplify(&mesh, options);
      REQUIRE(result.status.ok());
      CHECK(result.finalFaces <= 24);
      CHECK(planarArea(mesh) == doctest::Approx(1.0).epsilon(1e-9));  // the unit square, still exactly covered
      for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const double x = mesh.positions[3 * v], y = mesh.positions[3 * v + 1];
        CHECK(x >= -1e-12);
        CHECK(x <= 1 + 1e-12);
        CHECK(y >= -1e-12);
        CHECK(y <= 1 + 1e-12);
      }
    }
}

// keepStraightBorders: under a colour weight of 1 (the Table 2 setting) the soft boundary quadric alone
// lets border vertices drift inwards off the square's outline; with the rule the simplified mesh still
// covers the square exactly and keeps its four corners.
TEST_CASE("straight borders keep their line under a large attribute weight") {
  test::OwnedMesh grid = test::makeGrid(24, 3, [](float x, float y, float* rgb) {
    rgb[0] = 0.5f + 0.5f * std::sin(17.0f * x) * std::cos(13.0f * y);
    rgb[1] = std::fabs(std::sin(23.0f * x * y));
    rgb[2] = x > 0.5f ? 1.0f : 0.0f;
  });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  auto hasCorner = [](const WedgeMesh& mesh, double cx, double cy) {
    for (size_t v = 0; v < mesh.vertexCount(); ++v)
      if (mesh.positions[3 * v] == cx && mesh.positions[3 * v + 1] == cy) return true;
    return false;
  };
  SimplifyOptions options;
  options.targetFaces = 120;
  options.attributeWeights = {1.0f};
  WedgeMesh kept = build(grid), soft = build(grid);
  REQUIRE(simplify(&kept, options).status.ok());
  options.keepStraightBorders = false;
  REQUIRE(simplify(&soft, options).status.ok());
  CHECK(planarArea(kept) == doctest::Approx(1.0).epsilon(1e-12));  // the outline is exactly the square's
  for (double cx : {0.0, 1.0})
    for (double cy : {0.0, 1.0}) CHECK(hasCorner(kept, cx, cy));
  CHECK(planarArea(soft) < 1.0 - 1e-3);  // the drift the rule removes
}

TEST_CASE("two runs are bit-identical") {
  test::OwnedMesh sphere = test::makeSphere(24, 32, 2.0f, true);
  for (size_t v = 0; v < sphere.positions.size() / 3; ++v)  // a non-trivial field to fit
    sphere.positions[3 * v] *= 1.0f + 0.1f * std::sin(float(v));
  for (Metric metric : {Metric::Hoppe99, Metric::GH98, Metric::GH97}) {
    WedgeMesh first = build(sphere), second = build(sphere);
    SimplifyOptions options;
    options.metric = metric;
    options.targetRatio = 0.2;
    REQUIRE(simplify(&first, options).status.ok());
    REQUIRE(simplify(&second, options).status.ok());
    REQUIRE(first.positions.size() == second.positions.size());
    CHECK(std::memcmp(first.positions.data(), second.positions.data(), first.positions.size() * sizeof(double)) == 0);
    CHECK(first.cornerWedge == second.cornerWedge);
    CHECK(std::memcmp(first.wedgeAttributes.data(), second.wedgeAttributes.data(),
                      first.wedgeAttributes.size() * sizeof(float)) == 0);
  }
}

TEST_CASE("progress is reported and cancellation leaves a valid, partly simplified mesh") {
  const test::OwnedMesh sphere = test::makeSphere(60, 80, 1.0f, true);
  WedgeMesh mesh = build(sphere);
  const size_t initial = mesh.faceCount();
  SimplifyOptions options;
  options.targetRatio = 0.05;
  int calls = 0;
  options.progress = [&](double fraction) {
    CHECK(fraction >= 0.0);
    CHECK(fraction <= 1.0);
    return ++calls < 2;
  };
  const SimplifyResult result = simplify(&mesh, options);
  CHECK(result.status.code == StatusCode::Cancelled);
  CHECK(calls == 2);
  CHECK(mesh.faceCount() < initial);
  CHECK(mesh.faceCount() > initial / 20);
  for (uint32_t wedge : mesh.cornerWedge) CHECK(wedge < mesh.wedgeCount());
}

TEST_CASE("bad options are refused with a message") {
  WedgeMesh mesh = build(test::makeSphere(6, 8, 1.0f, true));
  SimplifyOptions options;
  options.attributeWeights = {1.0f, 2.0f};
  SimplifyResult result = simplify(&mesh, options);
  CHECK(result.status.code == StatusCode::SizeMismatch);
  options.attributeWeights = {0.0f};
  options.metric = Metric::GH98;
  result = simplify(&mesh, options);
  CHECK(result.status.code == StatusCode::InvalidArgument);
  options = {};
  options.targetRatio = 2.0;
  CHECK(simplify(&mesh, options).status.code == StatusCode::InvalidArgument);
  CHECK(simplify(nullptr, {}).status.code == StatusCode::InvalidArgument);
}

TEST_CASE("with endpoint placement, attributes outside the cost change nothing") {
  // They enter no quadric (rules.quadricWidth stops at the last attribute in the cost), as the drop-in's
  // hidden vertex index relies on: the same collapses, positions and error with and without them.
  test::OwnedMesh plain = test::makeSphere(10, 14, 1.0f, true);
  test::OwnedMesh tagged = plain;
  tagged.attributes.clear();
  for (size_t v = 0; v < plain.positions.size() / 3; ++v) {
    tagged.attributes.insert(tagged.attributes.end(), plain.attributes.begin() + 3 * v,
                             plain.attributes.begin() + 3 * v + 3);
    tagged.attributes.insert(tagged.attributes.end(), {float(v), float(v % 7)});
  }
  tagged.schema.groups.push_back(makeAttributeGroup(AttributeKind::Generic, 2));
  SimplifyOptions options;
  options.placement = Placement::Endpoints;
  options.targetFaces = 60;
  SimplifyOptions taggedOptions = options;
  taggedOptions.attributeWeights = {defaultAttributeWeight(AttributeKind::Normal), 0.0f};
  WedgeMesh a = build(plain), b = build(tagged);
  const SimplifyResult ra = simplify(&a, options), rb = simplify(&b, taggedOptions);
  REQUIRE(ra.status.ok());
  REQUIRE(rb.status.ok());
  CHECK(ra.finalFaces == rb.finalFaces);
  CHECK(ra.maxError == rb.maxError);
  CHECK(a.positions == b.positions);
  std::vector<uint32_t> cornersA, cornersB;
  for (size_t c = 0; c < a.cornerWedge.size(); ++c) cornersA.push_back(a.cornerVertex(c));
  for (size_t c = 0; c < b.cornerWedge.size(); ++c) cornersB.push_back(b.cornerVertex(c));
  CHECK(cornersA == cornersB);
}
