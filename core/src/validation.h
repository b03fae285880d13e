// Whole-structure checks of the collapse engine's state, for tests (after every collapse) and debugging,
// as CGAL's edge-collapse loop does in its expensive-checks mode. Each returns "" when the state is
// consistent, else a message naming the first broken invariant and the element. O(mesh size) per call.
#pragma once

#include <string>

#include "collapse_engine.h"

namespace lodkit::detail {

// Faces, twins, corner rings, vertex flags, the live-face count and the heap agree with each other:
// a live face has three distinct live vertices; twins are mutual, live and reversed; every vertex's ring
// holds exactly its live corners; boundary and dead flags match the rings; heap entries are canonical
// half-edges of live faces.
std::string checkConnectivity(const SimplifyContext& ctx);

// Memoryless: every live wedge's stored quadric equals one rebuilt from the current faces, bit for bit.
// Memory-based: every live wedge's quadric is finite. Leaves the stored quadrics as they were.
std::string checkQuadrics(SimplifyContext& ctx);

}  // namespace lodkit::detail
