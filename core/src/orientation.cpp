#include "orientation.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "radix_sort.h"

namespace lodkit::detail {

size_t orientConsistently(WedgeMesh* mesh) {
  const uint32_t faces = uint32_t(mesh->faceCount()), corners = 3 * faces;
  if (faces < 2) return 0;
  // Half-edges sorted by their unordered vertex pair; a pair seen exactly twice joins two faces.
  std::vector<uint32_t> low(corners), high(corners), order(corners);
  for (uint32_t c = 0; c < corners; ++c) {
    const uint32_t next = c % 3 == 2 ? c - 2 : c + 1;
    const uint32_t a = mesh->cornerVertex(c), b = mesh->cornerVertex(next);
    low[c] = std::min(a, b);
    high[c] = std::max(a, b);
  }
  std::iota(order.begin(), order.end(), 0u);
  radixSort(order, 2, [&](uint32_t c, uint32_t k) { return k == 0 ? low[c] : high[c]; });
  // across[c]: the other half-edge of corner c's edge when it has exactly two, else none.
  constexpr uint32_t kNoEdge = 0xffffffffu;
  std::vector<uint32_t> across(corners, kNoEdge);
  for (size_t i = 0; i < corners;) {
    size_t j = i + 1;
    while (j < corners && low[order[j]] == low[order[i]] && high[order[j]] == high[order[i]]) ++j;
    if (j - i == 2) {
      across[order[i]] = order[i + 1];
      across[order[i + 1]] = order[i];
    }
    i = j;
  }
  // Breadth-first from each part's lowest face: side[f] is f's winding relative to that face's (1 when
  // opposite). Two faces agree across an edge when they run it in opposite directions.
  constexpr uint8_t kUnseen = 2;
  std::vector<uint8_t> side(faces, kUnseen);
  std::vector<uint32_t> part;
  std::vector<uint8_t> flip(faces, 0);
  size_t flipped = 0;
  for (uint32_t seed = 0; seed < faces; ++seed) {
    if (side[seed] != kUnseen) continue;
    side[seed] = 0;
    part.assign(1, seed);
    size_t opposite = 0;
    for (size_t head = 0; head < part.size(); ++head) {
      const uint32_t f = part[head];
      for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
        const uint32_t t = across[c];
        if (t == kNoEdge) continue;
        const uint32_t g = t / 3;
        const bool sameDirection = mesh->cornerVertex(c) == mesh->cornerVertex(t);
        const uint8_t wanted = uint8_t(side[f] ^ uint8_t(sameDirection));
        if (side[g] != kUnseen) continue;  // reached before (a conflict, if any, stays non-manifold)
        side[g] = wanted;
        opposite += wanted;
        part.push_back(g);
      }
    }
    // Flip the minority; on a tie the seed's winding stands.
    const uint8_t minority = opposite * 2 > part.size() ? 0 : 1;
    for (uint32_t f : part)
      if (side[f] == minority) {
        flip[f] = 1;
        ++flipped;
      }
  }
  if (flipped == 0) return 0;
  if (mesh->faceFlipped.empty()) mesh->faceFlipped.assign(faces, 0);
  for (uint32_t f = 0; f < faces; ++f) {
    if (!flip[f]) continue;
    std::swap(mesh->cornerWedge[3 * f + 1], mesh->cornerWedge[3 * f + 2]);
    mesh->faceFlipped[f] ^= 1;  // a face turned before (another pass, another region) turns back
  }
  return flipped;
}

}  // namespace lodkit::detail
