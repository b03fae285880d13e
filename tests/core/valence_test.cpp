// High valence (collapse_engine.h): a vertex of more than kHeavyRing faces is no candidate until the
// collapses around it shrink its ring to kLightRing, and is the fallback when nothing else can collapse.
// The structure stays valid after every collapse meanwhile (validation.h, with the heavy vertex's
// deferred flags and quadrics excepted); that the run time is then linear in the fan's size is
// bench/valence_scaling's to measure.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "collapse_engine.h"
#include "mesh_builders.h"
#include "validation.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

struct FanObserver {
  size_t expectedApexes = 0;     // how many vertices of high valence the mesh has
  std::vector<uint32_t> apexes;  // they, found heavy before the first collapse
  bool released = false;         // one of them was light and alive after a collapse
  bool apexCollapsed = false;    // an applied collapse had one of them as an endpoint
  size_t collapses = 0;
  std::string problem;
};

void observeFan(const SimplifyContext& constCtx, const Evaluation& applied, void* user) {
  FanObserver& o = *static_cast<FanObserver*>(user);
  SimplifyContext& ctx = const_cast<SimplifyContext&>(constCtx);  // checkQuadrics restores what it rebuilds
  ++o.collapses;
  for (uint32_t apex : o.apexes) {
    if (!(ctx.conn.vertexFlags[apex] & (kVertexHeavy | kVertexDead))) o.released = true;
    if (applied.v1 == apex || applied.v2 == apex) o.apexCollapsed = true;
  }
  if (!o.problem.empty()) return;
  o.problem = checkConnectivity(ctx);
  if (o.problem.empty()) o.problem = checkQuadrics(ctx);
  if (!o.problem.empty()) o.problem += " (after collapse " + std::to_string(o.collapses) + ")";
}

// Two fans of `faces` triangles joined along their rim: apexes 0 (z = height) and 1 (z = −height), the
// rim vertices 2 … faces + 1 on the unit circle. Closed and manifold; the apexes have valence `faces`.
test::OwnedMesh makeBipyramid(uint32_t faces, float height) {
  test::OwnedMesh mesh;
  const double pi = 3.14159265358979323846;
  mesh.positions = {0.0f, 0.0f, height, 0.0f, 0.0f, -height};
  for (uint32_t i = 0; i < faces; ++i)
    mesh.positions.insert(mesh.positions.end(),
                          {float(std::cos(2 * pi * i / faces)), float(std::sin(2 * pi * i / faces)), 0.0f});
  for (uint32_t i = 0; i < faces; ++i) {
    const uint32_t a = 2 + i, b = 2 + (i + 1) % faces;
    mesh.indices.insert(mesh.indices.end(), {0u, a, b, 1u, b, a});
  }
  return mesh;
}

SimplifyResult simplifyFan(const test::OwnedMesh& fan, const SimplifyOptions& options, FanObserver* observer,
                           WedgeMesh* mesh) {
  REQUIRE(buildWedgeMesh(fan.view(), {}, mesh, nullptr).ok());
  {
    WedgeMesh copy = *mesh;
    SimplifyContext prepared;
    REQUIRE(prepareSimplification(&copy, options, &prepared).ok());
    for (uint32_t v = 0; v < copy.vertexCount(); ++v)
      if (prepared.conn.vertexFlags[v] & kVertexHeavy) observer->apexes.push_back(v);
    REQUIRE(observer->apexes.size() == observer->expectedApexes);
  }
  SimplifyContext ctx;
  ctx.afterCollapse = observeFan;
  ctx.afterCollapseUser = observer;
  return runSimplification(mesh, options, &ctx);
}

}  // namespace

TEST_CASE("a 1,000-face fan: its centre waits while the rim collapses, then is released") {
  for (bool memoryless : {true, false}) {
    CAPTURE(memoryless);
    SimplifyOptions options;
    options.targetRatio = 0.02;
    options.memoryless = memoryless;
    FanObserver observer{1};
    WedgeMesh mesh;
    const SimplifyResult result = simplifyFan(test::makeFan(1000, false), options, &observer, &mesh);
    REQUIRE(result.status.ok());
    CHECK_MESSAGE(observer.problem.empty(), observer.problem);
    CHECK(result.stopReason == StopReason::TargetReached);
    CHECK(mesh.faceCount() == 20);
    CHECK(result.rejected.highValence > 0);
    CHECK(observer.released);
  }
}

TEST_CASE("a closed bipyramid of two 600-face fans reaches 1 %, its apexes released on the way") {
  SimplifyOptions options;
  options.targetRatio = 0.01;
  FanObserver observer{2};
  WedgeMesh mesh;
  const SimplifyResult result = simplifyFan(makeBipyramid(600, 0.3f), options, &observer, &mesh);
  REQUIRE(result.status.ok());
  CHECK_MESSAGE(observer.problem.empty(), observer.problem);
  CHECK(result.stopReason == StopReason::TargetReached);
  CHECK(mesh.faceCount() == 12);
  CHECK(result.rejected.highValence > 0);
  CHECK(observer.released);
}

TEST_CASE("heavy vertices are the fallback when nothing else can collapse") {
  // The rim locked: rim edges join two locked vertices, so the only collapses are the apexes' onto rim
  // vertices, made once the heap is empty and both apexes are released. Apexes at ±1, so a flattened
  // cone turns its faces by 45° and does not fold onto the other (at ±0.3 it would: 163° apart); the
  // second apex would then fold its cone flat onto the first one's (a fold-over), so one collapse is all.
  test::OwnedMesh bipyramid = makeBipyramid(500, 1.0f);
  bipyramid.locked.assign(bipyramid.positions.size() / 3, 1);
  bipyramid.locked[0] = bipyramid.locked[1] = 0;
  SimplifyOptions options;
  options.targetRatio = 0.5;
  FanObserver observer{2};
  WedgeMesh mesh;
  const SimplifyResult result = simplifyFan(bipyramid, options, &observer, &mesh);
  REQUIRE(result.status.ok());
  CHECK_MESSAGE(observer.problem.empty(), observer.problem);
  CHECK(result.stopReason == StopReason::NoValidCollapse);
  CHECK(result.collapses == 1);
  CHECK(mesh.faceCount() == 998);  // the collapse removes the two faces on its spoke
  CHECK(result.rejected.highValence == 1000);  // both apexes' spokes, once each, before the fallback
  CHECK(observer.apexCollapsed);
}

TEST_CASE("a closed 3,000-face fan (an interior vertex of valence 3,000) reaches 1 % with a valid structure") {
  SimplifyOptions options;
  options.targetRatio = 0.01;
  FanObserver observer{1};
  WedgeMesh mesh;
  const SimplifyResult result = simplifyFan(test::makeFan(3000, true), options, &observer, &mesh);
  REQUIRE(result.status.ok());
  CHECK_MESSAGE(observer.problem.empty(), observer.problem);
  CHECK(result.stopReason == StopReason::TargetReached);
  CHECK(mesh.faceCount() == 30);
  CHECK(observer.released);
}
