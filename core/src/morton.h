// morton.h — Morton (Z-order) codes: nearby points get nearby codes, mostly. Internal to lodkit_core
// (region_simplify.cpp orders faces by them, surface_projection.cpp orders samples).
#pragma once

#include <cstdint>

namespace lodkit::detail {

// The 21 low bits of x moved to every third bit, so three of them interleave into one 63-bit code.
inline uint64_t spreadBits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace lodkit::detail
