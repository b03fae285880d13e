#include "optimize.h"

#include <meshoptimizer.h>

#include <algorithm>

namespace lodkit {
namespace {

// meshopt_optimizeOverdraw may trade this much ACMR for less overdraw (its documented usual value).
constexpr float kOverdrawThreshold = 1.05f;

// meshopt_optimizeVertexCache rescores the triangles of every vertex in its cache after each triangle it
// emits, so a vertex of valence n that stays cached (a TRIANGLE_FAN's centre) costs O(n) per triangle
// and the pass O(n²): 1.06 G instructions for a 20,000-face fan. Above this valence the FIFO optimizer
// (Tipsify: each vertex's fan emitted once, linear in the index count) takes over.
constexpr uint32_t kForsythMaxValence = 256;
constexpr unsigned kFifoCacheSize = 16;

uint32_t maxValence(const std::vector<uint32_t>& indices, size_t vertexCount) {
  std::vector<uint32_t> valence(vertexCount, 0);
  uint32_t most = 0;
  for (uint32_t i : indices) most = std::max(most, ++valence[i]);
  return most;
}

void reorderForCache(std::vector<uint32_t>* indices, const Primitive& primitive, bool overdraw) {
  if (indices->empty()) return;
  if (maxValence(*indices, primitive.vertexCount()) > kForsythMaxValence)
    meshopt_optimizeVertexCacheFifo(indices->data(), indices->data(), indices->size(), primitive.vertexCount(),
                                    kFifoCacheSize);
  else
    meshopt_optimizeVertexCache(indices->data(), indices->data(), indices->size(), primitive.vertexCount());
  if (overdraw) {
    meshopt_optimizeOverdraw(indices->data(), indices->data(), indices->size(), primitive.positions.data(),
                             primitive.vertexCount(), sizeof(float) * 3, kOverdrawThreshold);
  }
}

template <typename T>
void remapStream(std::vector<T>* values, size_t width, const std::vector<uint32_t>& remap, size_t vertexCount,
                 size_t uniqueCount) {
  std::vector<T> remapped(uniqueCount * width);
  for (size_t v = 0; v < vertexCount; ++v) {
    if (remap[v] == UINT32_MAX) continue;
    for (size_t k = 0; k < width; ++k) remapped[remap[v] * width + k] = (*values)[v * width + k];
  }
  values->swap(remapped);
}

void remapVertices(Primitive* primitive, const std::vector<uint32_t>& remap, size_t uniqueCount) {
  size_t vertexCount = primitive->vertexCount();
  remapStream(&primitive->positions, 3, remap, vertexCount, uniqueCount);
  for (VertexStream& stream : primitive->streams)
    remapStream(&stream.values, stream.width, remap, vertexCount, uniqueCount);
  for (JointStream& joints : primitive->joints)
    remapStream(&joints.values, 4, remap, vertexCount, uniqueCount);
  for (MorphTarget& target : primitive->targets) {
    for (VertexStream& delta : target.deltas)
      remapStream(&delta.values, delta.width, remap, vertexCount, uniqueCount);
  }
}

}  // namespace

double averageCacheMissRatio(const std::vector<uint32_t>& indices, size_t vertexCount) {
  if (indices.empty()) return 0.0;
  return meshopt_analyzeVertexCache(indices.data(), indices.size(), vertexCount, 16, 0, 0).acmr;
}

void optimizePrimitive(Primitive* primitive, bool overdraw) {
  if (primitive->kind != PrimitiveKind::Triangles) return;
  reorderForCache(&primitive->indices, *primitive, overdraw);
  std::vector<uint32_t> remap(primitive->vertexCount());
  size_t unique = primitive->indices.empty()
                      ? 0
                      : meshopt_optimizeVertexFetchRemap(remap.data(), primitive->indices.data(),
                                                         primitive->indices.size(), primitive->vertexCount());
  if (primitive->indices.empty()) remap.assign(remap.size(), UINT32_MAX);
  meshopt_remapIndexBuffer(primitive->indices.data(), primitive->indices.data(), primitive->indices.size(),
                           remap.data());
  remapVertices(primitive, remap, unique);
}

void optimizeSharedPrimitive(Primitive* vertices, std::vector<std::vector<uint32_t>>* levels, bool overdraw) {
  std::vector<uint32_t> all;
  for (std::vector<uint32_t>& indices : *levels) {
    reorderForCache(&indices, *vertices, overdraw);
    all.insert(all.end(), indices.begin(), indices.end());
  }
  std::vector<uint32_t> remap(vertices->vertexCount(), UINT32_MAX);
  size_t unique = all.empty() ? 0
                              : meshopt_optimizeVertexFetchRemap(remap.data(), all.data(), all.size(),
                                                                 vertices->vertexCount());
  for (std::vector<uint32_t>& indices : *levels) {
    meshopt_remapIndexBuffer(indices.data(), indices.data(), indices.size(), remap.data());
  }
  vertices->indices = levels->empty() ? std::vector<uint32_t>() : (*levels)[0];
  remapVertices(vertices, remap, unique);
}

}  // namespace lodkit
