// grid_clustering.h — uniform-grid vertex clustering for meshopt_simplifySloppy and
// meshopt_simplifyPoints (Rossignac & Borrel 1993, "Multi-resolution 3D approximations for rendering
// complex scenes"): vertices fall into the cells of a grid of `resolution`³ cells over the bounding box's
// largest side; each cell becomes one of its member vertices.
//
// Unlike the core's last resort (core/src/vertex_clustering.h), which places a new vertex per cell and
// keeps attribute seams, these keep caller vertices (meshoptimizer's contract: output indices name input
// vertices) and ignore attributes other than point colours.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lodkit::meshopt_compat {

struct PointSet {
  const float* positions = nullptr;
  size_t stride = 12;  // bytes between vertices
  size_t count = 0;
  const unsigned char* lock = nullptr;  // optional: a locked vertex (bit 0) is a cell of its own
  const float* colors = nullptr;        // optional, 3 floats per vertex (meshopt_simplifyPoints)
  size_t colorStride = 0;
  float colorWeight = 0.0f;
  // Filled by placeInUnitBox: positions with the bounding box's corner at the origin, in units of its
  // largest side ([0, 1] on every axis, which is what grids and errors are measured in).
  std::vector<std::array<double, 3>> unit;
};

// Fills points->unit (non-finite coordinates become 0; callers refuse them first).
void placeInUnitBox(PointSet* points);

// Vertex v's position, in double.
std::array<double, 3> positionOf(const PointSet& points, size_t vertex);

// A grid: cells of side 1/resolution (in units of the bounding box's largest side), shifted by
// offset × that side. Resolutions are real numbers, so a search can land close to any target count
// rather than jump between integer grids (a step from r to r + 1 changes the count by about 2/r of it).
struct Grid {
  double resolution = 1.0;  // in (0, 1024]; below 1 every vertex falls in one cell
  double offset = 0.0;      // in [0, 1)
};

// The finest grid of `offset`, with a resolution in [lowest, 1024], for which `count(grid)` ≤ target;
// `lowest` when even it exceeds the target. Counts of cells and of clustered triangles grow about as
// the square of the resolution while cells are coarser than the mesh (a surface's cells), so each step
// guesses resolution × √(target / count) from the finest grid that fits, kept inside the bracket; every
// other step bisects instead (the power law fails where cells get as fine as the vertices). The search
// stops within 1 % below the target: about six counts where bisection needs sixteen.
template <typename CountAt>
Grid finestGridWithin(size_t target, double lowest, double offset, CountAt count) {
  Grid fits{lowest, offset}, exceeds{1024.0, offset};
  double fitsCount = double(count(fits));
  if (fitsCount > double(target)) return fits;
  for (int step = 0; step < 24 && fitsCount < 0.99 * double(target); ++step) {
    const double width = exceeds.resolution - fits.resolution;
    if (width < 1e-4 * fits.resolution) break;
    double next = fits.resolution + 0.5 * width;
    if (step % 2 == 0) {
      const double guess = fits.resolution * std::sqrt(double(target) / std::max(fitsCount, 1.0));
      next = std::min(std::max(guess, fits.resolution + 0.02 * width), exceeds.resolution - 0.02 * width);
    }
    const Grid middle{next, offset};
    const double middleCount = double(count(middle));
    if (middleCount <= double(target)) {
      fits = middle, fitsCount = middleCount;
    } else {
      exceeds = middle;
    }
  }
  return fits;
}

// Per vertex, its cell's key on `grid` (locked vertices get keys no cell shares), into *keys.
void cellKeys(const PointSet& points, const Grid& grid, std::vector<uint64_t>* keys);

// Per vertex, a dense cell number 0..cells-1 in order of first appearance; returns the cell count.
size_t numberCells(const std::vector<uint64_t>& keys, std::vector<uint32_t>* cellOf);

// The triangles of `indices` whose three corners lie in three different cells (an upper bound on what
// clustering keeps: repeats are removed only by emitTriangles).
size_t countClusteredTriangles(const std::vector<uint64_t>& keys, const unsigned int* indices,
                               size_t indexCount);

// What a clustering costs: the largest representative's rms distance to its cell's face planes, and
// the sum over cells of the area-weighted squared distances (the clustering's quadric error, which
// ranks candidate grids), both relative to the bounding box's largest side.
struct ClusterError {
  double maxRms = 0.0;
  double total = 0.0;
};

// Sloppy simplification on one grid, its first half: each cell's representative is the member vertex
// with the least squared distance to its cell's face planes (Garland & Heckbert 1997 quadrics,
// area-weighted), ties to the lowest index.
struct Clustering {
  std::vector<uint32_t> cellOf;          // per vertex
  std::vector<uint32_t> representative;  // per cell
  ClusterError error;
};
Clustering clusterVertices(const PointSet& points, const unsigned int* indices, size_t indexCount,
                           const Grid& grid);

// Its second half: faces across three cells, corners replaced by representatives, repeats removed,
// winding kept, written to destination (room for indexCount; may alias indices); returns the count.
size_t emitTriangles(const Clustering& clustering, const unsigned int* indices, size_t indexCount,
                     unsigned int* destination);

// Point clustering on one grid: each cell keeps the member nearest the cell's mean (positions
// relative to the largest side, colours × colorWeight). Writes one vertex per cell, in order of first
// appearance, and returns the count.
size_t clusterPoints(const PointSet& points, const Grid& grid, unsigned int* destination);

}  // namespace lodkit::meshopt_compat
