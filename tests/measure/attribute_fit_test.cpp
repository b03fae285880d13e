// The final attribute fit (lodkit/attribute_fit.h): closed-form cases on squares, and properties on the
// bunny simplified to 10 %.
#include "lodkit/attribute_fit.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "lodkit/simplify.h"
#include "shared_data.h"
#include "test_meshes.h"

namespace lodkit {
namespace {

AttributeSchema schemaOf(std::initializer_list<AttributeGroup> groups) {
  AttributeSchema schema;
  schema.groups = groups;
  return schema;
}

// The square [x0, x0 + 1] × [0, 1] in the plane z = 0 as an n × n grid of quads, two triangles each;
// every vertex's attributes from value(x, y, out).
template <class Value>
void appendGrid(float x0, int n, const AttributeSchema& schema, Value value, IndexedMesh* mesh) {
  mesh->schema = schema;
  const uint32_t base = static_cast<uint32_t>(mesh->vertexCount());
  const uint32_t width = schema.totalWidth();
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float x = x0 + float(i) / float(n), y = float(j) / float(n);
      mesh->positions.insert(mesh->positions.end(), {x, y, 0.0f});
      std::vector<float> values(width);
      value(x, y, values.data());
      mesh->attributes.insert(mesh->attributes.end(), values.begin(), values.end());
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const uint32_t a = base + uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1) + 1,
                     d = a + uint32_t(n + 1);
      mesh->indices.insert(mesh->indices.end(), {a, b, c, a, c, d});
    }
  }
}

const float* attributesOf(const IndexedMesh& mesh, size_t vertex) {
  return &mesh.attributes[vertex * mesh.schema.totalWidth()];
}

// The colour (x, y, 0.5): linear, so a mesh of any triangles on the square represents it exactly.
void linearColour(float x, float y, float* out) {
  out[0] = x;
  out[1] = y;
  out[2] = 0.5f;
}

TEST_CASE("a linear colour field is recovered exactly on two triangles") {
  //   3 ------ 2     the simplified square, every corner grey (0.5, 0.5, 0.5); the original is a
  //   |      / |     16 × 16 grid carrying colour (x, y, 0.5). Each point of the simplified square is
  //   |    /   |     its own closest point on the original, where the colour is linear: the least-
  //   0 ------ 1     squares fit is the field itself, (x, y, 0.5) at each corner.
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  IndexedMesh original, simplified;
  appendGrid(0.0f, 16, schema, linearColour, &original);
  appendGrid(
      0.0f, 1, schema, [](float, float, float* out) { out[0] = out[1] = out[2] = 0.5f; }, &simplified);
  const std::vector<float> positions = simplified.positions;
  const std::vector<uint32_t> indices = simplified.indices;

  const AttributeFitResult result = fitAttributes(original, &simplified, AttributeFitOptions());
  REQUIRE(result.status.ok());
  CHECK(result.fittedVertices == 4);
  CHECK(result.pointsPerFace == 64);  // 2 faces: the 20,000-point floor asks for the largest rule
  CHECK(result.points == 128);
  for (size_t v = 0; v < 4; ++v) {
    float expected[3];
    linearColour(simplified.positions[3 * v], simplified.positions[3 * v + 1], expected);
    for (int k = 0; k < 3; ++k)
      CHECK(attributesOf(simplified, v)[k] == doctest::Approx(expected[k]).epsilon(1e-5));
  }
  CHECK(result.rmsBefore[0] > 0.2);
  CHECK(result.rmsAfter[0] < 1e-5);
  CHECK(simplified.positions == positions);
  CHECK(simplified.indices == indices);
}

TEST_CASE("the smallest rule is 3 points per face; others round to n² up to 64") {
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  IndexedMesh original;
  appendGrid(0.0f, 8, schema, linearColour, &original);
  for (const auto& [asked, used] : {std::pair<unsigned, unsigned>{1, 3}, {3, 3}, {5, 4}, {7, 9}, {200, 64}}) {
    IndexedMesh simplified;
    appendGrid(0.0f, 2, schema, linearColour, &simplified);
    AttributeFitOptions options;
    options.pointsPerFace = asked;
    const AttributeFitResult result = fitAttributes(original, &simplified, options);
    REQUIRE(result.status.ok());
    CHECK(result.pointsPerFace == used);
    CHECK(result.points == 8 * used);
  }
}

TEST_CASE("a seam's two sides are fitted separately") {
  //   left square: colour 0         right square: colour 1
  //   +--------+ +--------+        The simplified mesh has the same seam: the vertices at x = 1 are two
  //   |        | |        |        wedges each, one per side. Starting from grey everywhere, each side
  //   +--------+ +--------+        must come back to its own colour — none bleeds across.
  //   0       1 1         2
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Color, 1)});
  auto black = [](float, float, float* out) { out[0] = 0.0f; };
  auto white = [](float, float, float* out) { out[0] = 1.0f; };
  auto grey = [](float, float, float* out) { out[0] = 0.5f; };
  IndexedMesh original, simplified;
  appendGrid(0.0f, 8, schema, black, &original);
  appendGrid(1.0f, 8, schema, white, &original);
  appendGrid(0.0f, 1, schema, grey, &simplified);
  appendGrid(1.0f, 1, schema, grey, &simplified);
  const AttributeFitResult result = fitAttributes(original, &simplified, AttributeFitOptions());
  REQUIRE(result.status.ok());
  for (size_t v = 0; v < 8; ++v) {
    const float expected = v < 4 ? 0.0f : 1.0f;
    CHECK(attributesOf(simplified, v)[0] == doctest::Approx(expected).epsilon(1e-5));
  }
}

TEST_CASE("normals come back unit length, tangent w and unselected groups keep every bit") {
  // Original normals lean towards −x on the left and +x on the right: n ∝ (x − 0.5, 0, 1).
  const AttributeSchema schema =
      schemaOf({makeAttributeGroup(AttributeKind::Normal, 3), makeAttributeGroup(AttributeKind::Tangent, 4),
                makeAttributeGroup(AttributeKind::Texcoord, 2)});
  auto field = [](float x, float y, float* out) {
    const float length = std::sqrt((x - 0.5f) * (x - 0.5f) + 1.0f);
    const float values[9] = {(x - 0.5f) / length, 0.0f, 1.0f / length, 0.0f, 1.0f, 0.0f, -1.0f, x, y};
    std::memcpy(out, values, sizeof values);
  };
  auto flat = [](float x, float y, float* out) {
    const float values[9] = {0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, -1.0f, 0.25f * x, 0.25f * y};
    std::memcpy(out, values, sizeof values);
  };
  IndexedMesh original, simplified;
  appendGrid(0.0f, 16, schema, field, &original);
  appendGrid(0.0f, 1, schema, flat, &simplified);
  const IndexedMesh before = simplified;
  AttributeFitOptions options;
  options.fitGroups = {1, 1, 0};
  const AttributeFitResult result = fitAttributes(original, &simplified, options);
  REQUIRE(result.status.ok());
  CHECK(result.rmsAfter[2] == 0.0);
  for (size_t v = 0; v < 4; ++v) {
    const float* normal = attributesOf(simplified, v);
    CHECK(std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]) ==
          doctest::Approx(1.0).epsilon(1e-6));
    CHECK((simplified.positions[3 * v] < 0.5f ? normal[0] < -0.3f : normal[0] > 0.3f));
    const float* tangent = normal + 3;
    CHECK(std::sqrt(tangent[0] * tangent[0] + tangent[1] * tangent[1] + tangent[2] * tangent[2]) ==
          doctest::Approx(1.0).epsilon(1e-6));
    CHECK(tangent[1] > 0.99f);  // the original's tangent is +y everywhere
    CHECK(tangent[3] == -1.0f);
    CHECK(std::memcmp(tangent + 4, attributesOf(before, v) + 7, 2 * sizeof(float)) == 0);
  }
}

TEST_CASE("bad fit arguments are refused and leave the mesh as it was; a mesh without area is kept") {
  const AttributeSchema colour = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  IndexedMesh original, simplified;
  appendGrid(0.0f, 4, colour, linearColour, &original);
  appendGrid(0.0f, 1, colour, linearColour, &simplified);
  const IndexedMesh before = simplified;
  AttributeFitOptions options;
  options.fitGroups = {1, 1};
  AttributeFitResult result = fitAttributes(original, &simplified, options);
  CHECK(result.status.code == StatusCode::SizeMismatch);
  CHECK(result.status.message.find("fitGroups has 2 entries") != std::string::npos);

  IndexedMesh other = simplified;
  other.schema = schemaOf({makeAttributeGroup(AttributeKind::Texcoord, 3)});
  result = fitAttributes(original, &other, AttributeFitOptions());
  CHECK(result.status.code == StatusCode::InvalidArgument);

  IndexedMesh flat = simplified;  // every corner on one point: no surface, nothing to fit, no error
  for (size_t i = 3; i < flat.positions.size(); ++i) flat.positions[i] = flat.positions[i % 3];
  result = fitAttributes(original, &flat, AttributeFitOptions());
  CHECK(result.status.ok());
  CHECK(result.fittedVertices == 0);
  CHECK(flat.attributes == before.attributes);

  simplified.indices[1] = 99;
  result = fitAttributes(original, &simplified, AttributeFitOptions());
  CHECK(result.status.code == StatusCode::IndexOutOfRange);
  simplified.indices[1] = before.indices[1];
  CHECK(simplified.attributes == before.attributes);
}

// The bunny with area-weighted vertex normals, simplified to 10 % by the default scheme.
void simplifiedBunny(IndexedMesh* original, IndexedMesh* simplified) {
  REQUIRE(test::readSharedMesh("meshes/bunny00.off", original));
  original->schema = schemaOf({makeAttributeGroup(AttributeKind::Normal, 3)});
  const std::vector<double> normals = test::vertexNormals(*original);
  original->attributes.assign(normals.begin(), normals.end());
  WedgeMesh wedges;
  REQUIRE(buildWedgeMesh(viewOf(*original), WeldOptions(), &wedges, nullptr).ok());
  SimplifyOptions options;
  options.targetRatio = 0.1;
  REQUIRE(simplify(&wedges, options).status.ok());
  toIndexedMesh(wedges, simplified);
}

TEST_CASE("bunny at 10 %: the fit lowers the measured normal error, on any number of threads alike") {
  IndexedMesh original, placed;
  simplifiedBunny(&original, &placed);
  IndexedMesh oneThread = placed, manyThreads = placed;
  AttributeFitOptions options;
  options.threads = 1;
  const AttributeFitResult fitted = fitAttributes(original, &oneThread, options);
  REQUIRE(fitted.status.ok());
  options.threads = 4;
  REQUIRE(fitAttributes(original, &manyThreads, options).status.ok());
  CHECK(std::memcmp(oneThread.attributes.data(), manyThreads.attributes.data(),
                    oneThread.attributes.size() * sizeof(float)) == 0);
  CHECK(fitted.fittedVertices == placed.vertexCount());
  CHECK(fitted.pointsPerFace == 3);
  CHECK(fitted.iterations < 3 * 100);  // a mass matrix: tens of iterations per float
  CHECK(fitted.rmsAfter[0] < fitted.rmsBefore[0]);

  // Judged by the error measure on its own samples (another seed than the fit's points).
  MeasureOptions measure;
  measure.samples = 100'000;
  const MeasureResult before = measureDeviation(original, placed, measure);
  const MeasureResult after = measureDeviation(original, oneThread, measure);
  REQUIRE(before.status.ok());
  REQUIRE(after.status.ok());
  MESSAGE("normal rms " << before.attributes[0].rms << " -> " << after.attributes[0].rms);
  CHECK(after.attributes[0].rms < 0.97 * before.attributes[0].rms);
  CHECK(after.rmsDistance == before.rmsDistance);  // positions untouched
}

}  // namespace
}  // namespace lodkit
