// Property tests of the error measure on the real bunny (../shared/data/meshes/bunny00.off).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "lodkit/measure.h"
#include "off_reader.h"
#include "shared_data.h"
#include "test_meshes.h"

namespace lodkit {
namespace {

TEST_CASE("bunny displaced along its normals by delta measures about delta, never more") {
  const std::string path = lodkit::test::sharedData("meshes/bunny00.off");
  if (path.empty()) return;
  IndexedMesh bunny;
  REQUIRE(lodkit::test::readOff(path, &bunny));
  REQUIRE(bunny.indices.size() / 3 == 75408);

  MeasureOptions options;
  options.samples = 200000;
  const MeasureResult self = measureDeviation(bunny, bunny, options);
  REQUIRE(self.status.ok());
  CHECK(self.rmsDistance <= 1e-12);
  CHECK(self.maxDistance <= 1e-12);

  const std::vector<double> normals = lodkit::test::vertexNormals(bunny);
  for (const double fraction : {1e-4, 1e-3}) {
    const double delta = fraction * self.diagonal;
    IndexedMesh displaced = bunny;
    double largestMove = 0.0;  // what the floats actually hold
    for (size_t i = 0; i < displaced.positions.size(); ++i)
      displaced.positions[i] += float(delta * normals[i]);
    for (size_t vertex = 0; vertex < bunny.vertexCount(); ++vertex) {
      double move2 = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double move =
            double(displaced.positions[3 * vertex + axis]) - bunny.positions[3 * vertex + axis];
        move2 += move * move;
      }
      largestMove = std::max(largestMove, std::sqrt(move2));
    }

    const MeasureResult result = measureDeviation(bunny, displaced, options);
    REQUIRE(result.status.ok());
    MESSAGE("delta = " << delta << ": rms " << result.rmsDistance << " (" << result.rmsDistance / delta
                       << " delta), max " << result.maxDistance << " (" << result.maxDistance / delta
                       << " delta)");
    // Upper bound, exact: a point Σwᵢvᵢ' of a displaced face is |Σwᵢ(vᵢ' − vᵢ)| ≤ max|vᵢ' − vᵢ| from
    // the point Σwᵢvᵢ of the original face, and vice versa; the closest point can only be closer.
    CHECK(result.maxDistance <= largestMove * (1.0 + 1e-9));
    // Near delta: the offset surface is delta away wherever the surface is smooth on the scale of
    // delta; only where vertex normals of one face disagree strongly does it come closer.
    CHECK(result.rmsDistance >= 0.9 * delta);
    CHECK(result.rmsDistance <= delta * (1.0 + 1e-6));
    CHECK(result.relativeRmsDistance == doctest::Approx(result.rmsDistance / self.diagonal));
  }
}

TEST_CASE("reordering faces and vertices of the bunny changes nothing but the last bits") {
  const std::string path = lodkit::test::sharedData("meshes/bunny00.off");
  if (path.empty()) return;
  IndexedMesh bunny;
  REQUIRE(lodkit::test::readOff(path, &bunny));

  // Reverse the vertex order and rotate every face's corners (keeping orientation).
  IndexedMesh reordered = bunny;
  const uint32_t last = static_cast<uint32_t>(bunny.vertexCount() - 1);
  for (size_t vertex = 0; vertex <= last; ++vertex)
    for (int axis = 0; axis < 3; ++axis)
      reordered.positions[3 * (last - vertex) + axis] = bunny.positions[3 * vertex + axis];
  for (size_t face = 0; face < bunny.indices.size() / 3; ++face)
    for (int corner = 0; corner < 3; ++corner)
      reordered.indices[3 * face + corner] = last - bunny.indices[3 * face + (corner + 1) % 3];

  MeasureOptions options;
  options.samples = 100000;
  const MeasureResult result = measureDeviation(bunny, reordered, options);
  REQUIRE(result.status.ok());
  CHECK(result.maxDistance <= 1e-12);
}

}  // namespace
}  // namespace lodkit
