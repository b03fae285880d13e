// Jittered copies of a mesh, for comparisons that single runs cannot decide: where many collapses cost
// nearly the same (symmetric tessellations), roundoff picks their order and moves one run's error by
// several per cent either way (bench/README.md, "Comparing builds"); means over jittered copies do not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace lodkit::test {

// Moves every position (x, y, z triples) by up to 1e-6 of the largest extent, pseudo-randomly from the seed
// and the position's own bits, so vertices that share a position (seams) still share it.
inline void jitterPositions(std::vector<float>* positions, uint64_t seed) {
  std::vector<float>& p = *positions;
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < p.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], p[i]);
    hi[i % 3] = std::max(hi[i % 3], p[i]);
  }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  for (size_t v = 0; 3 * v + 2 < p.size(); ++v) {
    uint64_t state = seed * 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < 3; ++k) {
      uint32_t bits;
      std::memcpy(&bits, &p[3 * v + k], sizeof bits);
      state = (state ^ bits) * 0xff51afd7ed558ccdull;
      state ^= state >> 33;
    }
    for (int k = 0; k < 3; ++k) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double unit = double(state >> 11) / double(1ull << 53) * 2.0 - 1.0;
      p[3 * v + k] = float(p[3 * v + k] + unit * 1e-6 * extent);
    }
  }
}

}  // namespace lodkit::test
