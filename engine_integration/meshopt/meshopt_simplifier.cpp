// meshopt_simplifier.cpp — meshoptimizer's simplifier API (meshopt_simplifier.h) over LODkit: the edge
// collapsers go to the C ABI's drop-in (engine_integration/src/drop_in.h), clustering to
// grid_clustering.h, pruning to connected components here.
#include "meshopt_simplifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "../src/drop_in.h"
#include "grid_clustering.h"
#include "lodkit.h"
#if LODKIT_MESHOPT_ABI < 1000
#include "debug_hooks.h"
#endif

namespace lodkit::meshopt_compat {

namespace {

using capi::failDropIn;

bool checkPositions(const float* positions, size_t count, size_t stride, float* resultError) {
  if (positions == nullptr && count > 0) return failDropIn(resultError, "vertex_positions is NULL"), false;
  if (stride < 12 || stride % sizeof(float) != 0) {
    return failDropIn(resultError, "vertex_positions_stride = %zu, expected a multiple of 4 that is >= 12",
                      stride),
           false;
  }
  if (count > UINT32_MAX) return failDropIn(resultError, "vertex_count = %zu exceeds 2^32 - 1", count), false;
  return true;
}

bool checkTriangles(unsigned int* destination, const unsigned int* indices, size_t indexCount,
                    size_t vertexCount, float* resultError) {
  if (destination == nullptr) return failDropIn(resultError, "destination is NULL"), false;
  if (indices == nullptr && indexCount > 0) return failDropIn(resultError, "indices is NULL"), false;
  if (indexCount % 3 != 0) {
    return failDropIn(resultError, "index_count = %zu is not a multiple of 3", indexCount), false;
  }
  for (size_t i = 0; i < indexCount; ++i) {
    if (indices[i] >= vertexCount) {
      return failDropIn(resultError, "indices[%zu] = %u but vertex_count is %zu", i, indices[i], vertexCount),
             false;
    }
  }
  return true;
}

// Every used vertex's position finite: clustering would put a NaN anywhere.
bool checkFinite(const PointSet& points, float* resultError) {
  for (size_t v = 0; v < points.count; ++v) {
    const std::array<double, 3> p = positionOf(points, v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return failDropIn(resultError, "vertex %zu: position = (%g, %g, %g) is not finite", v, p[0], p[1],
                        p[2]),
             false;
    }
  }
  return true;
}

// What Sloppy and Prune check (meshoptimizer asserts on these): false, with the message recorded, or true
// with the calling thread's message cleared.
bool checkTriangleCall(const PointSet& points, unsigned int* destination, const unsigned int* indices,
                       size_t indexCount, float targetError, float* resultError) {
  if (!checkTriangles(destination, indices, indexCount, points.count, resultError)) return false;
  if (!checkPositions(points.positions, points.count, points.stride, resultError)) return false;
  if (!checkFinite(points, resultError)) return false;
  if (!(targetError >= 0.0f))
    return failDropIn(resultError, "target_error = %g, expected >= 0", double(targetError)), false;
  capi::clearDropInError();
  return true;
}

size_t simplifySloppy(PointSet points, unsigned int* destination, const unsigned int* indices,
                      size_t indexCount, size_t targetIndexCount, float targetError, float* resultError) {
  if (!checkTriangleCall(points, destination, indices, indexCount, targetError, resultError)) return 0;
  placeInUnitBox(&points);
  // The error bound wins over the target count, as in meshoptimizer, whose coarsest grid there has
  // int(1 / target_error) points per axis, 1 / (points − 1) apart: so the search starts at that spacing.
  // Where the grid's phase falls decides much of a coarse clustering's error, so four phases are tried
  // (cells split at 0, 1/4, 1/2, 3/4 of their side) and the one with the least quadric error is kept.
  // bench/sloppy_probe.sh measures the result against meshoptimizer 0.18's single integer grid.
  const double pointsPerAxis = std::floor(1.0 / std::max(double(targetError), 1.0 / 1025.0));
  const double lowest = std::max(pointsPerAxis - 1.0, 1.0);
  std::vector<uint64_t> keys;
  auto clusteredTriangles = [&](const Grid& g) {
    cellKeys(points, g, &keys);
    return countClusteredTriangles(keys, indices, indexCount);
  };
  const size_t target = targetIndexCount / 3;
  const Grid found = finestGridWithin(target, lowest, 0.0, clusteredTriangles);
  Clustering best = clusterVertices(points, indices, indexCount, found);
  // The other phases at the resolution found, made coarser (a few steps, by the square-root law) where
  // they exceed the target there; never coarser than the error bound allows.
  for (double offset : {0.25, 0.5, 0.75}) {
    Grid grid{found.resolution, offset};
    size_t count = clusteredTriangles(grid);
    for (int step = 0; step < 4 && count > target && grid.resolution > lowest; ++step) {
      grid.resolution = std::max(lowest, grid.resolution * std::sqrt(double(target) / double(count)) * 0.995);
      count = clusteredTriangles(grid);
    }
    if (count > target && found.resolution > lowest) continue;
    Clustering candidate = clusterVertices(points, indices, indexCount, grid);
    if (candidate.error.total < best.error.total) best = std::move(candidate);
  }
  if (resultError != nullptr) *resultError = float(best.error.maxRms);
  return emitTriangles(best, indices, indexCount, destination);
}

size_t simplifyPoints(PointSet points, unsigned int* destination, size_t targetVertexCount) {
  if (destination == nullptr) return failDropIn(nullptr, "destination is NULL");
  if (!checkPositions(points.positions, points.count, points.stride, nullptr)) return 0;
  if (!checkFinite(points, nullptr)) return 0;
  if (points.colors != nullptr && (points.colorStride < 12 || points.colorStride % sizeof(float) != 0)) {
    return failDropIn(nullptr, "vertex_colors_stride = %zu, expected a multiple of 4 that is >= 12",
                      points.colorStride);
  }
  capi::clearDropInError();
  if (targetVertexCount == 0 || points.count == 0) return 0;
  if (targetVertexCount >= points.count) {
    std::iota(destination, destination + points.count, 0u);
    return points.count;
  }
  placeInUnitBox(&points);
  std::vector<uint64_t> keys;
  std::vector<uint32_t> cellOf;
  // From cells twice the box's side (every point in one: any target ≥ 1 is met) to the finest.
  const Grid grid = finestGridWithin(targetVertexCount, 0.5, 0.0, [&](const Grid& g) {
    cellKeys(points, g, &keys);
    return numberCells(keys, &cellOf);
  });
  return clusterPoints(points, grid, destination);
}

// Union–find over vertices, with path halving.
uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Components joined by faces and by equal positions (a seam's two sides are one component).
std::vector<uint32_t> componentOf(const PointSet& points, const unsigned int* indices, size_t indexCount) {
  std::vector<uint32_t> parent(points.count);
  std::iota(parent.begin(), parent.end(), 0u);
  auto join = [&](uint32_t a, uint32_t b) {
    a = findRoot(parent, a), b = findRoot(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  for (size_t i = 0; i + 2 < indexCount; i += 3)
    join(indices[i], indices[i + 1]), join(indices[i], indices[i + 2]);
  std::vector<uint32_t> byPosition(points.count);
  std::iota(byPosition.begin(), byPosition.end(), 0u);
  auto position = [&](uint32_t v) { return positionOf(points, v); };
  std::sort(byPosition.begin(), byPosition.end(), [&](uint32_t a, uint32_t b) {
    return std::make_pair(position(a), a) < std::make_pair(position(b), b);
  });
  for (size_t k = 1; k < byPosition.size(); ++k) {
    if (position(byPosition[k]) == position(byPosition[k - 1])) join(byPosition[k], byPosition[k - 1]);
  }
  for (uint32_t v = 0; v < points.count; ++v) parent[v] = findRoot(parent, v);
  return parent;
}

size_t simplifyPrune(const PointSet& points, unsigned int* destination, const unsigned int* indices,
                     size_t indexCount, float targetError) {
  if (!checkTriangleCall(points, destination, indices, indexCount, targetError, nullptr)) return 0;
  const std::vector<uint32_t> component = componentOf(points, indices, indexCount);
  // Each component's bounding sphere: centred on its used vertices' box, radius to the farthest of them.
  std::vector<std::array<double, 6>> box(points.count,
                                         {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL});
  auto position = [&](uint32_t v) { return positionOf(points, v); };
  for (size_t i = 0; i < indexCount; ++i) {
    const std::array<double, 3> p = position(indices[i]);
    std::array<double, 6>& b = box[component[indices[i]]];
    for (int axis = 0; axis < 3; ++axis)
      b[axis] = std::min(b[axis], p[axis]), b[3 + axis] = std::max(b[3 + axis], p[axis]);
  }
  std::vector<double> radius(points.count, 0.0);
  for (size_t i = 0; i < indexCount; ++i) {
    const std::array<double, 3> p = position(indices[i]);
    const std::array<double, 6>& b = box[component[indices[i]]];
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) squared += std::pow(p[axis] - 0.5 * (b[axis] + b[3 + axis]), 2);
    radius[component[indices[i]]] = std::max(radius[component[indices[i]]], std::sqrt(squared));
  }
  const double bound =
      double(targetError) * capi::largestExtent(points.positions, points.stride, nullptr, points.count);
  std::vector<unsigned int> kept;
  for (size_t i = 0; i + 2 < indexCount; i += 3) {
    if (!(radius[component[indices[i]]] < bound)) kept.insert(kept.end(), indices + i, indices + i + 3);
  }
  std::copy(kept.begin(), kept.end(), destination);
  return kept.size();
}

PointSet pointSet(const float* positions, size_t count, size_t stride) {
  PointSet points;
  points.positions = positions;
  points.count = count;
  points.stride = stride;
  return points;
}

}  // namespace

}  // namespace lodkit::meshopt_compat

using lodkit::capi::DropInCall;
using lodkit::meshopt_compat::PointSet;
using lodkit::meshopt_compat::pointSet;

extern "C" {

size_t meshopt_simplify(unsigned int* destination, const unsigned int* indices, size_t index_count,
                        const float* vertex_positions, size_t vertex_count, size_t vertex_positions_stride,
                        size_t target_index_count, float target_error, unsigned int options,
                        float* result_error) {
  // The drop-in's own entry point (lodkit.h) has the same signature.
#if LODKIT_MESHOPT_ABI < 1000
  // The debug hooks describe the input, which the call may overwrite (destination == indices) and which
  // is read only once the call has checked it.
  const bool describe = lodkit::meshopt_compat::debugHooksSet() && indices != nullptr;
  const std::vector<unsigned int> input(indices, indices + (describe ? index_count : 0));
  const size_t written =
      lodkit_simplify(destination, indices, index_count, vertex_positions, vertex_count,
                      vertex_positions_stride, target_index_count, target_error, options, result_error);
  if (describe && lodkit_simplify_last_error()[0] == '\0') {
    const bool lockBorder = (options & 1u) != 0;  // meshopt_SimplifyLockBorder
    lodkit::meshopt_compat::writeDebugClassification(input.data(), input.size(), vertex_positions,
                                                     vertex_count, vertex_positions_stride, lockBorder);
  }
  return written;
#else
  return lodkit_simplify(destination, indices, index_count, vertex_positions, vertex_count,
                         vertex_positions_stride, target_index_count, target_error, options, result_error);
#endif
}

size_t meshopt_simplifyWithAttributes(unsigned int* destination, const unsigned int* indices,
                                      size_t index_count, const float* vertex_positions, size_t vertex_count,
                                      size_t vertex_positions_stride, const float* vertex_attributes,
                                      size_t vertex_attributes_stride, const float* attribute_weights,
                                      size_t attribute_count, const unsigned char* vertex_lock,
                                      size_t target_index_count, float target_error, unsigned int options,
                                      float* result_error) {
  return lodkit_simplifyWithAttributes(destination, indices, index_count, vertex_positions, vertex_count,
                                       vertex_positions_stride, vertex_attributes, vertex_attributes_stride,
                                       attribute_weights, attribute_count, vertex_lock, target_index_count,
                                       target_error, options, result_error);
}

size_t meshopt_simplifyWithUpdate(unsigned int* indices, size_t index_count, float* vertex_positions,
                                  size_t vertex_count, size_t vertex_positions_stride,
                                  float* vertex_attributes, size_t vertex_attributes_stride,
                                  const float* attribute_weights, size_t attribute_count,
                                  const unsigned char* vertex_lock, size_t target_index_count,
                                  float target_error, unsigned int options, float* result_error) {
  DropInCall call = {indices,           indices,
                     index_count,       vertex_positions,
                     vertex_count,      vertex_positions_stride,
                     vertex_attributes, vertex_attributes_stride,
                     attribute_weights, attribute_count,
                     vertex_lock,       target_index_count,
                     target_error,      options,
                     result_error,      vertex_positions,
                     vertex_attributes};
  return lodkit::capi::simplifyDropIn(call);
}

#if LODKIT_MESHOPT_ABI >= 1000
size_t meshopt_simplifySloppy(unsigned int* destination, const unsigned int* indices, size_t index_count,
                              const float* vertex_positions, size_t vertex_count,
                              size_t vertex_positions_stride, const unsigned char* vertex_lock,
                              size_t target_index_count, float target_error, float* result_error) {
  PointSet points = pointSet(vertex_positions, vertex_count, vertex_positions_stride);
  points.lock = vertex_lock;
  return lodkit::meshopt_compat::simplifySloppy(points, destination, indices, index_count, target_index_count,
                                                target_error, result_error);
}

size_t meshopt_simplifyPoints(unsigned int* destination, const float* vertex_positions, size_t vertex_count,
                              size_t vertex_positions_stride, const float* vertex_colors,
                              size_t vertex_colors_stride, float color_weight, size_t target_vertex_count) {
  PointSet points = pointSet(vertex_positions, vertex_count, vertex_positions_stride);
  points.colors = vertex_colors;
  points.colorStride = vertex_colors_stride;
  points.colorWeight = color_weight;
  return lodkit::meshopt_compat::simplifyPoints(points, destination, target_vertex_count);
}
#else
size_t meshopt_simplifySloppy(unsigned int* destination, const unsigned int* indices, size_t index_count,
                              const float* vertex_positions, size_t vertex_count,
                              size_t vertex_positions_stride, size_t target_index_count, float target_error,
                              float* result_error) {
  return lodkit::meshopt_compat::simplifySloppy(
      pointSet(vertex_positions, vertex_count, vertex_positions_stride), destination, indices, index_count,
      target_index_count, target_error, result_error);
}

size_t meshopt_simplifyPoints(unsigned int* destination, const float* vertex_positions, size_t vertex_count,
                              size_t vertex_positions_stride, size_t target_vertex_count) {
  return lodkit::meshopt_compat::simplifyPoints(
      pointSet(vertex_positions, vertex_count, vertex_positions_stride), destination, target_vertex_count);
}
#endif

size_t meshopt_simplifyPrune(unsigned int* destination, const unsigned int* indices, size_t index_count,
                             const float* vertex_positions, size_t vertex_count,
                             size_t vertex_positions_stride, float target_error) {
  return lodkit::meshopt_compat::simplifyPrune(
      pointSet(vertex_positions, vertex_count, vertex_positions_stride), destination, indices, index_count,
      target_error);
}

float meshopt_simplifyScale(const float* vertex_positions, size_t vertex_count,
                            size_t vertex_positions_stride) {
  if (vertex_positions == nullptr || vertex_positions_stride < 12) return 0.0f;
  return float(lodkit::capi::largestExtent(vertex_positions, vertex_positions_stride, nullptr, vertex_count));
}

}  // extern "C"
