// Property tests of the error measure on the real bunny (../shared/data/meshes/bunny00.off).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "lodkit/measure.h"
#include "mesh_files.h"
#include "shared_data.h"
#include "test_meshes.h"

namespace lodkit {
namespace {

TEST_CASE("bunny displaced along its normals by delta measures about delta, never more") {
  IndexedMesh bunny;
  if (!lodkit::test::readSharedMesh("meshes/bunny00.off", &bunny)) return;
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
  IndexedMesh bunny;
  if (!lodkit::test::readSharedMesh("meshes/bunny00.off", &bunny)) return;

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

TEST_CASE("swapping the meshes gives the same figures within sampling noise") {
  IndexedMesh bunny;
  if (!lodkit::test::readSharedMesh("meshes/bunny00.off", &bunny)) return;

  // Each vertex moved along its normal by its own amount in [0, 2δ) (a fixed pseudo-random sequence),
  // so the two one-sided distributions differ and neither is trivial.
  MeasureOptions options;
  options.samples = 300000;
  const double delta = 1e-3 * measureDeviation(bunny, bunny, options).diagonal;
  const std::vector<double> normals = lodkit::test::vertexNormals(bunny);
  IndexedMesh bumpy = bunny;
  uint64_t state = 12345;
  for (size_t vertex = 0; vertex < bunny.vertexCount(); ++vertex) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
    const double amount = 2.0 * delta * static_cast<double>(state >> 11) * 0x1.0p-53;
    for (int axis = 0; axis < 3; ++axis)
      bumpy.positions[3 * vertex + axis] += static_cast<float>(amount * normals[3 * vertex + axis]);
  }

  const MeasureResult forward = measureDeviation(bunny, bumpy, options);
  const MeasureResult backward = measureDeviation(bumpy, bunny, options);
  REQUIRE(forward.status.ok());
  REQUIRE(backward.status.ok());
  // Independent samples of the same two distributions: σ of an rms estimate from 3·10⁵ samples of a
  // spread-out distribution is well under 0.5 %.
  CHECK(backward.rmsDistance == doctest::Approx(forward.rmsDistance).epsilon(0.01));
  CHECK(backward.simplifiedToOriginal.rms == doctest::Approx(forward.originalToSimplified.rms).epsilon(0.01));
  CHECK(backward.originalToSimplified.rms == doctest::Approx(forward.simplifiedToOriginal.rms).epsilon(0.01));
  CHECK(forward.maxDistance <= 2.0 * delta * (1.0 + 1e-6));
  CHECK(backward.maxDistance <= 2.0 * delta * (1.0 + 1e-6));
}

}  // namespace
}  // namespace lodkit
