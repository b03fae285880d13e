// Single collapses on micro-meshes with exact expectations: wedge unification (Figure 5), the vetoes,
// locked vertices, placement of a linear field. Grids are those of mesh_builders.h: vertex (i, j) of an
// n × n grid is index j·(n+1) + i, and quad (i, j) is split along its rising diagonal:
//
//   c ─── d      triangles (a, b, d) and (a, d, c)
//   │   ╱ │
//   │ ╱   │
//   a ─── b
#include <doctest/doctest.h>

#include <cmath>

#include "collapse_engine.h"
#include "mesh_builders.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

// A prepared simplification of a test mesh, driving collapses one at a time.
struct Bench {
  WedgeMesh mesh;
  SimplifyContext ctx;
  std::vector<uint32_t> vertexOfInput;

  Bench(const test::OwnedMesh& input, SimplifyOptions options = {}) {
    REQUIRE(buildWedgeMesh(input.view(), {}, &mesh, nullptr).ok());
    vertexOfInput.assign(input.positions.size() / 3, kNone);
    for (size_t w = 0; w < mesh.wedgeCount(); ++w) vertexOfInput[mesh.wedgeSource[w]] = mesh.wedgeVertex[w];
    REQUIRE(prepareSimplification(&mesh, options, &ctx).ok());
  }
  // The mesh vertex at the position of an input vertex (split copies share it).
  uint32_t vertexAtInput(uint32_t input, const test::OwnedMesh& source) const {
    for (uint32_t v = 0; v < mesh.vertexCount(); ++v)
      if (mesh.positions[3 * v] == source.positions[3 * input] && mesh.positions[3 * v + 1] == source.positions[3 * input + 1] &&
          mesh.positions[3 * v + 2] == source.positions[3 * input + 2])
        return v;
    return kNone;
  }
  // The canonical half-edge between the vertices at two input vertices' positions.
  uint32_t edge(uint32_t a, uint32_t b) const { return meshEdge(vertexOfInput[a], vertexOfInput[b]); }
  uint32_t meshEdge(uint32_t va, uint32_t vb) const {
    for (uint32_t c = 0; c < mesh.cornerWedge.size(); ++c) {
      if (!ctx.conn.faceAlive[faceOf(c)]) continue;
      if (mesh.cornerVertex(c) == va && mesh.cornerVertex(nextCorner(c)) == vb) return canonicalHalfEdge(ctx.conn, c);
      if (mesh.cornerVertex(c) == vb && mesh.cornerVertex(nextCorner(c)) == va) return canonicalHalfEdge(ctx.conn, c);
    }
    FAIL("no edge between mesh vertices " << va << " and " << vb);
    return kNone;
  }
  static uint32_t survivingGroups(const Evaluation& e) {
    uint32_t count = 0;
    for (uint32_t g = 0; g < e.groupCount; ++g) count += e.groupSurvives[g];
    return count;
  }
  // Distinct wedges around a mesh vertex.
  size_t wedgesAround(uint32_t vertex) {
    std::vector<uint32_t> seen;
    forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
      const uint32_t w = mesh.cornerWedge[c];
      if (std::find(seen.begin(), seen.end(), w) == seen.end()) seen.push_back(w);
    });
    return seen.size();
  }
};

uint32_t gridVertex(int n, int i, int j) { return uint32_t(j * (n + 1) + i); }

// A 4 × 4 grid whose faces are split into two colour regions; vertices on region borders are duplicated
// so each region's corners have their own wedge.
template <class InRegion>
test::OwnedMesh regionGrid(InRegion inRegion) {
  const int n = 4;
  test::OwnedMesh grid = test::makeGrid(n, 3, [](float, float, float* c) { c[0] = c[1] = c[2] = 0.25f; });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  const size_t original = grid.positions.size() / 3;
  std::vector<uint32_t> copyOf(original, kNone);
  for (size_t f = 0; f < grid.indices.size() / 3; ++f) {
    if (!inRegion(f)) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t& index = grid.indices[3 * f + k];
      if (copyOf[index] == kNone) {
        copyOf[index] = uint32_t(grid.positions.size() / 3);
        for (int a = 0; a < 3; ++a) grid.positions.push_back(grid.positions[3 * index + a]);
        grid.attributes.insert(grid.attributes.end(), {0.75f, 0.75f, 0.75f});
      }
      index = copyOf[index];
    }
  }
  return grid;
}

// Face index of triangle t (0: a-b-d, 1: a-d-c) of quad (i, j) in a 4 × 4 grid.
size_t gridFace(int i, int j, int t) { return size_t(2 * (j * 4 + i) + t); }

}  // namespace

TEST_CASE("Figure 5, one pair: an edge without discontinuities unifies its two wedges") {
  test::OwnedMesh grid = test::makeGrid(4, 3, [](float x, float y, float* c) { c[0] = x, c[1] = y, c[2] = 0.5f; });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  Bench bench(grid);
  Evaluation cand;
  REQUIRE(evaluateCandidate(bench.ctx, bench.edge(gridVertex(4, 2, 1), gridVertex(4, 2, 2)), &cand) == Veto::None);
  CHECK(cand.groupCount == 1);
  REQUIRE(checkVetoes(bench.ctx, cand) == Veto::None);
  applyCollapse(bench.ctx, cand);
  CHECK(bench.wedgesAround(cand.v1) == 1);
}

TEST_CASE("Figure 5, two pairs: a collapse along a seam keeps both sides' wedges") {
  // Region B = the quads right of x = 2; the vertical line x = 2 is a colour seam.
  Bench bench(regionGrid([](size_t f) { return (f / 2) % 4 >= 2; }));
  const uint32_t v1 = gridVertex(4, 2, 1), v2 = gridVertex(4, 2, 2);
  Evaluation cand;
  REQUIRE(evaluateCandidate(bench.ctx, bench.edge(v1, v2), &cand) == Veto::None);
  CHECK(cand.groupCount == 2);
  CHECK(Bench::survivingGroups(cand) == 2);
  REQUIRE(checkVetoes(bench.ctx, cand) == Veto::None);
  applyCollapse(bench.ctx, cand);
  CHECK(bench.wedgesAround(cand.v1) == 2);
}

TEST_CASE("Figure 5, zero pairs: an edge into a sector bounded by seams on both sides unifies nothing") {
  // Region X = the six faces around the centre (2, 2). Vertex (2, 1) lies on X's border, and its X
  // sector is exactly the two faces on the edge (2,1)–(2,2): both outer neighbours are across seams.
  auto aroundCentre = [](size_t f) {
    return f == gridFace(1, 1, 0) || f == gridFace(1, 1, 1) || f == gridFace(1, 2, 0) || f == gridFace(2, 1, 1) ||
           f == gridFace(2, 2, 0) || f == gridFace(2, 2, 1);
  };
  test::OwnedMesh grid = regionGrid(aroundCentre);
  Bench bench(grid);
  // The centre's only wedge is its region-X copy, so look vertices up by position.
  const uint32_t edge =
      bench.meshEdge(bench.vertexAtInput(gridVertex(4, 2, 1), grid), bench.vertexAtInput(gridVertex(4, 2, 2), grid));
  Evaluation cand;
  REQUIRE(evaluateCandidate(bench.ctx, edge, &cand) == Veto::None);
  // Wedges around the edge: (2,1) outside, (2,1) in X, the centre in X — none unified.
  CHECK(cand.wedges.size() == 3);
  CHECK(cand.groupCount == 3);
  CHECK(Bench::survivingGroups(cand) == 2);  // (2,1)'s X wedge lived only in the two removed faces
  REQUIRE(checkVetoes(bench.ctx, cand) == Veto::None);
  applyCollapse(bench.ctx, cand);
  CHECK(bench.wedgesAround(cand.v1) == 2);  // the seam around X still separates inside from outside
}
