// optimize.h — meshoptimizer post-passes on a primitive (internal).
#pragma once

#include <vector>

#include "lodkit/asset.h"

namespace lodkit {

// ACMR (average cache miss ratio: transformed vertices per triangle) of an index list, for a 16-entry
// FIFO as meshopt_analyzeVertexCache models it; 0 for no triangles.
double averageCacheMissRatio(const std::vector<uint32_t>& indices, size_t vertexCount);

// Reorders triangles for the vertex cache (meshopt_optimizeVertexCache; above valence 256,
// meshopt_optimizeVertexCacheFifo, linear where the former is quadratic in valence), optionally for overdraw
// (meshopt_optimizeOverdraw, threshold 1.05: at most 5 % worse ACMR), then vertices in first-use order
// (meshopt_optimizeVertexFetchRemap) with every stream, joint set and morph delta remapped alike;
// vertices no triangle uses are dropped.
void optimizePrimitive(Primitive* primitive, bool overdraw);

// The same for several index lists over one vertex buffer (the shared-vertices layout): each list is
// reordered for the cache on its own, then the vertices are put in first-use order over all lists
// (levels[0]'s first), and every list is remapped.
void optimizeSharedPrimitive(Primitive* vertices, std::vector<std::vector<uint32_t>>* levels, bool overdraw);

}  // namespace lodkit
