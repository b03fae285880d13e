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

namespace {

// The first face whose cumulative area exceeds target: std::upper_bound, started at `from` when the
// caller knows every earlier face's cumulative area is ≤ target. u·total rounds to total when u is
// within an ulp of 1; the last face of non-zero area (the first whose cumulative area is the total)
// is then the one exact arithmetic would have chosen.
uint32_t chooseFace(const std::vector<double>& cumulativeArea, size_t from, double target) {
  const auto begin = cumulativeArea.begin() + static_cast<std::ptrdiff_t>(from);
  auto chosen = std::upper_bound(begin, cumulativeArea.end(), target);
  if (chosen == cumulativeArea.end())
    chosen = std::lower_bound(begin, cumulativeArea.end(), cumulativeArea.back());
  return static_cast<uint32_t>(chosen - cumulativeArea.begin());
}

SurfaceSample sampleInFace(const float* positions, const uint32_t* indices, uint32_t face, double r1,
                           double r2) {
  SurfaceSample sample;
  sample.face = face;
  const double rootR1 = std::sqrt(r1);
  sample.barycentric[0] = 1.0 - rootR1;
  sample.barycentric[1] = rootR1 * (1.0 - r2);
  sample.barycentric[2] = rootR1 * r2;

  const uint32_t* corners = indices + 3 * static_cast<size_t>(face);
  for (int axis = 0; axis < 3; ++axis) {
    double coordinate = 0.0;
    for (int corner = 0; corner < 3; ++corner)
      coordinate += sample.barycentric[corner] * positions[3 * static_cast<size_t>(corners[corner]) + axis];
    sample.point[axis] = coordinate;
  }
  return sample;
}

}  // namespace

SurfaceSample drawSurfaceSample(const float* positions, const uint32_t* indices,
                                const std::vector<double>& cumulativeArea, SplitMix64* rng) {
  const double target = rng->nextUnit() * cumulativeArea.back();
  const double r1 = rng->nextUnit();
  const double r2 = rng->nextUnit();
  return sampleInFace(positions, indices, chooseFace(cumulativeArea, 0, target), r1, r2);
}

void drawSurfaceSamples(const float* positions, const uint32_t* indices,
                        const std::vector<double>& cumulativeArea, SplitMix64* rng, size_t count,
                        SurfaceSample* samples, std::vector<PendingSample>* pending) {
  pending->resize(count);
  for (size_t i = 0; i < count; ++i) {
    PendingSample& draw = (*pending)[i];
    draw.target = rng->nextUnit() * cumulativeArea.back();
    draw.r1 = rng->nextUnit();
    draw.r2 = rng->nextUnit();
    draw.index = static_cast<uint32_t>(i);
  }
  // Keys are distinct (the index breaks ties), so the order is the same with any sort algorithm.
  std::sort(pending->begin(), pending->end(), [](const PendingSample& a, const PendingSample& b) {
    return a.target != b.target ? a.target < b.target : a.index < b.index;
  });
  uint32_t previousFace = 0;
  for (const PendingSample& draw : *pending) {
    previousFace = chooseFace(cumulativeArea, previousFace, draw.target);
    samples[draw.index] = sampleInFace(positions, indices, previousFace, draw.r1, draw.r2);
  }
}

}  // namespace lodkit::detail
