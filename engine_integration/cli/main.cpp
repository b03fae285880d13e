#include <cstdio>
#include "lodkit/asset.h"
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    lodkit::Asset asset;
    lodkit::Status s = lodkit::readAssetFile(argv[i], &asset);
    std::printf("%s: %s\n", argv[i], s.ok() ? "ok" : s.message.c_str());
    for (auto& w : asset.warnings) std::printf("  warning: %s\n", w.c_str());
    for (auto& m : asset.meshes) { std::printf("  mesh %s prims %zu tris %zu\n", m.name.c_str(), m.primitives.size(), m.triangleCount()); }
  }
}
