#include "sampling.h"

#include <algorithm>
#include <cmath>

namespace lodkit::detail {

uint64_t SplitMix64::next() {
  state += 0x9E3779B97F4A7C15ull;
  uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::nextUnit() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

namespace {

double triangleArea(const float* positions, const uint32_t* corners) {
  const float* a = positions + 3 * static_cast<size_t>(corners[0]);
  const float* b = positions + 3 * static_cast<size_t>(corners[1]);
  const float* c = positions + 3 * static_cast<size_t>(corners[2]);
  double ab[3], ac[3];
  for (int axis = 0; axis < 3; ++axis) {
    ab[axis] = static_cast<double>(b[axis]) - a[axis];
    ac[axis] = static_cast<double>(c[axis]) - a[axis];
  }
  const double nx = ab[1] * ac[2] - ab[2] * ac[1];
  const double ny = ab[2] * ac[0] - ab[0] * ac[2];
  const double nz = ab[0] * ac[1] - ab[1] * ac[0];
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

}  // namespace

void buildCumulativeArea(const float* positions, const uint32_t* indices, size_t faceCount,
                         std::vector<double>* cumulativeArea) {
  cumulativeArea->resize(faceCount);
  double total = 0.0;
  for (size_t face = 0; face < faceCount; ++face) {
    total += triangleArea(positions, indices + 3 * face);
    (*cumulativeArea)[face] = total;
  }
}

SurfaceSample drawSurfaceSample(const float* positions, const uint32_t* indices,
                                const std::vector<double>& cumulativeArea, SplitMix64* rng) {
  const double total = cumulativeArea.back();
  const double target = rng->nextUnit() * total;
  auto chosen = std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), target);
  // u·total rounds to total when u is within an ulp of 1; the last face of non-zero area is then
  // the one upper_bound would have found with exact arithmetic.
  if (chosen == cumulativeArea.end())
    chosen = std::lower_bound(cumulativeArea.begin(), cumulativeArea.end(), total);

  SurfaceSample sample;
  sample.face = static_cast<uint32_t>(chosen - cumulativeArea.begin());
  const double rootR1 = std::sqrt(rng->nextUnit());
  const double r2 = rng->nextUnit();
  sample.barycentric[0] = 1.0 - rootR1;
  sample.barycentric[1] = rootR1 * (1.0 - r2);
  sample.barycentric[2] = rootR1 * r2;

  const uint32_t* corners = indices + 3 * static_cast<size_t>(sample.face);
  for (int axis = 0; axis < 3; ++axis) {
    double coordinate = 0.0;
    for (int corner = 0; corner < 3; ++corner)
      coordinate += sample.barycentric[corner] * positions[3 * static_cast<size_t>(corners[corner]) + axis];
    sample.point[axis] = coordinate;
  }
  return sample;
}

}  // namespace lodkit::detail
