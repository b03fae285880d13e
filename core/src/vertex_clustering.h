// The last resort (issue 14, item 4; SimplifyOptions::clusterFallback): when greedy collapsing stops short
// of a face target, vertex clustering finishes the job (Rossignac & Borrel 1993, "Multi-resolution 3D
// approximations for rendering complex scenes"), with attributes and placement from the paper's metric.
//
// Vertices fall into the cells of a uniform grid over the bounding box; the grid's resolution is the
// largest whose clustered mesh has at most the target's faces (binary search: the count grows with the
// resolution), or the smallest that keeps a face at all. Each cell's vertices become one vertex, placed at
// the minimum of the sum of its faces' plane quadrics (Garland & Heckbert 1997 — the geometric part of the
// quadric; the cell's mean when that is ill-conditioned or leaves the cell), or at a locked member's
// position. Wedges of one cell are unified where an edge inside the cell had no discontinuity across it
// (Hoppe 1999, Figure 5, applied to every edge the cell swallows), so creases and seams between cells
// survive; each unified wedge takes its members' area-weighted mean attributes, clamped and renormalized
// (section 4). Faces with two corners in one cell vanish, as do repeats of a face (same cells, same
// winding, same material). Optimal placement only: the new vertices are not input vertices.
#pragma once

#include <cstddef>

#include "lodkit/wedge_mesh.h"

namespace lodkit::detail {

// Clusters *mesh (compacted, input units) down to at most `target` faces where a grid allows it, compacted
// again. Returns false, leaving *mesh untouched, when no grid leaves fewer faces than it has (a
// tetrahedron: one cell keeps none, any finer grid all four). Deterministic; O(F log F) per resolution
// tried, about 25 resolutions.
bool clusterToTarget(WedgeMesh* mesh, size_t target);

}  // namespace lodkit::detail
