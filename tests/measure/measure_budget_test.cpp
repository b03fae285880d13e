// The measure's work bound (core/src/measure.cpp, affordableSamples): a direction whose closest-point
// queries are dear (slivers sharing one vertex, which no bounding box separates) is sampled less and
// says so; ordinary meshes keep every sample asked for.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lodkit/measure.h"
#include "shared_data.h"

namespace lodkit {
namespace {

// A flat TRIANGLE_FAN of `faces` slivers around the origin, over 0.9 of the unit disc, at height z.
IndexedMesh flatFan(uint32_t faces, float z) {
  IndexedMesh mesh;
  const double pi = 3.14159265358979323846;
  mesh.positions = {0.0f, 0.0f, z};
  for (uint32_t i = 0; i <= faces; ++i) {
    const double a = 1.8 * pi * i / faces;
    mesh.positions.insert(mesh.positions.end(), {float(std::cos(a)), float(std::sin(a)), z});
  }
  for (uint32_t i = 0; i < faces; ++i) mesh.indices.insert(mesh.indices.end(), {0u, 1 + i, 2 + i});
  return mesh;
}

TEST_CASE("a 20,000-sliver fan is measured with fewer samples, said in the counts, and still exactly") {
  // Every point of the fan is exactly d below the lifted fan and the other way round.
  const double d = 0.01;
  const IndexedMesh fan = flatFan(20000, 0.0f), lifted = flatFan(20000, float(d));
  MeasureOptions options;
  options.samples = 20000;
  const MeasureResult result = measureDeviation(fan, lifted, options);
  REQUIRE(result.status.ok());
  MESSAGE("samples: " << result.originalToSimplified.samples << " and " << result.simplifiedToOriginal.samples
                      << " of 20000");
  for (const OneSidedDistance& side : {result.originalToSimplified, result.simplifiedToOriginal}) {
    CHECK(side.samples < 20000 / 4);
    CHECK(side.samples >= 64);
    CHECK(side.rms == doctest::Approx(float(d)).epsilon(1e-6));
  }
  CHECK(result.rmsDistance == doctest::Approx(float(d)).epsilon(1e-6));
}

TEST_CASE("directions sampled unequally weigh half each") {
  // A triangle under the fan: its points are dear to project on the fan, the fan's cheap to project on it.
  const IndexedMesh fan = flatFan(20000, 0.0f);
  IndexedMesh triangle;
  triangle.positions = {-1.0f, -1.0f, -0.1f, 1.0f, -1.0f, -0.1f, 0.0f, 1.0f, -0.1f};
  triangle.indices = {0, 1, 2};
  MeasureOptions options;
  options.samples = 20000;
  const MeasureResult result = measureDeviation(triangle, fan, options);
  REQUIRE(result.status.ok());
  const OneSidedDistance &forward = result.originalToSimplified, &backward = result.simplifiedToOriginal;
  CHECK(forward.samples < 20000 / 4);
  CHECK(backward.samples == 20000);
  const double combined = std::sqrt(0.5 * (forward.rms * forward.rms + backward.rms * backward.rms));
  CHECK(result.rmsDistance == doctest::Approx(combined).epsilon(1e-12));
  CHECK(result.maxDistance == std::max(forward.max, backward.max));
}

TEST_CASE("ordinary meshes keep every sample asked for (bunny00 against itself)") {
  IndexedMesh bunny;
  REQUIRE(test::readSharedMesh("meshes/bunny00.off", &bunny));
  MeasureOptions options;
  options.samples = 50000;
  const MeasureResult result = measureDeviation(bunny, bunny, options);
  REQUIRE(result.status.ok());
  CHECK(result.originalToSimplified.samples == 50000);
  CHECK(result.simplifiedToOriginal.samples == 50000);
}

}  // namespace
}  // namespace lodkit
