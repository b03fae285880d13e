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
// so an `order` that starts ascending ends sorted by (key, index). Three 11-bit passes per word; a pass
// whose digit is the same for every item is skipped. Scratch: one more index array of n.
template <class Word>
void radixSort(std::vector<uint32_t>& order, uint32_t words, Word word) {
  constexpr uint32_t kBits = 11, kBuckets = 1u << kBits;
  const size_t n = order.size();
  if (n < 2) return;
  std::vector<uint32_t> scratch(n);
  std::vector<uint32_t> count(kBuckets);
  for (uint32_t k = words; k-- > 0;) {
    for (uint32_t shift = 0; shift < 32; shift += kBits) {
      std::fill(count.begin(), count.end(), 0u);
      for (size_t i = 0; i < n; ++i) ++count[(word(order[i], k) >> shift) & (kBuckets - 1)];
      if (count[(word(order[0], k) >> shift) & (kBuckets - 1)] == n) continue;  // one digit: order stands
      uint32_t sum = 0;
      for (uint32_t& c : count) {
        const uint32_t here = c;
        c = sum;
        sum += here;
      }
      for (size_t i = 0; i < n; ++i) {
        const uint32_t item = order[i];
        scratch[count[(word(item, k) >> shift) & (kBuckets - 1)]++] = item;
      }
      order.swap(scratch);
    }
  }
}

}  // namespace lodkit::detail
