// lodkit/attribute_fit.h — a simplified mesh's attributes re-solved against the original (issue 17).
//
// The collapses place each wedge's attributes from its quadric at collapse time (Hoppe 1999, section 4),
// so a vertex's values are the best for the faces it was built from, not for the surface it now stands
// for. The fit re-solves every vertex's attribute vector, with positions and connectivity fixed, so that
// the simplified mesh reproduces the original's attributes where the error measure compares them
// (lodkit/measure.h): the fitting step of progressive meshes (Hoppe 1996, section 4.3, E_scalar) on the
// 1999 wedge mesh. An IndexedMesh vertex is a wedge, so a seam's or crease's sides are solved separately
// while the corners that share a wedge share its solution.
//
// Measured (bench/README, "Final attribute fit"): 5–8 % lower normal rms on bunny00 at every ratio from
// 50 % to 1 %, 2–5 % lower colour rms on the colour grid, 1–21 % on pirate, ±0 on fandisk; the geometry
// is untouched.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lodkit/measure.h"
#include "lodkit/status.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit {

struct AttributeFitOptions {
  // Quadrature points per simplified face, each projected to its closest point on the original; 0 =
  // automatic: 3 (the fewest that integrate the mass matrix exactly), more on small meshes so that there
  // are at least minPoints in all (up to 64 per face). Any other value is rounded to the nearest rule
  // (3, or n² for n = 2..8).
  unsigned pointsPerFace = 0;
  size_t minPoints = 20'000;
  // Per schema group: 1 = refit, 0 = keep as it is (skin joints and weights, which follow their source
  // vertex). Empty: every group. Tangent w (the handedness sign) is always kept.
  std::vector<uint8_t> fitGroups;
  // Threads: 0 = every core. The result is the same for every value.
  unsigned threads = 0;
};

struct AttributeFitResult {
  Status status;
  size_t points = 0;           // closest-point queries made
  unsigned pointsPerFace = 0;  // the rule used
  size_t fittedVertices = 0;   // vertices the points constrain (the others keep their values)
  size_t iterations = 0;       // conjugate-gradient iterations, summed over the refitted floats
  // Per schema group (0 for a group not refitted), over the fit's own points and before section 4's
  // constraints (renormalization, clamping): rms of the simplified mesh's attribute against the
  // original's at the closest point, before and after the solve.
  std::vector<double> rmsBefore, rmsAfter;
};

// Refits the attributes of *simplified against `original` (see the top of this file). Preconditions and
// statuses as measureDeviation's, plus fitGroups' size (SizeMismatch), except that a simplified mesh
// whose faces all have zero area is no error: it has no surface to fit, and keeps its values
// (fittedVertices = 0). *simplified is unchanged unless the status is ok. Positions, indices, materials and sources are never touched. Memory: (6 + 3w) × 8
// bytes per simplified face (w the refitted floats per vertex) plus the sparse matrix (≈ 7 entries per
// vertex); time O(points × log(original faces)) for the projections plus one sparse solve per refitted
// float, whose conjugate-gradient iterations stay in the tens (a mass matrix is well conditioned).
AttributeFitResult fitAttributes(const MeasureReference& original, IndexedMesh* simplified,
                                 const AttributeFitOptions& options);
AttributeFitResult fitAttributes(const IndexedMesh& original, IndexedMesh* simplified,
                                 const AttributeFitOptions& options);

}  // namespace lodkit
