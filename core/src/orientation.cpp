#include "orientation.h"

#include <utility>
#include <vector>

#include "connectivity.h"

namespace lodkit::detail {

size_t orientConsistently(WedgeMesh* mesh) {
  const uint32_t faces = uint32_t(mesh->faceCount());
  if (faces < 2) return 0;
  const std::vector<uint32_t> partner = edgePartners(*mesh);  // two-face edges join two faces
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
        const uint32_t t = partner[c];
        if (!isTwin(t)) continue;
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
