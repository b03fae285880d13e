// sampling.h — seeded, platform-independent sampling of points uniformly by area on a triangle mesh.
// Internal to lodkit_core (used by the error measure, measure.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lodkit::detail {

// splitmix64 (Steele, Lea, Flood 2014; the seeding generator of xoshiro): one 64-bit add and a
// bijective mix per draw. It passes BigCrush, has period 2^64, and — unlike std::*_distribution, whose
// algorithms are implementation-defined — gives the same stream on every platform.
struct SplitMix64 {
  uint64_t state = 0;

  uint64_t next();
  // Uniform in [0, 1): the top 53 bits scaled by 2^-53, so every value is an exact double.
  double nextUnit();
};

// Prefix sums of face areas: cumulativeArea[f] = area(0) + … + area(f), in double. Faces are the
// triangles (indices[3f], indices[3f+1], indices[3f+2]) over xyz-packed positions; the caller has
// checked the indices. Output size: faceCount.
void buildCumulativeArea(const float* positions, const uint32_t* indices, size_t faceCount,
                         std::vector<double>* cumulativeArea);

struct SurfaceSample {
  double point[3] = {0.0, 0.0, 0.0};
  double barycentric[3] = {0.0, 0.0, 0.0};  // weights of the face's corners 0, 1, 2
  uint32_t face = 0;
};

// Draws one point uniformly by area. The face is the first whose cumulative area exceeds u·total
// (binary search, so zero-area faces are never chosen); the point inside it uses the standard
// square-root map (Osada et al. 2002, "Shape distributions", eq. 1):
//   P = (1 − √r1)·A + √r1·(1 − r2)·B + √r1·r2·C,   r1, r2 uniform in [0, 1),
// whose Jacobian is constant over the triangle, hence uniform density. Three draws from *rng per call.
// Precondition: the last cumulative area is > 0.
SurfaceSample drawSurfaceSample(const float* positions, const uint32_t* indices,
                                const std::vector<double>& cumulativeArea, SplitMix64* rng);

// The draws of one sample, before its face is chosen (drawSurfaceSamples' working memory).
struct PendingSample {
  double target;  // u·total area
  double r1, r2;
  uint32_t index;  // position in the output
};

// The same `count` samples, in the same order, as `count` calls of drawSurfaceSample — but the face
// searches run in ascending order of their targets, so each starts where the last ended and walks the
// cumulative areas (and, on meshes stored in a coherent order, the vertices) front to back.
// samples: count entries, written. pending: resized to count; pass the same vector every call so
// its memory is reused.
void drawSurfaceSamples(const float* positions, const uint32_t* indices,
                        const std::vector<double>& cumulativeArea, SplitMix64* rng, size_t count,
                        SurfaceSample* samples, std::vector<PendingSample>* pending);

}  // namespace lodkit::detail
