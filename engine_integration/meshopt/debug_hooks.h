// debug_hooks.h — meshoptimizer 0.18's debug outputs of meshopt_simplify, which debug builds of its
// gltfpack read to draw `-sd` (vertex kinds as points, border and seam loops as lines). lodkit_meshopt's
// 0.18 ABI defines them (meshopt_simplifyDebugKind / Loop / LoopBack, pointers the caller sets to arrays
// of vertex_count entries) and fills them from the input as meshoptimizer classifies it.
#pragma once

#include <cstddef>

namespace lodkit::meshopt_compat {

// Whether the caller set any of the three pointers.
bool debugHooksSet();

// Writes, where the caller set the pointers: per vertex its kind (0 manifold, 1 border: on an edge only
// one face uses, 2 seam: sharing its position with another vertex, 4 locked: a border vertex under
// LockBorder), and for border and seam vertices the next (loop) and previous (loopback) vertex along
// the border, ~0u where there is none. Vertices that share a position are one vertex for borders, as
// in meshoptimizer.
void writeDebugClassification(const unsigned int* indices, size_t indexCount, const float* positions,
                              size_t vertexCount, size_t stride, bool lockBorder);

}  // namespace lodkit::meshopt_compat
