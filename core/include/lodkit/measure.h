// lodkit/measure.h — how far apart two meshes are, in geometry and in attributes (Hoppe 1999, section 7).
//
// The measure of the paper, in the manner of Metro [Cignoni et al. 1998]: N points are sampled uniformly
// by area on mesh A and projected to their closest points on mesh B; then N points are sampled on B and
// projected on A. Both sets of distances are combined into one rms (L2) and one max (L∞). Attributes
// are interpolated linearly at both ends of every projection — each face corner with its own vertex's
// value, so a seam or crease (vertices that share a position but not their attributes) is respected —
// and their deviations are combined the same way.
//
// Deterministic on any number of threads: the same inputs and options give bit-identical results on every
// platform (own PRNG, no hashing, no address-dependent order; -ffp-contract=off). Angles go through the
// C library's atan2, whose last bit may differ between platforms; every other figure is plain IEEE
// arithmetic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "lodkit/attributes.h"
#include "lodkit/status.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit {

struct MeasureOptions {
  // Points sampled on each mesh (so 2 × samples projections in all). Measured on bunny00 against
  // meshoptimizer LODs of 1 % and 10 % of its faces, seeds 1–3: at 1 M samples the rms agreed to
  // 0.03 % and the max to 1.5 %; at 10 K samples to 0.7 % and 15 %. The max is the noisier figure
  // because it depends on whether a sample lands near the worst spot.
  // At most: a direction whose closest-point queries would cost more than about 128 triangle tests each
  // (slivers sharing a vertex, which no bounding box separates: a TRIANGLE_FAN of 100,000 faces costs
  // 7,500) is sampled proportionally less, so the measure's time stays linear in `samples`; the
  // result's per-direction sample counts and rmsRelativeStandardError say what it used.
  size_t samples = 1'000'000;
  // Seeds the sampling of both directions (the direction from the simplified mesh back to the original
  // uses a stream derived from it). Equal seeds give equal samples.
  uint64_t seed = 1;
  // Threads: 0 = every core; the two directions run on one each when there are two. The result is the
  // same for every value.
  unsigned threads = 0;
  // Also project every vertex faces use (at most `samples` per direction, evenly strided), for the
  // max only: random samples find a surface's worst spot only by landing near it, and between a mesh
  // and its simplification the worst spots are at or near vertices (where a collapse moved one, where
  // a feature was cut). On the default chains of ShapeCollection, cow, fandisk, pirate and bunny00 (40
  // levels, against 400,000 samples with probes) the max was off by 12 % on average and 50 % at worst
  // with the former default of 10,000–50,000 samples and no probes, and is off by 1.7 % on average
  // and 16 % at worst with 4,000–25,000 samples and probes (callgrind of `lodkit lods --threads 1`:
  // bunny00's measure 821 M → 690 M instructions, ShapeCollection's 1,725 M → 752 M). The rms is from
  // the random samples only.
  bool probeVertices = true;
};

// The samples per direction a chain measures each level with when its caller does not say (lodkit lods,
// the C ABI): one per eight faces of the original, 4,000 to 25,000, and as many vertex probes at most
// (MeasureOptions::probeVertices), which carry the max. Against 400,000 samples on the 40 levels of
// probeVertices' note the rms is off by 1.2 % on average and 6.6 % at worst (it was 0.7 % and 3.8 % at
// the former 10,000–50,000); MeasureResult::rmsRelativeStandardError says it per level. The max as said
// there. The measure's cost is linear in samples + probes.
size_t defaultMeasureSamples(size_t originalFaces);

// Distances of the points sampled on one mesh to their closest points on the other.
struct OneSidedDistance {
  size_t samples = 0;
  double rms = 0.0;  // sqrt(mean of squared distances)
  double max = 0.0;  // the one-sided Hausdorff distance, as far as the samples see it
};

// Deviation of one attribute group between the value at each sample and the value interpolated at its
// closest point on the other mesh, both directions combined.
//   Color, Texcoord, Weight, Generic: Euclidean distance over all the group's floats.
//   Normal: Euclidean distance after both vectors are renormalized to unit length.
//   Tangent: as Normal, on xyz only (w, the handedness sign, is not compared).
// A vector that interpolates to zero length (opposite normals cancelling) is compared as the zero
// vector, at an angle of 90° to anything.
struct AttributeDeviation {
  AttributeKind kind = AttributeKind::Generic;
  uint32_t width = 0;
  double rms = 0.0;
  double max = 0.0;
  double meanAngleDegrees = 0.0;  // Normal and Tangent only: mean angle between the two unit vectors
  double maxAngleDegrees = 0.0;   // Normal and Tangent only
};

struct MeasureResult {
  Status status;
  // Both directions combined: rms over all 2 × samples distances, max over all of them. Input units.
  double rmsDistance = 0.0;
  double maxDistance = 0.0;
  // The same, divided by `diagonal` (so 0.001 is 0.1 % of the original's bounding-box diagonal).
  double relativeRmsDistance = 0.0;
  double relativeMaxDistance = 0.0;
  // How far the rms may be from the rms of infinitely many samples: its estimated standard error,
  // relative (0.01: the rms is good to about ±1 %, two standard errors ±2 %). Shrinks as 1/√samples.
  double rmsRelativeStandardError = 0.0;
  // The symmetric Hausdorff distance seen by the samples: the larger of the two one-sided maxima
  // (equal to maxDistance, named for callers who ask for it).
  double hausdorffDistance = 0.0;
  OneSidedDistance originalToSimplified;  // samples on the original, projected on the simplified mesh
  OneSidedDistance simplifiedToOriginal;
  // Bounding-box diagonal of the original's vertices that faces use.
  double diagonal = 0.0;
  std::vector<AttributeDeviation> attributes;  // one per schema group, in schema order
};

// Measures how far `simplified` deviates from `original`. Both meshes are borrowed for the call.
// Preconditions (each violation returns a status naming the mesh, array and element):
//   - both meshes have the same schema: the same number of groups, with equal kinds and widths in order
//     (bounds may differ) — InvalidArgument otherwise;
//   - positions.size() is a multiple of 3, attributes.size() = vertexCount × m, indices.size() is a
//     multiple of 3 — SizeMismatch; every index < vertexCount — IndexOutOfRange;
//   - positions and attributes are finite — NonFinite;
//   - each mesh has at least one face of non-zero area — EmptyMesh; options.samples > 0 —
//     InvalidArgument.
// Zero-area faces are never sampled but can be the closest point of a sample.
// Memory: about 85 bytes per face of each mesh (40 more while its BVH is built) plus a fixed block of
// 65,536 samples (≈ 4.7 MB); time O(faces × log(faces) + samples × log(faces)).
MeasureResult measureDeviation(const IndexedMesh& original, const IndexedMesh& simplified,
                               const MeasureOptions& options);

// An original prepared once for measuring several meshes against it (a chain's levels): its validated
// arrays, area table and BVH. It borrows `original`, which must outlive it unchanged.
struct MeasureReference;

// Prepares `original` (the preconditions and statuses of measureDeviation for the original mesh).
Status prepareMeasureReference(const IndexedMesh& original, std::shared_ptr<const MeasureReference>* out);

// measureDeviation against a prepared original: the same result as measuring against its mesh.
MeasureResult measureDeviation(const MeasureReference& original, const IndexedMesh& simplified,
                               const MeasureOptions& options);

}  // namespace lodkit
