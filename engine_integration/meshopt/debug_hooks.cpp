// debug_hooks.cpp — see debug_hooks.h. Compiled into the 0.18 ABI's library only.
#include "debug_hooks.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>
#include <utility>
#include <vector>

#include "meshopt_simplifier.h"

#if LODKIT_MESHOPT_ABI >= 1000
#error "debug_hooks.cpp is part of the 0.18 ABI only (engine_integration/meshopt/CMakeLists.txt)"
#endif

extern "C" {
LODKIT_MESHOPT_API unsigned char* meshopt_simplifyDebugKind = nullptr;
LODKIT_MESHOPT_API unsigned int* meshopt_simplifyDebugLoop = nullptr;
LODKIT_MESHOPT_API unsigned int* meshopt_simplifyDebugLoopBack = nullptr;
}

namespace lodkit::meshopt_compat {

namespace {

// Per vertex, the lowest vertex with the same position (meshoptimizer's position remap).
std::vector<unsigned int> positionRemap(const float* positions, size_t vertexCount, size_t stride) {
  auto position = [&](unsigned int v) {
    std::array<float, 3> xyz;
    std::memcpy(xyz.data(), reinterpret_cast<const unsigned char*>(positions) + v * stride, sizeof(xyz));
    return xyz;
  };
  std::vector<unsigned int> order(vertexCount), remap(vertexCount);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](unsigned a, unsigned b) { return position(a) < position(b); });
  for (size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && position(order[k]) == position(order[k - 1]);
    remap[order[k]] = same ? remap[order[k - 1]] : order[k];
  }
  return remap;
}

}  // namespace

bool debugHooksSet() {
  return meshopt_simplifyDebugKind != nullptr || meshopt_simplifyDebugLoop != nullptr ||
         meshopt_simplifyDebugLoopBack != nullptr;
}

void writeDebugClassification(const unsigned int* indices, size_t indexCount, const float* positions,
                              size_t vertexCount, size_t stride, bool lockBorder) {
  if (!debugHooksSet()) return;
  const std::vector<unsigned int> remap = positionRemap(positions, vertexCount, stride);
  // Directed edges between positions; an edge whose reverse no face has is a border edge.
  std::vector<std::pair<unsigned, unsigned>> edges;
  for (size_t f = 0; f + 2 < indexCount; f += 3) {
    for (int k = 0; k < 3; ++k) edges.emplace_back(indices[f + k], indices[f + (k + 1) % 3]);
  }
  std::vector<std::pair<unsigned, unsigned>> welded(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) welded[e] = {remap[edges[e].first], remap[edges[e].second]};
  std::vector<std::pair<unsigned, unsigned>> sorted = welded;
  std::sort(sorted.begin(), sorted.end());
  std::vector<unsigned char> kind(vertexCount, 0);
  std::vector<unsigned int> loop(vertexCount, ~0u), loopback(vertexCount, ~0u);
  for (unsigned v = 0; v < vertexCount; ++v) {
    if (remap[v] != v) kind[v] = kind[remap[v]] = 2;
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    const std::pair<unsigned, unsigned> reverse = {welded[e].second, welded[e].first};
    if (std::binary_search(sorted.begin(), sorted.end(), reverse)) continue;
    const unsigned a = edges[e].first, b = edges[e].second;
    kind[a] = kind[b] = lockBorder ? 4 : 1;
    loop[a] = b;
    loopback[b] = a;
  }
  if (meshopt_simplifyDebugKind != nullptr) std::copy(kind.begin(), kind.end(), meshopt_simplifyDebugKind);
  if (meshopt_simplifyDebugLoop != nullptr) std::copy(loop.begin(), loop.end(), meshopt_simplifyDebugLoop);
  if (meshopt_simplifyDebugLoopBack != nullptr)
    std::copy(loopback.begin(), loopback.end(), meshopt_simplifyDebugLoopBack);
}

}  // namespace lodkit::meshopt_compat
