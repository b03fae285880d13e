// Large meshes are simplified in regions on every core (core/src/region_simplify.h): the same output for
// any thread count, targets reached, topology kept, quality as one whole-mesh run's.
#include <doctest/doctest.h>

#include <atomic>
#include <vector>

#include "collapse_engine.h"
#include "lodkit/measure.h"
#include "lodkit/simplify.h"
#include "jitter.h"
#include "mesh_builders.h"
#include "mesh_checks.h"
#include "region_simplify.h"

using namespace lodkit;

namespace {

// A closed sphere with normals, 2 × 320 × 340 ≈ 217,000 faces: above kRegionMinFaces; with a seed, its
// positions jittered (jitter.h).
WedgeMesh largeSphere(IndexedMesh* original, uint64_t seed = 0) {
  test::OwnedMesh sphere = test::makeSphere(320, 340, 1.0f, true);
  if (seed) test::jitterPositions(&sphere.positions, seed);
  original->schema = sphere.schema;
  original->positions = sphere.positions;
  original->attributes = sphere.attributes;
  original->indices = sphere.indices;
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(sphere.view(), {}, &mesh, nullptr).ok());
  REQUIRE(mesh.faceCount() >= detail::kRegionMinFaces);
  return mesh;
}

bool sameMesh(const WedgeMesh& a, const WedgeMesh& b) {
  return a.positions == b.positions && a.wedgeVertex == b.wedgeVertex &&
         a.wedgeAttributes == b.wedgeAttributes && a.wedgeSource == b.wedgeSource &&
         a.cornerWedge == b.cornerWedge && a.faceMaterial == b.faceMaterial;
}

}  // namespace

TEST_CASE("a large mesh takes the region path, with the same output on 1, 2 and 3 threads") {
  IndexedMesh original;
  const WedgeMesh input = largeSphere(&original);
  SimplifyOptions options;
  options.targetRatio = 0.01;
  CHECK(detail::usesRegions(input, options));
  std::vector<WedgeMesh> outputs;
  for (unsigned threads : {1u, 2u, 3u}) {
    WedgeMesh mesh = input;
    options.threads = threads;
    const SimplifyResult result = simplify(&mesh, options);
    REQUIRE(result.status.ok());
    CHECK(result.stopReason == StopReason::TargetReached);
    CHECK(mesh.faceCount() <= size_t(0.01 * double(input.faceCount()) + 0.5));
    outputs.push_back(std::move(mesh));
  }
  CHECK(sameMesh(outputs[0], outputs[1]));
  CHECK(sameMesh(outputs[0], outputs[2]));
}

TEST_CASE("the region path keeps a closed manifold closed and manifold, with no folds, at 1/10 and 1/100") {
  IndexedMesh original;
  const WedgeMesh input = largeSphere(&original);
  for (double ratio : {0.1, 0.01}) {
    CAPTURE(ratio);
    WedgeMesh mesh = input;
    SimplifyOptions options;
    options.targetRatio = ratio;
    REQUIRE(simplify(&mesh, options).status.ok());
    const test::Topology topology = test::topologyOf(mesh);
    CHECK(topology.boundaryEdges == 0);
    CHECK(topology.nonManifoldEdges == 0);
    CHECK(topology.foldedPairs == 0);
    const size_t target = size_t(std::llround(ratio * double(input.faceCount())));
    CHECK(mesh.faceCount() <= target);
    CHECK(mesh.faceCount() + 1 >= target);  // a collapse on a closed mesh removes two faces
  }
}

TEST_CASE("the region path's error is within 2 % of the whole-mesh path's (geometry and normals, 1/100)") {
  // Means over three jittered copies (jitter.h): on this symmetric sphere one run's normal error moves by
  // several per cent with roundoff alone (a change of summation order once moved it 6 %).
  double regionsGeometry = 0.0, wholeGeometry = 0.0, regionsNormals = 0.0, wholeNormals = 0.0;
  for (uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    IndexedMesh original;
    const WedgeMesh input = largeSphere(&original, seed);
    SimplifyOptions options;
    options.targetRatio = 0.01;
    WedgeMesh regions = input, whole = input;
    REQUIRE(simplify(&regions, options).status.ok());
    detail::SimplifyContext ctx;  // the whole-mesh path, by the stages runSimplification would run
    REQUIRE(detail::prepareSimplification(&whole, options, &ctx).ok());
    detail::collapseUntilTarget(ctx, detail::targetFaceCount(options, input.faceCount()));
    detail::finishSimplification(&ctx);
    REQUIRE(whole.faceCount() == regions.faceCount());
    MeasureOptions measure;
    measure.samples = 200000;
    IndexedMesh a, b;
    toIndexedMesh(regions, &a);
    toIndexedMesh(whole, &b);
    const MeasureResult byRegions = measureDeviation(original, a, measure),
                        byWhole = measureDeviation(original, b, measure);
    regionsGeometry += byRegions.relativeRmsDistance / 3;
    wholeGeometry += byWhole.relativeRmsDistance / 3;
    regionsNormals += byRegions.attributes[0].rms / 3;
    wholeNormals += byWhole.attributes[0].rms / 3;
  }
  MESSAGE("mean rms: regions " << regionsGeometry << ", whole " << wholeGeometry << "; normals "
                               << regionsNormals << ", " << wholeNormals);
  CHECK(regionsGeometry <= 1.02 * wholeGeometry);
  CHECK(regionsNormals <= 1.02 * wholeNormals);
}

TEST_CASE("the region path reports progress in order and stops when asked, leaving a valid mesh") {
  IndexedMesh original;
  const WedgeMesh input = largeSphere(&original);
  WedgeMesh mesh = input;
  SimplifyOptions options;
  options.targetRatio = 0.01;
  options.threads = 2;
  std::vector<double> fractions;
  options.progress = [&](double fraction) {  // called by one thread at a time
    fractions.push_back(fraction);
    return fraction < 0.5;
  };
  const SimplifyResult result = simplify(&mesh, options);
  CHECK(result.status.code == StatusCode::Cancelled);
  CHECK(result.stopReason == StopReason::Cancelled);
  REQUIRE(!fractions.empty());
  CHECK(fractions.back() >= 0.5);
  for (double f : fractions) CHECK((f >= 0.0 && f <= 1.0));
  CHECK(mesh.faceCount() < input.faceCount());
  CHECK(mesh.faceCount() > size_t(0.01 * double(input.faceCount())));
  const test::Topology topology = test::topologyOf(mesh);
  CHECK(topology.boundaryEdges == 0);
  CHECK(topology.nonManifoldEdges == 0);
}

TEST_CASE("the region path on geometry alone (no attributes: empty attribute arrays) reaches its target") {
  // Built with the checked core (_GLIBCXX_ASSERTIONS), this caught &attributes[w * m] on an empty vector.
  const test::OwnedMesh sphere = test::makeSphere(320, 340, 1.0f, false);
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(sphere.view(), {}, &mesh, nullptr).ok());
  REQUIRE(mesh.attributeWidth() == 0);
  SimplifyOptions options;
  options.targetRatio = 0.01;
  REQUIRE(detail::usesRegions(mesh, options));
  const size_t input = mesh.faceCount();
  const SimplifyResult result = simplify(&mesh, options);
  REQUIRE(result.status.ok());
  CHECK(result.stopReason == StopReason::TargetReached);
  CHECK(mesh.faceCount() <= size_t(std::llround(0.01 * double(input))));
  CHECK(test::topologyOf(mesh).boundaryEdges == 0);
}
