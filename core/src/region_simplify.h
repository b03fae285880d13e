// Large meshes on every core, with the same output for any thread count (issue 13, item 4; the scheme of
// meshoptimizer's cluster-LOD demo and of Nanite's build):
//
//   repeat: partition → simplify the regions in parallel, their shared borders frozen → stitch
//   then: one ordinary pass over what is left
//
// The regions are fixed by the mesh alone — runs of kRegionFaces faces along the Morton order of their
// centroids in the unit cube, every other pass shifted by half a run — never by the thread count, so the
// output bytes are the same on one thread, on many, and in WebAssembly. Each region is a wedge mesh of its
// faces, simplified in the whole mesh's normalization and attribute weights (Setup) with every vertex it
// shares with another region frozen (no collapse touches it), while its collapses cost at most one bound
// for the whole pass and down to half its faces (or the target density): the bound keeps the passes in
// the global greedy order, the floor keeps regions from collapsing around their frozen borders. Every
// pass's partition is shifted along the curve, so last pass's borders are inside this pass's regions.
// Memoryless, each pass's quadrics are those of the faces it starts from, exactly what a memoryless run
// would have there; measured, the output's rms stays within ±1 % of one whole-mesh run (2 M-face colour
// grid and 1.2 M-face bumpy sphere at 1/10 and 1/100, bench/quality --large). Memory-based runs, and
// Endpoints placement (whose refinement reads the whole merge history), stay one pass.
#pragma once

#include "collapse_engine.h"

namespace lodkit::detail {

// Meshes at least this large are simplified in regions; regions have about kRegionFaces faces.
constexpr size_t kRegionMinFaces = 200'000;
constexpr size_t kRegionFaces = 65'536;

// Whether simplify() takes the region path for this mesh and these options.
bool usesRegions(const WedgeMesh& mesh, const SimplifyOptions& options);

// simplify() by regions (precondition: usesRegions). On SimplifyOptions::threads threads; the result
// and *mesh are identical for every thread count. Counters (collapses, evaluations, vetoes) add up every
// pass; maxError is the largest of them.
SimplifyResult simplifyInRegions(WedgeMesh* mesh, const SimplifyOptions& options);

}  // namespace lodkit::detail
