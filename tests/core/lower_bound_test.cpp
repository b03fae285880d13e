// Memoryless ranking files lowerBoundOfCost instead of an evaluation (collapse_engine.h). The order of
// collapses is that of eager evaluation only if the bound never exceeds the cost evaluateCandidate gives,
// so these check it on every live edge, again and again while a run collapses: never above the cost
// (beyond rounding), equal to it where nothing constrains the placement, absent where there is no cheap one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "collapse_engine.h"
#include "mesh_builders.h"
#include "mesh_files.h"
#include "shared_data.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

struct BoundCheck {
  size_t every = 1;      // check after every n-th collapse
  size_t edges = 0;      // live canonical edges seen
  size_t bounded = 0;    // of those, with a lower bound
  size_t above = 0;      // bounds above their edge's cost beyond rounding
  size_t unequal = 0;    // bounds of an unconstrained optimal placement that differ from its cost
  size_t vetoed = 0;     // bounds of edges the evaluation vetoes (a veto the flags should have shown)
};

// Rounding: both are sums of the same quadric's terms, ordered differently.
bool exceeds(double bound, double cost) { return bound > cost * (1.0 + 1e-9) + 1e-24; }

void checkEveryEdge(const SimplifyContext& ctx, BoundCheck* check) {
  Evaluation evaluation;
  for (uint32_t c = 0; c < ctx.conn.opposite.size(); ++c) {
    if (!ctx.conn.faceAlive[faceOf(c)] || canonicalHalfEdge(ctx.conn, c) != c) continue;
    ++check->edges;
    double bound;
    if (!lowerBoundOfCost(ctx, c, &bound)) continue;
    ++check->bounded;
    if (evaluateCandidate(ctx, c, &evaluation) != Veto::None) {
      ++check->vetoed;
      continue;
    }
    if (exceeds(bound, evaluation.cost)) ++check->above;
    const bool unconstrained = !ctx.setup.options.preserveVolume && ctx.setup.rules.m == 0 &&
                               evaluation.path == PlacementPath::Optimal;
    if (unconstrained && (exceeds(bound, evaluation.cost) || exceeds(evaluation.cost, bound))) ++check->unequal;
  }
}

void afterCollapse(const SimplifyContext& ctx, const Evaluation&, void* user) {
  BoundCheck* check = static_cast<BoundCheck*>(user);
  if (ctx.collapses % check->every == 0) checkEveryEdge(ctx, check);
}

BoundCheck runChecked(const WedgeMesh& input, const SimplifyOptions& options, size_t checks) {
  WedgeMesh mesh = input;
  SimplifyContext ctx;
  BoundCheck check;
  check.every = std::max<size_t>(1, size_t(double(input.faceCount()) * (1.0 - options.targetRatio) / 2.0 /
                                           double(checks)));
  ctx.afterCollapse = afterCollapse;
  ctx.afterCollapseUser = &check;
  const SimplifyResult result = runSimplification(&mesh, options, &ctx);
  REQUIRE(result.status.ok());
  CHECK(check.vetoed == 0);
  return check;
}

WedgeMesh wedgeMeshOf(const IndexedMeshView& view) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(view, {}, &mesh, nullptr).ok());
  return mesh;
}

}  // namespace

TEST_CASE("lower bounds never exceed the cost: a sphere with normals, volume preserved and not") {
  const test::OwnedMesh sphere = test::makeSphere(16, 24, 1.0f, true);
  const WedgeMesh mesh = wedgeMeshOf(sphere.view());
  for (bool preserveVolume : {true, false}) {
    CAPTURE(preserveVolume);
    SimplifyOptions options;
    options.targetRatio = 0.1;
    options.preserveVolume = preserveVolume;
    const BoundCheck check = runChecked(mesh, options, 12);
    CHECK(check.above == 0);
    CHECK(check.bounded * 2 > check.edges);  // most edges of a smooth sphere have one
  }
}

TEST_CASE("lower bounds: geometry without the volume constraint, the bound is the cost itself") {
  const test::OwnedMesh sphere = test::makeSphere(16, 24, 1.0f, false);
  const WedgeMesh mesh = wedgeMeshOf(sphere.view());
  SimplifyOptions options;
  options.targetRatio = 0.1;
  options.preserveVolume = false;
  const BoundCheck check = runChecked(mesh, options, 12);
  CHECK(check.bounded > 0);
  CHECK(check.above == 0);
  CHECK(check.unequal == 0);
}

TEST_CASE("lower bounds never exceed the cost on real meshes: bunny00, pirate.obj (seams, borders)") {
  for (const char* name : {"meshes/bunny00.off", "meshes/pirate.obj"}) {
    CAPTURE(name);
    IndexedMesh input;
    if (!test::readSharedMesh(name, &input)) continue;
    const WedgeMesh mesh = wedgeMeshOf(viewOf(input));
    SimplifyOptions options;
    options.targetRatio = 0.05;
    const BoundCheck check = runChecked(mesh, options, 4);
    CHECK(check.bounded > 0);
    CHECK(check.above == 0);
  }
}

TEST_CASE("no lower bound where ranking evaluates: memory-based, GH98, endpoint placement") {
  const test::OwnedMesh sphere = test::makeSphere(10, 14, 1.0f, true);
  const WedgeMesh mesh = wedgeMeshOf(sphere.view());
  SimplifyOptions memoryBased, gh98, endpoints;
  memoryBased.memoryless = false;
  gh98.metric = Metric::GH98;
  endpoints.placement = Placement::Endpoints;
  for (const SimplifyOptions* options : {&memoryBased, &gh98, &endpoints}) {
    WedgeMesh copy = mesh;
    const SimplifyResult result = simplify(&copy, *options);
    REQUIRE(result.status.ok());
    CHECK(result.lowerBounds == 0);
    CHECK(result.evaluations > 0);
  }
}
