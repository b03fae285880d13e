// grid_clustering.cpp — see grid_clustering.h.
#include "grid_clustering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

namespace lodkit::meshopt_compat {

std::array<double, 3> positionOf(const PointSet& points, size_t vertex) {
  float xyz[3];
  std::memcpy(xyz, reinterpret_cast<const unsigned char*>(points.positions) + vertex * points.stride,
              sizeof(xyz));
  return {double(xyz[0]), double(xyz[1]), double(xyz[2])};
}

namespace {

// The bounding box's corner and largest side, over finite coordinates (meshopt_simplifyScale's box).
struct Frame {
  std::array<double, 3> low = {0.0, 0.0, 0.0};
  double extent = 0.0;
};

Frame frameOf(const PointSet& points) {
  std::array<double, 3> low = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, high = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (size_t v = 0; v < points.count; ++v) {
    const std::array<double, 3> p = positionOf(points, v);
    for (int axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(p[axis])) continue;
      low[axis] = std::min(low[axis], p[axis]);
      high[axis] = std::max(high[axis], p[axis]);
    }
  }
  Frame frame;
  for (int axis = 0; axis < 3; ++axis) {
    if (high[axis] < low[axis]) continue;
    frame.low[axis] = low[axis];
    frame.extent = std::max(frame.extent, high[axis] - low[axis]);
  }
  return frame;
}

// Garland–Heckbert plane quadric Σ w (n·p + d)² as its coefficients, and the weight Σ w.
struct PlaneQuadric {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0, x = 0, y = 0, z = 0, constant = 0, weight = 0;

  void addPlane(const std::array<double, 3>& n, double d, double w) {
    xx += w * n[0] * n[0], xy += w * n[0] * n[1], xz += w * n[0] * n[2];
    yy += w * n[1] * n[1], yz += w * n[1] * n[2], zz += w * n[2] * n[2];
    x += w * n[0] * d, y += w * n[1] * d, z += w * n[2] * d;
    constant += w * d * d, weight += w;
  }
  // The weighted mean squared distance of p to the planes (0 without planes).
  double meanSquaredDistance(const std::array<double, 3>& p) const {
    if (weight <= 0.0) return 0.0;
    const double sum = xx * p[0] * p[0] + yy * p[1] * p[1] + zz * p[2] * p[2] +
                       2.0 * (xy * p[0] * p[1] + xz * p[0] * p[2] + yz * p[1] * p[2]) +
                       2.0 * (x * p[0] + y * p[1] + z * p[2]) + constant;
    return std::max(sum, 0.0) / weight;
  }
};

struct TriangleHash {
  size_t operator()(const std::array<uint32_t, 3>& t) const {
    uint64_t h = (uint64_t(t[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(t[1]) * 0xC2B2AE3D27D4EB4Full) ^
                 (uint64_t(t[2]) * 0x165667B19E3779F9ull);
    return size_t(h ^ (h >> 29));
  }
};

// Each cell's plane quadric: every face adds its plane, weighted by its area, to the cells of its corners.
std::vector<PlaneQuadric> cellQuadrics(const PointSet& points, const unsigned int* indices, size_t indexCount,
                                       const std::vector<uint32_t>& cellOf, size_t cells) {
  std::vector<PlaneQuadric> quadrics(cells);
  for (size_t f = 0; f + 2 < indexCount; f += 3) {
    const std::array<double, 3> a = points.unit[indices[f]];
    const std::array<double, 3> b = points.unit[indices[f + 1]];
    const std::array<double, 3> c = points.unit[indices[f + 2]];
    const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> v = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    std::array<double, 3> n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                               u[0] * v[1] - u[1] * v[0]};
    const double twiceArea = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(twiceArea > 0.0)) continue;
    for (double& component : n) component /= twiceArea;
    const double d = -(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]);
    const uint32_t corners[3] = {cellOf[indices[f]], cellOf[indices[f + 1]], cellOf[indices[f + 2]]};
    for (int k = 0; k < 3; ++k) {
      if ((k > 0 && corners[k] == corners[0]) || (k > 1 && corners[k] == corners[1])) continue;
      quadrics[corners[k]].addPlane(n, d, 0.5 * twiceArea);
    }
  }
  return quadrics;
}

}  // namespace

void placeInUnitBox(PointSet* points) {
  const Frame frame = frameOf(*points);
  const double scale = frame.extent > 0.0 ? 1.0 / frame.extent : 0.0;
  points->unit.resize(points->count);
  for (size_t v = 0; v < points->count; ++v) {
    const std::array<double, 3> p = positionOf(*points, v);
    for (int axis = 0; axis < 3; ++axis) {
      points->unit[v][axis] = std::isfinite(p[axis]) ? (p[axis] - frame.low[axis]) * scale : 0.0;
    }
  }
}

void cellKeys(const PointSet& points, const Grid& grid, std::vector<uint64_t>* out) {
  std::vector<uint64_t>& keys = *out;
  keys.resize(points.count);
  for (size_t v = 0; v < points.count; ++v) {
    if (points.lock != nullptr && (points.lock[v] & 1)) {
      keys[v] = (uint64_t(1) << 63) | v;
      continue;
    }
    // Cell indices are in [0, resolution + 1] ≤ 1025: 11 bits per axis.
    const std::array<double, 3>& p = points.unit[v];
    uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double scaled = p[axis] * grid.resolution + grid.offset;
      key = (key << 11) | uint64_t(std::min(std::max(int(scaled), 0), 2047));
    }
    keys[v] = key;
  }
}

size_t numberCells(const std::vector<uint64_t>& keys, std::vector<uint32_t>* cellOf) {
  // Open addressing with linear probing, at most half full (a multiplicative hash of the key).
  int bits = 1;
  while ((size_t(1) << bits) < 2 * keys.size()) ++bits;
  const size_t mask = (size_t(1) << bits) - 1;
  std::vector<uint64_t> slotKey(mask + 1);
  std::vector<uint32_t> slotCell(mask + 1, UINT32_MAX);
  cellOf->resize(keys.size());
  uint32_t cells = 0;
  for (size_t v = 0; v < keys.size(); ++v) {
    size_t slot = size_t((keys[v] * 0x9E3779B97F4A7C15ull) >> (64 - bits));
    while (slotCell[slot] != UINT32_MAX && slotKey[slot] != keys[v]) slot = (slot + 1) & mask;
    if (slotCell[slot] == UINT32_MAX) slotKey[slot] = keys[v], slotCell[slot] = cells++;
    (*cellOf)[v] = slotCell[slot];
  }
  return cells;
}

size_t countClusteredTriangles(const std::vector<uint64_t>& keys, const unsigned int* indices,
                               size_t indexCount) {
  size_t count = 0;
  for (size_t f = 0; f + 2 < indexCount; f += 3) {
    const uint64_t a = keys[indices[f]], b = keys[indices[f + 1]], c = keys[indices[f + 2]];
    count += (a != b && b != c && a != c) ? 1 : 0;
  }
  return count;
}

Clustering clusterVertices(const PointSet& points, const unsigned int* indices, size_t indexCount,
                           const Grid& grid) {
  Clustering clustering;
  std::vector<uint64_t> keys;
  cellKeys(points, grid, &keys);
  const size_t cells = numberCells(keys, &clustering.cellOf);
  const std::vector<PlaneQuadric> quadrics =
      cellQuadrics(points, indices, indexCount, clustering.cellOf, cells);
  // Representatives: the least mean squared plane distance, ties to the lowest vertex index.
  clustering.representative.assign(cells, UINT32_MAX);
  std::vector<double> representativeError(cells, HUGE_VAL);
  for (size_t v = 0; v < points.count; ++v) {
    const uint32_t cell = clustering.cellOf[v];
    const double error = quadrics[cell].meanSquaredDistance(points.unit[v]);
    // The first member stands in until one is strictly better, so no cell is left without one.
    if (clustering.representative[cell] == UINT32_MAX || error < representativeError[cell])
      representativeError[cell] = error, clustering.representative[cell] = uint32_t(v);
  }
  for (size_t c = 0; c < cells; ++c) {
    clustering.error.total += representativeError[c] * quadrics[c].weight;
    clustering.error.maxRms = std::max(clustering.error.maxRms, std::sqrt(representativeError[c]));
  }
  return clustering;
}

size_t emitTriangles(const Clustering& clustering, const unsigned int* indices, size_t indexCount,
                     unsigned int* destination) {
  std::vector<unsigned int> kept;
  std::unordered_set<std::array<uint32_t, 3>, TriangleHash> seen;
  const std::vector<uint32_t>& cellOf = clustering.cellOf;
  for (size_t f = 0; f + 2 < indexCount; f += 3) {
    std::array<uint32_t, 3> cell = {cellOf[indices[f]], cellOf[indices[f + 1]], cellOf[indices[f + 2]]};
    if (cell[0] == cell[1] || cell[1] == cell[2] || cell[0] == cell[2]) continue;
    std::rotate(cell.begin(), std::min_element(cell.begin(), cell.end()), cell.end());  // winding kept
    if (!seen.insert(cell).second) continue;
    for (uint32_t c : cell) kept.push_back(clustering.representative[c]);
  }
  std::copy(kept.begin(), kept.end(), destination);
  return kept.size();
}

size_t clusterPoints(const PointSet& points, const Grid& grid, unsigned int* destination) {
  std::vector<uint64_t> keys;
  cellKeys(points, grid, &keys);
  std::vector<uint32_t> cellOf;
  const size_t cells = numberCells(keys, &cellOf);
  auto featureOf = [&](size_t v) {
    const std::array<double, 3>& p = points.unit[v];
    std::array<double, 6> feature = {p[0], p[1], p[2], 0.0, 0.0, 0.0};
    if (points.colors != nullptr) {
      float rgb[3];
      std::memcpy(rgb, reinterpret_cast<const unsigned char*>(points.colors) + v * points.colorStride,
                  sizeof(rgb));
      for (int k = 0; k < 3; ++k) feature[3 + k] = double(rgb[k]) * points.colorWeight;
    }
    return feature;
  };
  std::vector<std::array<double, 6>> mean(cells, std::array<double, 6>{});
  std::vector<double> members(cells, 0.0);
  for (size_t v = 0; v < points.count; ++v) {
    const std::array<double, 6> feature = featureOf(v);
    for (int k = 0; k < 6; ++k) mean[cellOf[v]][k] += feature[k];
    members[cellOf[v]] += 1.0;
  }
  for (size_t c = 0; c < cells; ++c) {
    for (double& component : mean[c]) component /= members[c];
  }
  std::vector<uint32_t> nearest(cells, UINT32_MAX);
  std::vector<double> nearestDistance(cells, HUGE_VAL);
  for (size_t v = 0; v < points.count; ++v) {
    const std::array<double, 6> feature = featureOf(v);
    double distance = 0.0;
    for (int k = 0; k < 6; ++k)
      distance += (feature[k] - mean[cellOf[v]][k]) * (feature[k] - mean[cellOf[v]][k]);
    // The first member stands in until one is strictly nearer: colours may be NaN or huge, and a NaN
    // distance must not leave a cell without a point.
    if (nearest[cellOf[v]] == UINT32_MAX || distance < nearestDistance[cellOf[v]])
      nearestDistance[cellOf[v]] = distance, nearest[cellOf[v]] = uint32_t(v);
  }
  std::copy(nearest.begin(), nearest.end(), destination);
  return cells;
}

}  // namespace lodkit::meshopt_compat
