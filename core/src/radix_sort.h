// A stable least-significant-digit radix sort of indices by multi-word keys: O(words × n) whatever the
// input, so grouping equal keys (welding positions, linking twins, merging corners into wedges) stays
// linear on crafted files where a hash table could be driven into collisions, and gives exactly the
// order of a comparison sort by (key, index).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace lodkit::detail {

// Sorts `order` stably by key(i) = (word(i, 0), word(i, 1), …, word(i, words − 1)), word 0 most
// significant, each an unsigned 32-bit digit string. Items with equal keys keep their relative order,
// so an `order` that starts ascending ends sorted by (key, index). Three 11-bit digits per word, their
// histograms counted in one pass; a digit that is the same for every item is not scattered (a constant
// word, such as one material, costs that one pass; vertex ids below 2²² skip their top digit).
// Scratch: one more index array of n.
template <class Word>
void radixSort(std::vector<uint32_t>& order, uint32_t words, Word word) {
  constexpr uint32_t kBits = 11, kBuckets = 1u << kBits, kDigits = 3;
  const size_t n = order.size();
  if (n < 2) return;
  std::vector<uint32_t> scratch(n);
  std::vector<uint32_t> count(kDigits * kBuckets);
  for (uint32_t k = words; k-- > 0;) {
    std::fill(count.begin(), count.end(), 0u);
    for (size_t i = 0; i < n; ++i) {
      const uint32_t key = word(order[i], k);
      for (uint32_t d = 0; d < kDigits; ++d) ++count[d * kBuckets + ((key >> (d * kBits)) & (kBuckets - 1))];
    }
    const uint32_t first = word(order[0], k);
    for (uint32_t d = 0; d < kDigits; ++d) {
      uint32_t* digitCount = count.data() + d * kBuckets;
      const uint32_t shift = d * kBits;
      if (digitCount[(first >> shift) & (kBuckets - 1)] == n) continue;  // one digit: order stands
      uint32_t sum = 0;
      for (uint32_t b = 0; b < kBuckets; ++b) {
        const uint32_t here = digitCount[b];
        digitCount[b] = sum;
        sum += here;
      }
      for (size_t i = 0; i < n; ++i) {
        const uint32_t item = order[i];
        scratch[digitCount[(word(item, k) >> shift) & (kBuckets - 1)]++] = item;
      }
      order.swap(scratch);
    }
  }
}

}  // namespace lodkit::detail
