// surface_projection.h — points sampled on one mesh and projected to their closest points on another.
// Internal to lodkit_core: the error measure (measure.cpp) sums what the projections show, the attribute
// fit (attribute_fit.cpp) solves against them.
//
// Samples are drawn and projected in blocks; a block is reordered along a Morton curve before projection
// so consecutive queries fall near each other, which lets each query start from the previous one's
// triangle (a tight first bound) and keeps the BVH path in cache. The order depends only on the samples,
// so every result built on it stays deterministic.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bvh.h"
#include "lodkit/measure.h"
#include "lodkit/status.h"
#include "lodkit/wedge_mesh.h"
#include "sampling.h"

namespace lodkit {

namespace detail {

// Samples drawn, sorted and projected together: large enough that neighbours along the Morton curve
// are a few triangles apart on million-face meshes, small enough (≈ 4.7 MB) to stay out of the way.
constexpr size_t kBlockSamples = size_t{1} << 16;

// What a mesh needs in order to be sampled and projected onto.
struct MeasuredMesh {
  const IndexedMesh* mesh = nullptr;
  std::vector<double> cumulativeArea;
  TriangleBvh bvh;
  double boundsMin[3] = {0.0, 0.0, 0.0};
  double boundsMax[3] = {0.0, 0.0, 0.0};
};

// Checks what measureDeviation's contract asks of one mesh (sizes, indices in range, finite values, at
// least one face); `name` ("original", "simplified") starts every message.
Status validateMesh(const IndexedMesh& mesh, const char* name);
// Both meshes carry the same attribute groups (kind and width, in order).
Status validateSchemas(const AttributeSchema& original, const AttributeSchema& simplified);
// The failure for a mesh whose faces all have zero area.
Status noArea(const char* name);

// Area table and BVH of a validated mesh, which it borrows.
void prepareMesh(const IndexedMesh& mesh, MeasuredMesh* prepared);
bool hasArea(const MeasuredMesh& mesh);

// A point's position along the Morton curve over the mesh's bounding box, 21 bits per axis interleaved
// (x lowest): nearby points get nearby codes, mostly.
uint64_t mortonCode(const double point[3], const MeasuredMesh& bounds);

// Attribute vector of a mesh at a point of one face: Σ barycentric[k] × value of corner k's vertex.
void interpolateAttributes(const IndexedMesh& mesh, uint32_t face, const double barycentric[3],
                           uint32_t width, double* out);

// Working memory of one direction of projections, reused block after block.
struct ProjectionBuffers {
  struct OrderedSample {
    uint64_t code;
    uint32_t index;  // within the block: makes every key distinct, so the sorted order is unique
    bool operator<(const OrderedSample& other) const {
      return code != other.code ? code < other.code : index < other.index;
    }
  };
  std::vector<SurfaceSample> samples;
  std::vector<PendingSample> pending;
  std::vector<OrderedSample> order;
};

// Sizes *buffers for directions of up to `samples` samples.
void reserveProjection(size_t samples, ProjectionBuffers* buffers);

// The samples a direction from `from` to `to` can afford out of `requested`. Closest-point queries cost
// a few tens of triangle tests on ordinary meshes, but the AABB tree cannot separate slivers that share a
// vertex: on a 100,000-face TRIANGLE_FAN a query near the centre's diagonal tests about a quarter of the
// fan, and the measure went quadratic. A direction whose 64 pilot queries (drawn from their own stream
// derived from `seed`, in random order so dearer than Morton-ordered ones) average more than 128 tests
// each gets proportionally fewer samples, so its time stays at about 128 tests per asked-for sample.
// Pilot averages measured on every level of the default chains (lodkit lods): bunny00 5.4, armadillo at
// most 6.5, fandisk 11.6, pirate 11.3, 2CylinderEngine's meshes 18.4; a 20,000-face fan 1,564 against
// the fan and 166 against its 10 % level, a 100,000-face one 7,512 and 793.
size_t affordableSamples(const MeasuredMesh& from, const MeasuredMesh& to, size_t requested, uint64_t seed,
                         ProjectionBuffers* buffers);

// Draws the next min(count, kBlockSamples) samples of *rng on `from` into buffers->samples and sorts
// their indices along the Morton curve into buffers->order; returns how many it drew.
size_t drawOrderedBlock(const MeasuredMesh& from, size_t count, SplitMix64* rng, ProjectionBuffers* buffers);

// Draws `count` samples on `from` (uniform by area, from *rng) and calls visit(sample, closest) with each
// one's closest point on `to`, in Morton order within each block of kBlockSamples.
template <class Visit>
void projectSamples(const MeasuredMesh& from, const MeasuredMesh& to, size_t count, SplitMix64* rng,
                    ProjectionBuffers* buffers, Visit&& visit) {
  uint32_t hintSlot = 0;
  for (size_t done = 0; done < count;) {
    const size_t blockSize = drawOrderedBlock(from, count - done, rng, buffers);
    for (size_t rank = 0; rank < blockSize; ++rank) {
      const SurfaceSample& sample = buffers->samples[buffers->order[rank].index];
      const ClosestPoint closest = findClosestPoint(to.bvh, sample.point, hintSlot);
      hintSlot = closest.slot;
      visit(sample, closest);
    }
    done += blockSize;
  }
}

}  // namespace detail

// An original prepared once (lodkit/measure.h): its validated arrays, area table and BVH.
struct MeasureReference {
  detail::MeasuredMesh measured;
};

}  // namespace lodkit
