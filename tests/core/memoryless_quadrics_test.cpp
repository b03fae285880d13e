// Memoryless quadrics (Hoppe 1999, section 6.1) are those of the mesh as it is now: after every collapse,
// each live wedge's stored quadric equals one rebuilt from scratch, bit for bit. With a kept endpoint only
// the dropped endpoint's neighbours are rebuilt (collapse_apply.cpp), which this checks against the rest.
#include <doctest/doctest.h>

#include <vector>

#include "collapse_engine.h"
#include "mesh_builders.h"
#include "mesh_files.h"
#include "shared_data.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

// Collapses up to `collapses` times the way the main loop does and, after each, compares every live
// vertex's stored wedge quadrics with rebuilt ones. Returns the number of mismatching vertices.
size_t staleQuadricsAfterCollapses(WedgeMesh mesh, Placement placement, size_t collapses) {
  SimplifyOptions options;
  options.placement = placement;
  options.memoryless = true;
  SimplifyContext ctx;
  REQUIRE(prepareSimplification(&mesh, options, &ctx).ok());
  size_t stale = 0, done = 0;
  std::vector<double> before;
  auto storedOf = [&](uint32_t v, std::vector<double>* out) {  // v's wedges' quadrics, in ring order
    out->clear();
    forEachCorner(ctx.conn, v, [&](uint32_t c) {
      const double* q = &ctx.wedgeQuadrics[size_t(mesh.cornerWedge[c]) * ctx.setup.quadricSize];
      out->insert(out->end(), q, q + ctx.setup.quadricSize);
    });
  };
  while (done < collapses && !ctx.heap.empty()) {
    Evaluation candidate;
    const uint32_t halfEdge = ctx.heap.topId();
    Veto veto = evaluateCandidate(ctx, halfEdge, &candidate);
    if (veto == Veto::None) veto = checkVetoes(ctx, candidate);
    if (veto != Veto::None) {
      dropVetoed(ctx, candidate, veto);
      continue;
    }
    applyCollapse(ctx, candidate);
    ++done;
    for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
      if (ctx.conn.vertexFlags[v] & kVertexDead) continue;
      storedOf(v, &before);
      refreshWedgeQuadrics(ctx, v);
      std::vector<double> rebuilt;
      storedOf(v, &rebuilt);
      if (before != rebuilt) ++stale;
    }
  }
  CHECK(done == collapses);
  return stale;
}

}  // namespace

TEST_CASE("memoryless wedge quadrics equal rebuilt ones after every collapse: a sphere with normals") {
  const test::OwnedMesh sphere = test::makeSphere(10, 14, 1.0f, true);
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(sphere.view(), {}, &mesh, nullptr).ok());
  for (Placement placement : {Placement::Optimal, Placement::Endpoints}) {
    CAPTURE(int(placement));
    CHECK(staleQuadricsAfterCollapses(mesh, placement, 60) == 0);
  }
}

TEST_CASE("memoryless wedge quadrics equal rebuilt ones after every collapse: pirate.obj (seams, borders)") {
  IndexedMesh input;
  if (!test::readSharedMesh("meshes/pirate.obj", &input)) return;
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(viewOf(input), {}, &mesh, nullptr).ok());
  for (Placement placement : {Placement::Optimal, Placement::Endpoints}) {
    CAPTURE(int(placement));
    CHECK(staleQuadricsAfterCollapses(mesh, placement, 150) == 0);
  }
}
