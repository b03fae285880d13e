// Fuzz target: reading any bytes as an asset (the first byte picks .glb, .gltf, .obj or .off), then,
// when it reads and is small, its whole LOD chain (conversion to wedges, simplification, measure,
// meshoptimizer passes). A bad file gets a status naming what and where; nothing crashes, hangs or
// allocates past the decode budget.
#include <cstdint>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/pipeline.h"

using namespace lodkit;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kNames[] = {"fuzz.glb", "fuzz.gltf", "fuzz.obj", "fuzz.off"};
  const std::string name = kNames[data[0] % 4];
  const std::vector<uint8_t> bytes(data + 1, data + size);
  ReadLimits limits;
  limits.maxDecodedBytes = uint64_t(64) << 20;
  Asset asset;
  if (!readAsset(name, bytes, nullptr, &asset, limits).ok()) return 0;
  size_t triangles = 0;
  for (const Mesh& mesh : asset.meshes) triangles += mesh.triangleCount();
  if (triangles == 0 || triangles > 20000) return 0;
  LodOptions options;
  options.ratios = {1.0, 0.5, 0.1};
  options.measureSamples = 500;
  options.threads = 1;
  std::vector<MeshLods> lods;
  buildLods(asset, options, &lods);
  return 0;
}
