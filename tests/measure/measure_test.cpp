// Closed-form cases of the error measure (lodkit/measure.h) on hand-built unit squares.
#include "lodkit/measure.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

namespace lodkit {
namespace {

// The unit square in the plane z = height, as two triangles:
//
//   3 ------ 2      y
//   |      / |      ^
//   |    /   |      |
//   |  /     |      +--> x
//   0 ------ 1
//
// attributes: 4 × schema.totalWidth() floats, vertex order 0..3 (may be empty when the schema is).
IndexedMesh makeSquare(float height, const AttributeSchema& schema, std::vector<float> attributes) {
  IndexedMesh mesh;
  mesh.schema = schema;
  mesh.positions = {0, 0, height, 1, 0, height, 1, 1, height, 0, 1, height};
  mesh.attributes = std::move(attributes);
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

AttributeSchema schemaOf(std::initializer_list<AttributeGroup> groups) {
  AttributeSchema schema;
  schema.groups = groups;
  return schema;
}

MeasureOptions fewSamples(size_t samples = 20000) {
  MeasureOptions options;
  options.samples = samples;
  return options;
}

TEST_CASE("identical meshes measure zero") {
  // A bent strip (not planar, so closest points are not trivially above the sample) with colours and
  // normals that differ per vertex.
  IndexedMesh mesh;
  mesh.schema =
      schemaOf({makeAttributeGroup(AttributeKind::Color, 3), makeAttributeGroup(AttributeKind::Normal, 3)});
  mesh.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0.5f, 0, 1, 0.5f, 2, 0, 0.25f, 2, 1, 1};
  mesh.attributes = {0.1f, 0.2f, 0.3f, 0,    0, 1,    0.9f, 0.1f, 0.4f, 0,    0.6f,  0.8f,
                     0.5f, 0.5f, 0.5f, 0.6f, 0, 0.8f, 0.2f, 0.7f, 0.1f, 0,    -0.6f, 0.8f,
                     1,    1,    0,    1,    0, 0,    0,    0,    1,    0.8f, 0.6f,  0};
  mesh.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};

  const MeasureResult result = measureDeviation(mesh, mesh, fewSamples());
  REQUIRE(result.status.ok());
  CHECK(result.rmsDistance <= 1e-12);
  CHECK(result.maxDistance <= 1e-12);
  CHECK(result.hausdorffDistance <= 1e-12);
  REQUIRE(result.attributes.size() == 2);
  for (const AttributeDeviation& deviation : result.attributes) {
    CHECK(deviation.rms <= 1e-12);
    CHECK(deviation.max <= 1e-12);
    CHECK(deviation.meanAngleDegrees <= 1e-9);
  }
  CHECK(result.originalToSimplified.samples == 20000);
  CHECK(result.simplifiedToOriginal.samples == 20000);
}

TEST_CASE("a square against itself shifted by d along its normal measures d") {
  for (const float shift : {0.125f, 0.3f, 1e-3f}) {
    const double d = shift;  // the float the mesh holds
    const IndexedMesh original = makeSquare(0.0f, {}, {});
    const IndexedMesh shifted = makeSquare(shift, {}, {});
    const MeasureResult result = measureDeviation(original, shifted, fewSamples());
    REQUIRE(result.status.ok());
    CHECK(result.rmsDistance == doctest::Approx(d).epsilon(1e-9));
    CHECK(std::fabs(result.rmsDistance - d) <= 1e-9);
    CHECK(std::fabs(result.maxDistance - d) <= 1e-9);
    CHECK(std::fabs(result.hausdorffDistance - d) <= 1e-9);
    CHECK(std::fabs(result.originalToSimplified.max - d) <= 1e-9);
    CHECK(std::fabs(result.simplifiedToOriginal.rms - d) <= 1e-9);
    // The diagonal is the original's: √2, so the relative figures are d / √2.
    CHECK(std::fabs(result.diagonal - std::sqrt(2.0)) <= 1e-12);
    CHECK(std::fabs(result.relativeRmsDistance - d / std::sqrt(2.0)) <= 1e-9);
    CHECK(std::fabs(result.relativeMaxDistance - d / std::sqrt(2.0)) <= 1e-9);
  }
}

TEST_CASE("a colour offset by c on every vertex measures |c|") {
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  // Colours and offset are multiples of 1/64, so every sum is exact in float and the offset colours
  // differ from the originals by exactly c = (0.125, 0.25, 0.0625), |c| = √0.08203125 ≈ 0.2864.
  const std::vector<float> colours = {0.125f, 0.25f, 0.375f, 0.5f,  0.25f,  0.125f,
                                      0.75f,  0.5f,  0.0f,   0.25f, 0.375f, 0.5f};
  const float offset[3] = {0.125f, 0.25f, 0.0625f};
  std::vector<float> shifted = colours;
  for (size_t i = 0; i < shifted.size(); ++i) shifted[i] += offset[i % 3];
  const double expected = std::sqrt(0.125 * 0.125 + 0.25 * 0.25 + 0.0625 * 0.0625);

  const MeasureResult result =
      measureDeviation(makeSquare(0.0f, schema, colours), makeSquare(0.0f, schema, shifted), fewSamples());
  REQUIRE(result.status.ok());
  CHECK(result.rmsDistance <= 1e-12);
  REQUIRE(result.attributes.size() == 1);
  CHECK(result.attributes[0].kind == AttributeKind::Color);
  CHECK(result.attributes[0].width == 3);
  CHECK(std::fabs(result.attributes[0].rms - expected) <= 1e-9);
  CHECK(std::fabs(result.attributes[0].max - expected) <= 1e-9);
  CHECK(result.attributes[0].meanAngleDegrees == 0.0);
}

TEST_CASE("a normal field rotated by a known angle measures that angle") {
  // Rotating every vertex normal by the same R rotates every interpolated normal by R too
  // (R Σ wᵢnᵢ = Σ wᵢ R nᵢ, and R keeps lengths). With all normals in the yz plane and R a rotation by
  // θ about x, each interpolated normal is perpendicular to the axis, so after renormalizing each pair
  // is exactly θ apart and |n − Rn| = 2 sin(θ/2) everywhere. The floats hold the normals to ~6e-8.
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Normal, 3)});
  std::vector<float> normals;
  for (int vertex = 0; vertex < 4; ++vertex) {
    const double tilt = 0.4 * vertex - 0.5;
    normals.push_back(0.0f);
    normals.push_back(static_cast<float>(std::sin(tilt)));
    normals.push_back(static_cast<float>(std::cos(tilt)));
  }
  for (const double degrees : {5.0, 30.0, 90.0, 150.0}) {
    const double angle = degrees / 57.295779513082320876798154814105;
    // Rotation about the x axis.
    std::vector<float> rotated(normals.size());
    for (int vertex = 0; vertex < 4; ++vertex) {
      const double x = normals[3 * vertex], y = normals[3 * vertex + 1], z = normals[3 * vertex + 2];
      rotated[3 * vertex] = static_cast<float>(x);
      rotated[3 * vertex + 1] = static_cast<float>(std::cos(angle) * y - std::sin(angle) * z);
      rotated[3 * vertex + 2] = static_cast<float>(std::sin(angle) * y + std::cos(angle) * z);
    }
    const MeasureResult result =
        measureDeviation(makeSquare(0.0f, schema, normals), makeSquare(0.0f, schema, rotated), fewSamples());
    REQUIRE(result.status.ok());
    REQUIRE(result.attributes.size() == 1);
    const AttributeDeviation& deviation = result.attributes[0];
    CHECK(deviation.kind == AttributeKind::Normal);
    CHECK(std::fabs(deviation.meanAngleDegrees - degrees) <= 1e-4);
    CHECK(std::fabs(deviation.maxAngleDegrees - degrees) <= 1e-4);
    CHECK(std::fabs(deviation.rms - 2.0 * std::sin(angle / 2.0)) <= 1e-6);
    CHECK(std::fabs(deviation.max - 2.0 * std::sin(angle / 2.0)) <= 1e-6);
  }
}

TEST_CASE("normals are compared after renormalizing, tangents on xyz only") {
  // Normals scaled by 2 and tangents with an opposite handedness w are the same directions.
  const AttributeSchema schema =
      schemaOf({makeAttributeGroup(AttributeKind::Normal, 3), makeAttributeGroup(AttributeKind::Tangent, 4)});
  std::vector<float> a, b;
  for (int vertex = 0; vertex < 4; ++vertex) {
    const float n[3] = {0.6f, 0.0f, 0.8f};
    for (float value : n) a.push_back(value);
    for (float value : n) b.push_back(2.0f * value);
    a.insert(a.end(), {1.0f, 0.0f, 0.0f, 1.0f});
    b.insert(b.end(), {0.5f, 0.0f, 0.0f, -1.0f});
  }
  const MeasureResult result =
      measureDeviation(makeSquare(0.0f, schema, a), makeSquare(0.0f, schema, b), fewSamples());
  REQUIRE(result.status.ok());
  REQUIRE(result.attributes.size() == 2);
  for (const AttributeDeviation& deviation : result.attributes) {
    CHECK(deviation.rms <= 1e-12);
    CHECK(deviation.meanAngleDegrees <= 1e-9);
  }
  CHECK(result.attributes[1].kind == AttributeKind::Tangent);
  CHECK(result.attributes[1].width == 4);
}

TEST_CASE("a seam is respected: each face corner takes its own vertex's value") {
  // Two faces with a colour discontinuity along the diagonal 0–2: the lower face is black, the upper
  // white, on both meshes; vertices 0 and 2 are split (4, 5 are copies at the same positions).
  //   3 ------ 2/5
  //   | white / |
  //   |     /   |
  //   |   / black
  //   0/4 ----- 1
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Color, 1)});
  IndexedMesh mesh;
  mesh.schema = schema;
  mesh.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0};
  mesh.attributes = {0, 0, 0, 1, 1, 1};
  mesh.indices = {0, 1, 2, 4, 5, 3};
  const MeasureResult same = measureDeviation(mesh, mesh, fewSamples());
  REQUIRE(same.status.ok());
  CHECK(same.attributes[0].rms <= 1e-12);

  // Against a square whose colour is smooth (0 at the lower-right corner 1, 1 at the upper-left
  // corner 3, ½ along the diagonal) every point differs by the smooth field's distance to 0 or 1.
  IndexedMesh smooth = makeSquare(0.0f, schema, {0.5f, 0.0f, 0.5f, 1.0f});
  const MeasureResult seam = measureDeviation(mesh, smooth, fewSamples(200000));
  REQUIRE(seam.status.ok());
  // The smooth field is ½ + ½(y − x). On the lower face the seam mesh says 0, so the deviation is
  // ½(1 − s) with s = x − y; uniform by area, s has density 2(1 − s) on [0, 1] (the chord x − y = s is
  // (1 − s) long). Mean square ∫₀¹ ¼(1 − s)² · 2(1 − s) ds = 1/8; the upper face mirrors it. Max → ½.
  CHECK(seam.attributes[0].rms == doctest::Approx(std::sqrt(1.0 / 8.0)).epsilon(0.01));
  CHECK(seam.attributes[0].max <= 0.5 + 1e-12);
  CHECK(seam.attributes[0].max >= 0.49);
}

TEST_CASE("one-sided distances: a square against its left half") {
  // Points of the square with x > ½ are x − ½ from the half; the half is on the square.
  // Mean over the square of max(x − ½, 0)² = ∫₀^½ t² dt = 1/24.
  IndexedMesh half = makeSquare(0.0f, {}, {});
  half.positions = {0, 0, 0, 0.5f, 0, 0, 0.5f, 1, 0, 0, 1, 0};
  const MeasureResult result = measureDeviation(makeSquare(0.0f, {}, {}), half, fewSamples(400000));
  REQUIRE(result.status.ok());
  CHECK(result.originalToSimplified.rms == doctest::Approx(std::sqrt(1.0 / 24.0)).epsilon(0.005));
  CHECK(result.originalToSimplified.max <= 0.5);
  CHECK(result.originalToSimplified.max >= 0.499);
  CHECK(result.simplifiedToOriginal.rms <= 1e-12);
  CHECK(result.simplifiedToOriginal.max <= 1e-12);
  CHECK(result.hausdorffDistance == result.originalToSimplified.max);
  CHECK(result.rmsDistance == doctest::Approx(std::sqrt(1.0 / 48.0)).epsilon(0.005));
}

bool bitIdentical(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST_CASE("two runs with the same seed are bit-identical; another seed differs a little") {
  const AttributeSchema schema = schemaOf({makeAttributeGroup(AttributeKind::Normal, 3)});
  IndexedMesh original = makeSquare(0.0f, schema, {0, 0, 1, 0, 0.6f, 0.8f, 0.6f, 0, 0.8f, 0, 0, 1});
  IndexedMesh bent = makeSquare(0.0f, schema, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0.8f, 0, 0.6f});
  bent.positions[8] = 0.2f;  // lift corner 2

  const MeasureResult first = measureDeviation(original, bent, fewSamples(100000));
  const MeasureResult second = measureDeviation(original, bent, fewSamples(100000));
  REQUIRE(first.status.ok());
  CHECK(bitIdentical(first.rmsDistance, second.rmsDistance));
  CHECK(bitIdentical(first.maxDistance, second.maxDistance));
  CHECK(bitIdentical(first.originalToSimplified.rms, second.originalToSimplified.rms));
  CHECK(bitIdentical(first.simplifiedToOriginal.max, second.simplifiedToOriginal.max));
  CHECK(bitIdentical(first.attributes[0].rms, second.attributes[0].rms));
  CHECK(bitIdentical(first.attributes[0].meanAngleDegrees, second.attributes[0].meanAngleDegrees));

  MeasureOptions otherSeed = fewSamples(100000);
  otherSeed.seed = 2;
  const MeasureResult third = measureDeviation(original, bent, otherSeed);
  REQUIRE(third.status.ok());
  CHECK(!bitIdentical(first.rmsDistance, third.rmsDistance));
  CHECK(third.rmsDistance == doctest::Approx(first.rmsDistance).epsilon(0.02));
  CHECK(third.attributes[0].rms == doctest::Approx(first.attributes[0].rms).epsilon(0.02));
}

TEST_CASE("combined figures are exact functions of the one-sided ones, on random soups") {
  // Two unrelated soups of random triangles (a tiny LCG fills the cube [0, 1]³): nothing geometric
  // is known, but with equal sample counts rms² is the mean of the one-sided rms², the max is the
  // larger one-sided max, and every figure is finite.
  uint64_t state = 99;
  auto nextCoordinate = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(static_cast<double>(state >> 40) * 0x1.0p-24);
  };
  auto soup = [&](size_t faceCount) {
    IndexedMesh mesh;
    for (size_t corner = 0; corner < 3 * faceCount; ++corner) {
      for (int axis = 0; axis < 3; ++axis) mesh.positions.push_back(nextCoordinate());
      mesh.indices.push_back(static_cast<uint32_t>(corner));
    }
    return mesh;
  };
  const IndexedMesh a = soup(500);
  const IndexedMesh b = soup(300);
  const MeasureResult result = measureDeviation(a, b, fewSamples(50000));
  REQUIRE(result.status.ok());
  const double forward = result.originalToSimplified.rms;
  const double backward = result.simplifiedToOriginal.rms;
  CHECK(std::isfinite(result.rmsDistance));
  CHECK(result.rmsDistance > 0.0);
  CHECK(result.rmsDistance ==
        doctest::Approx(std::sqrt((forward * forward + backward * backward) / 2.0)).epsilon(1e-12));
  CHECK(result.maxDistance == std::max(result.originalToSimplified.max, result.simplifiedToOriginal.max));
  CHECK(result.hausdorffDistance == result.maxDistance);
  CHECK(result.originalToSimplified.rms <= result.originalToSimplified.max);
  CHECK(result.simplifiedToOriginal.rms <= result.simplifiedToOriginal.max);
  CHECK(result.relativeMaxDistance == result.maxDistance / result.diagonal);
}

TEST_CASE("schemas that differ are refused with a message naming the group") {
  const AttributeSchema colour = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  const AttributeSchema rgba = schemaOf({makeAttributeGroup(AttributeKind::Color, 4)});
  const AttributeSchema normal = schemaOf({makeAttributeGroup(AttributeKind::Normal, 3)});
  const IndexedMesh withColour = makeSquare(0.0f, colour, std::vector<float>(12, 0.5f));
  const IndexedMesh withRgba = makeSquare(0.0f, rgba, std::vector<float>(16, 0.5f));
  const IndexedMesh withNormal = makeSquare(0.0f, normal, std::vector<float>(12, 0.5f));
  const IndexedMesh bare = makeSquare(0.0f, {}, {});

  MeasureResult result = measureDeviation(withColour, withNormal, fewSamples());
  CHECK(result.status.code == StatusCode::InvalidArgument);
  CHECK(result.status.message.find("attribute group 0 is color×3 in the original mesh but normal×3") !=
        std::string::npos);
  result = measureDeviation(withColour, withRgba, fewSamples());
  CHECK(result.status.code == StatusCode::InvalidArgument);
  CHECK(result.status.message.find("color×4") != std::string::npos);
  result = measureDeviation(bare, withColour, fewSamples());
  CHECK(result.status.code == StatusCode::InvalidArgument);
  CHECK(result.status.message.find("original mesh has 0 attribute groups but the simplified mesh has 1") !=
        std::string::npos);

  // Bounds are not part of the comparison.
  IndexedMesh unbounded = withColour;
  unbounded.schema.groups[0].upperBound = 2.0f;
  CHECK(measureDeviation(withColour, unbounded, fewSamples()).status.ok());
}

TEST_CASE("bad input gets a status naming the mesh, array and element") {
  const IndexedMesh square = makeSquare(0.0f, {}, {});

  IndexedMesh empty;
  MeasureResult result = measureDeviation(empty, square, fewSamples());
  CHECK(result.status.code == StatusCode::EmptyMesh);
  CHECK(result.status.message == "original mesh: has no faces");
  result = measureDeviation(square, empty, fewSamples());
  CHECK(result.status.code == StatusCode::EmptyMesh);
  CHECK(result.status.message == "simplified mesh: has no faces");

  IndexedMesh flat = square;  // every corner on one line: zero area
  flat.positions = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
  result = measureDeviation(square, flat, fewSamples());
  CHECK(result.status.code == StatusCode::EmptyMesh);
  CHECK(result.status.message.find("simplified mesh: every face has zero area") == 0);

  IndexedMesh outOfRange = square;
  outOfRange.indices[4] = 9;
  result = measureDeviation(outOfRange, square, fewSamples());
  CHECK(result.status.code == StatusCode::IndexOutOfRange);
  CHECK(result.status.message == "original mesh: indices[4] = 9 but there are 4 vertices");

  IndexedMesh notFinite = square;
  notFinite.positions[7] = std::nanf("");
  result = measureDeviation(square, notFinite, fewSamples());
  CHECK(result.status.code == StatusCode::NonFinite);
  CHECK(result.status.message == "simplified mesh: positions[7] (vertex 2) is not finite");

  const AttributeSchema colour = schemaOf({makeAttributeGroup(AttributeKind::Color, 3)});
  IndexedMesh infiniteColour = makeSquare(0.0f, colour, std::vector<float>(12, 0.5f));
  infiniteColour.attributes[5] = INFINITY;
  result =
      measureDeviation(infiniteColour, makeSquare(0.0f, colour, std::vector<float>(12, 0.5f)), fewSamples());
  CHECK(result.status.code == StatusCode::NonFinite);
  CHECK(result.status.message == "original mesh: attributes[5] (vertex 1) is not finite");

  IndexedMesh shortAttributes = makeSquare(0.0f, colour, std::vector<float>(11, 0.5f));
  result = measureDeviation(shortAttributes, shortAttributes, fewSamples());
  CHECK(result.status.code == StatusCode::SizeMismatch);
  CHECK(result.status.message.find("original mesh: attributes has 11 floats but 4 vertices") == 0);

  IndexedMesh oddIndices = square;
  oddIndices.indices.pop_back();
  result = measureDeviation(square, oddIndices, fewSamples());
  CHECK(result.status.code == StatusCode::SizeMismatch);

  IndexedMesh oddPositions = square;
  oddPositions.positions.pop_back();
  result = measureDeviation(oddPositions, square, fewSamples());
  CHECK(result.status.code == StatusCode::SizeMismatch);

  result = measureDeviation(square, square, fewSamples(0));
  CHECK(result.status.code == StatusCode::InvalidArgument);
}

TEST_CASE("zero-area faces are never sampled but can be projected on") {
  // The square plus a zero-area face (3, 4, 4') whose corners 4 and 4' coincide above the top edge:
  // it is a segment rising out of the plane. It is never sampled, so the square-with-segment measures
  // 0 against the square both ways, and projections onto it must not break.
  IndexedMesh withSliver = makeSquare(0.0f, {}, {});
  withSliver.positions.insert(withSliver.positions.end(), {0.5f, 1, 0.5f, 0.5f, 1, 0.5f});
  withSliver.indices.insert(withSliver.indices.end(), {3, 4, 5});
  const MeasureResult result = measureDeviation(withSliver, makeSquare(0.0f, {}, {}), fewSamples());
  REQUIRE(result.status.ok());
  CHECK(result.maxDistance <= 1e-12);
  const MeasureResult reverse = measureDeviation(makeSquare(0.0f, {}, {}), withSliver, fewSamples());
  REQUIRE(reverse.status.ok());
  CHECK(reverse.maxDistance <= 1e-12);
}

}  // namespace
}  // namespace lodkit
