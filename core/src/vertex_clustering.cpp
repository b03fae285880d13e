#include "vertex_clustering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "connectivity.h"
#include "linear_algebra.h"
#include "placement.h"

namespace lodkit::detail {
namespace {

constexpr uint32_t kMaxResolution = 1u << 20;  // cells per side: 60 bits of cell key

struct Grid {
  Vec3 lo = Vec3::Zero();
  double extent = 1.0;  // the bounding box's largest side
  uint32_t resolution = 1;

  double cellSize() const { return extent / double(resolution); }
  uint32_t index(double value, int axis) const {
    const double t = std::floor((value - lo[axis]) / cellSize());
    return uint32_t(std::clamp(t, 0.0, double(resolution - 1)));
  }
  uint64_t keyOf(const double* p) const {
    return (uint64_t(index(p[0], 0)) * resolution + index(p[1], 1)) * resolution + index(p[2], 2);
  }
};

Grid boundingGrid(const WedgeMesh& mesh) {
  Grid grid;
  Vec3 hi = Vec3::Constant(-INFINITY);
  grid.lo = Vec3::Constant(INFINITY);
  for (size_t v = 0; v < mesh.vertexCount(); ++v)
    for (int k = 0; k < 3; ++k) {
      grid.lo[k] = std::min(grid.lo[k], mesh.positions[3 * v + k]);
      hi[k] = std::max(hi[k], mesh.positions[3 * v + k]);
    }
  const double extent = (hi - grid.lo).maxCoeff();
  grid.extent = extent > 0.0 ? extent : 1.0;
  return grid;
}

// Per vertex, its cell's number: cells numbered in key order. Returns the number of cells.
uint32_t clusterVertices(const WedgeMesh& mesh, const Grid& grid, std::vector<uint32_t>* cluster) {
  const size_t vertices = mesh.vertexCount();
  std::vector<std::pair<uint64_t, uint32_t>> keyed(vertices);
  for (size_t v = 0; v < vertices; ++v) keyed[v] = {grid.keyOf(&mesh.positions[3 * v]), uint32_t(v)};
  std::sort(keyed.begin(), keyed.end());
  cluster->resize(vertices);
  uint32_t cells = 0;
  for (size_t i = 0; i < vertices; ++i) {
    if (i > 0 && keyed[i].first != keyed[i - 1].first) ++cells;
    (*cluster)[keyed[i].second] = cells;
  }
  return vertices ? cells + 1 : 0;
}

bool survives(const WedgeMesh& mesh, const std::vector<uint32_t>& cluster, size_t f) {
  const uint32_t a = cluster[mesh.cornerVertex(3 * f)], b = cluster[mesh.cornerVertex(3 * f + 1)],
                 c = cluster[mesh.cornerVertex(3 * f + 2)];
  return a != b && b != c && a != c;
}

size_t survivingFaces(const WedgeMesh& mesh, const Grid& grid) {
  std::vector<uint32_t> cluster;
  clusterVertices(mesh, grid, &cluster);
  size_t faces = 0;
  for (size_t f = 0; f < mesh.faceCount(); ++f) faces += survives(mesh, cluster, f);
  return faces;
}

// The resolution whose clustering leaves the most faces not above `target`: a binary search (the count
// grows with the resolution, though not strictly — a grid shifts against the mesh), then the next
// kRefineSteps resolutions, the best of them kept (on a 32-face CAD part the search alone stopped at 6
// faces for a target of 14). When even the coarsest grid that leaves any face leaves more, that one.
constexpr uint32_t kRefineSteps = 16;

uint32_t chooseResolution(const WedgeMesh& mesh, Grid grid, size_t target) {
  uint32_t lo = 1, hi = kMaxResolution;  // invariant: survivingFaces(lo) <= target (one cell: none)
  while (lo < hi) {
    grid.resolution = lo + (hi - lo + 1) / 2;
    if (survivingFaces(mesh, grid) <= target)
      lo = grid.resolution;
    else
      hi = grid.resolution - 1;
  }
  grid.resolution = lo;
  size_t best = survivingFaces(mesh, grid);
  for (uint32_t r = lo + 1; r <= lo + kRefineSteps && r <= kMaxResolution; ++r) {
    grid.resolution = r;
    const size_t faces = survivingFaces(mesh, grid);
    if (faces <= target && faces > best) {
      best = faces;
      lo = r;
    }
  }
  if (best > 0 || lo == kMaxResolution) return lo;
  uint32_t low = lo + 1, high = kMaxResolution;  // the smallest resolution that keeps a face
  while (low < high) {
    grid.resolution = low + (high - low) / 2;
    if (survivingFaces(mesh, grid) > 0)
      high = grid.resolution;
    else
      low = grid.resolution + 1;
  }
  return low;
}

// Figure 5 over every edge a cell swallows: its wedges at both ends unify unless the edge is a
// discontinuity (the face across it has other wedges there) or non-manifold. Returns per wedge its root.
std::vector<uint32_t> unifyCellWedges(const WedgeMesh& mesh, const std::vector<uint32_t>& cluster) {
  std::vector<uint32_t> parent(mesh.wedgeCount());
  for (uint32_t w = 0; w < parent.size(); ++w) parent[w] = w;
  const std::vector<uint32_t> partner = edgePartners(mesh);
  for (uint32_t c = 0; c < mesh.cornerWedge.size(); ++c) {
    const uint32_t a = mesh.cornerVertex(c), b = mesh.cornerVertex(nextCorner(c));
    if (cluster[a] != cluster[b] || partner[c] == kNonManifold) continue;
    const uint32_t wa = mesh.cornerWedge[c], wb = mesh.cornerWedge[nextCorner(c)], p = partner[c];
    if (isTwin(p) && (mesh.cornerWedge[cornerAt(mesh, p, a)] != wa || mesh.cornerWedge[cornerAt(mesh, p, b)] != wb))
      continue;
    const uint32_t ra = findRoot(parent, wa), rb = findRoot(parent, wb);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  for (uint32_t w = 0; w < parent.size(); ++w) parent[w] = findRoot(parent, w);
  return parent;
}

// Each cell's position: the minimum of its faces' plane quadrics, solved about the members' mean (the
// mean itself when ill-conditioned or outside the cell widened by half a cell), or a locked member's.
std::vector<double> placeCells(const WedgeMesh& mesh, const Grid& grid, const std::vector<uint32_t>& cluster,
                               uint32_t cells, std::vector<uint8_t>* locked) {
  std::vector<GeometricQuadric> quadric(cells);
  std::vector<Vec3> sum(cells, Vec3::Zero());
  std::vector<uint32_t> members(cells, 0), lockedMember(cells, kNone);
  auto position = [&](uint32_t v) { return Vec3(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]); };
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    sum[cluster[v]] += position(v);
    ++members[cluster[v]];
    if (mesh.vertexLocked[v] && lockedMember[cluster[v]] == kNone) lockedMember[cluster[v]] = v;
  }
  for (size_t f = 0; f < mesh.faceCount(); ++f) {
    const Vec3 p0 = position(mesh.cornerVertex(3 * f)), p1 = position(mesh.cornerVertex(3 * f + 1)),
               p2 = position(mesh.cornerVertex(3 * f + 2));
    const Vec3 cross = (p1 - p0).cross(p2 - p0);
    const double doubleArea = cross.norm();
    if (!(doubleArea > 0.0)) continue;
    const Vec3 normal = cross / doubleArea;
    const GeometricQuadric plane = planeQuadric(normal, -normal.dot(p0), 0.5 * doubleArea);
    for (int k = 0; k < 3; ++k) quadric[cluster[mesh.cornerVertex(3 * f + k)]].add(plane);
  }
  std::vector<double> positions(3 * size_t(cells));
  locked->assign(cells, 0);
  const double half = 0.5 * grid.cellSize();
  for (uint32_t cell = 0; cell < cells; ++cell) {
    Vec3 x = sum[cell] / double(members[cell]);
    if (lockedMember[cell] != kNone) {
      x = position(lockedMember[cell]);
      (*locked)[cell] = 1;
    } else {
      const Vec3 mean = x;
      GeometricQuadric local = quadric[cell];  // about the mean: x = mean + y
      local.b += local.A * mean;
      PlacementPath path;
      const Vec3 solved = mean + placePosition(local, VolumeConstraint{}, BorderConstraint{}, &path);
      const Vec3 cellLo = grid.lo + Vec3(grid.index(mean[0], 0), grid.index(mean[1], 1), grid.index(mean[2], 2)) *
                                        grid.cellSize();
      const bool inside = ((solved - cellLo).array() >= -half).all() &&
                          ((solved - cellLo).array() <= grid.cellSize() + half).all();
      if (solved.allFinite() && inside) x = solved;
    }
    for (int k = 0; k < 3; ++k) positions[3 * size_t(cell) + k] = x[k];
  }
  return positions;
}

}  // namespace

bool clusterToTarget(WedgeMesh* mesh, size_t target) {
  if (mesh->faceCount() <= target || mesh->vertexCount() == 0) return false;
  Grid grid = boundingGrid(*mesh);
  grid.resolution = chooseResolution(*mesh, grid, target);
  if (survivingFaces(*mesh, grid) >= mesh->faceCount()) return false;  // no grid does better
  std::vector<uint32_t> cluster;
  const uint32_t cells = clusterVertices(*mesh, grid, &cluster);
  const uint32_t m = mesh->attributeWidth();

  // Unified wedges, numbered by first use in corner order; attributes weighted by corner area; the source
  // is the lowest input vertex among the members (WedgeMesh::wedgeSource).
  const std::vector<uint32_t> root = unifyCellWedges(*mesh, cluster);
  std::vector<uint32_t> group(mesh->wedgeCount(), kNone);
  std::vector<double> weight, attributes;
  std::vector<uint32_t> groupCell, groupSource;
  for (size_t f = 0; f < mesh->faceCount(); ++f) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh->positions[3 * size_t(mesh->cornerVertex(3 * f + k))];
    const Vec3 u(p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]);
    const Vec3 v(p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]);
    const double cornerArea = u.cross(v).norm() / 6.0 + 1e-300;  // every wedge weighs something
    for (size_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t w = mesh->cornerWedge[c], r = root[w];
      if (group[r] == kNone) {
        group[r] = uint32_t(groupCell.size());
        groupCell.push_back(cluster[mesh->wedgeVertex[w]]);
        groupSource.push_back(mesh->wedgeSource[w]);
        weight.push_back(0.0);
        attributes.resize(attributes.size() + m, 0.0);
      }
      const uint32_t g = group[r];
      weight[g] += cornerArea;
      for (uint32_t j = 0; j < m; ++j)
        attributes[size_t(g) * m + j] += cornerArea * double(mesh->wedgeAttributes[size_t(w) * m + j]);
      groupSource[g] = std::min(groupSource[g], mesh->wedgeSource[w]);
    }
  }

  // Faces that keep three cells, without repeats (same cells in the same cyclic order, same material).
  std::vector<std::pair<std::array<uint32_t, 4>, uint32_t>> keyed;
  for (size_t f = 0; f < mesh->faceCount(); ++f) {
    if (!survives(*mesh, cluster, f)) continue;
    std::array<uint32_t, 3> cell;
    for (int k = 0; k < 3; ++k) cell[k] = cluster[mesh->cornerVertex(3 * f + k)];
    std::rotate(cell.begin(), std::min_element(cell.begin(), cell.end()), cell.end());
    keyed.push_back({{cell[0], cell[1], cell[2], mesh->faceMaterial[f]}, uint32_t(f)});
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> kept;
  for (size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) kept.push_back(keyed[i].second);
  std::sort(kept.begin(), kept.end());

  // The result, compacted: wedges and vertices numbered by first use in the kept faces.
  std::vector<uint8_t> cellLocked;
  const std::vector<double> cellPosition = placeCells(*mesh, grid, cluster, cells, &cellLocked);
  WedgeMesh out;
  out.schema = mesh->schema;
  std::vector<uint32_t> newWedge(groupCell.size(), kNone), newVertex(cells, kNone);
  for (uint32_t f : kept) {
    for (size_t c = 3 * size_t(f); c < 3 * size_t(f) + 3; ++c) {
      const uint32_t g = group[root[mesh->cornerWedge[c]]], cell = groupCell[g];
      if (newWedge[g] == kNone) {
        if (newVertex[cell] == kNone) {
          newVertex[cell] = uint32_t(out.vertexCount());
          out.positions.insert(out.positions.end(), &cellPosition[3 * size_t(cell)], &cellPosition[3 * size_t(cell)] + 3);
          out.vertexLocked.push_back(cellLocked[cell]);
        }
        newWedge[g] = uint32_t(out.wedgeCount());
        out.wedgeVertex.push_back(newVertex[cell]);
        out.wedgeSource.push_back(groupSource[g]);
        double* values = attributes.data() + size_t(g) * m;
        for (uint32_t j = 0; j < m; ++j) values[j] /= weight[g];
        constrainAttributeValues(mesh->schema.groups, values);
        for (uint32_t j = 0; j < m; ++j) out.wedgeAttributes.push_back(float(values[j]));
      }
      out.cornerWedge.push_back(newWedge[g]);
    }
    out.faceMaterial.push_back(mesh->faceMaterial[f]);
    if (!mesh->faceFlipped.empty()) out.faceFlipped.push_back(mesh->faceFlipped[f]);
  }
  *mesh = std::move(out);
  return true;
}

}  // namespace lodkit::detail
