// drop_in_parity_test.cpp — the drop-in against Debian's meshoptimizer 0.18 on the shared meshes, on the
// same call (same indices, positions, target index count and target error, options 0):
//   - the index buffer is valid and refers to the caller's vertices (no index out of range, no triangle
//     repeating a vertex);
//   - it reaches the target like meshoptimizer does: at most 5 % more triangles than meshopt_simplify
//     (or the target count itself, when meshoptimizer overshoots it);
//   - its measured geometric error (two-sided sampled distance, lodkit/measure.h) is no worse than
//     meshopt_simplify's, for lodkit_simplify and lodkit_simplifyWithAttributes without attributes
//     (the attribute comparison needs meshoptimizer 1.x: see capi_drop_in_figures and the README).
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "parity_support.h"
#include "shared_data.h"

namespace {

using lodkit::test::ParityRun;
using lodkit::test::Simplifier;

constexpr size_t kSamples = 200000;
constexpr float kUnboundedError = 1.0f;  // the whole extent: only the target count stops the simplifier

void checkMesh(const std::string& relative) {
  std::string path = lodkit::test::sharedData(relative);
  if (path.empty()) return;
  lodkit::test::CallerMesh mesh;
  std::string error;
  REQUIRE_MESSAGE(lodkit::test::loadCallerMesh(path, &mesh, &error), error);
  for (double ratio : {0.5, 0.1, 0.02}) {
    size_t target = size_t(double(mesh.indices.size() / 3) * ratio) * 3;
    ParityRun reference =
        runParity(mesh, Simplifier::MeshoptSimplify, target, kUnboundedError, 0.0f, kSamples);
    REQUIRE(reference.valid);
    for (Simplifier ours : {Simplifier::LodkitSimplify, Simplifier::LodkitSimplifyWithAttributes}) {
      ParityRun run = runParity(mesh, ours, target, kUnboundedError, 0.0f, kSamples);
      INFO(mesh.name << " ratio " << ratio << " " << std::string(simplifierName(ours)) << ": "
                     << run.triangles() << " triangles (meshopt " << reference.triangles() << "), rms "
                     << run.rmsDistance << " (meshopt " << reference.rmsDistance << "), max "
                     << run.maxDistance << " (meshopt " << reference.maxDistance << ")");
      CHECK(run.valid);
      // Reaching the target itself is never worse than meshoptimizer, which may overshoot it.
      CHECK(double(run.triangles()) <= std::max(double(target / 3), 1.05 * double(reference.triangles())));
      CHECK(run.rmsDistance <= reference.rmsDistance);
      CHECK(run.resultError >= 0.0f);
    }
  }
}

}  // namespace

TEST_CASE("drop-in parity: bunny") {
  checkMesh("meshes/bunny00.off");
}
TEST_CASE("drop-in parity: armadillo") {
  checkMesh("meshes/armadillo.off");
}
TEST_CASE("drop-in parity: fandisk (sharp creases)") {
  checkMesh("meshes/fandisk.off");
}
// Before the endpoint refinement (SimplifyOptions::refineEndpoints) cow at 1/50 measured 5 % more rms
// distance than meshopt_simplify (0.01049 vs 0.00996); with it 0.00816.
TEST_CASE("drop-in parity: cow") {
  checkMesh("meshes/cow.off");
}
TEST_CASE("drop-in parity: mesh with an open border") {
  checkMesh("meshes/mesh_with_border.off");
}
