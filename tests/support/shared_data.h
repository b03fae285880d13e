// Where the real test meshes live — tests/data in the repository first (tests/data/README.md says where
// each file comes from), then ../shared/data — and how a test skips when a file is in neither.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "mesh_files.h"

namespace lodkit::test {

// Path of a file under tests/data or else ../shared/data, or "" (after a message) when it is in neither.
inline std::string sharedData(const std::string& relative) {
  const std::filesystem::path kept = std::filesystem::path(LODKIT_TEST_DATA) / relative;
  if (std::filesystem::exists(kept)) return kept.string();
  std::filesystem::path path = std::filesystem::path(LODKIT_SHARED_DATA) / relative;
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path.string() << " is absent");
    return {};
  }
  return path.string();
}

// Reads <data>/<relative> (OBJ by its extension, else OFF) into *mesh; false when the file is absent
// (the test then skips), a failed check when it is there but does not parse.
inline bool readSharedMesh(const std::string& relative, IndexedMesh* mesh) {
  const std::string path = sharedData(relative);
  if (path.empty()) return false;
  const bool obj = relative.size() > 4 && relative.compare(relative.size() - 4, 4, ".obj") == 0;
  REQUIRE((obj ? readObjFile(path, mesh) : readOffFile(path, mesh)));
  return true;
}

}  // namespace lodkit::test
