// Where the real test meshes and assets live: tests/data (tests/data/README.md says where each file comes
// from). Every file the suites name is there, so a missing one is a failed check, not a skip.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "mesh_files.h"

namespace lodkit::test {

// Path of a file under tests/data; "" after a failed check when it is not there.
inline std::string sharedData(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(LODKIT_TEST_DATA) / relative;
  if (!std::filesystem::exists(path)) {
    FAIL_CHECK("test data " << path.string() << " is missing from the repository");
    return {};
  }
  return path.string();
}

// Reads tests/data/<relative> (OBJ by its extension, else OFF) into *mesh; false (after a failed check)
// when it is absent or does not parse.
inline bool readSharedMesh(const std::string& relative, IndexedMesh* mesh) {
  const std::string path = sharedData(relative);
  if (path.empty()) return false;
  const bool obj = relative.size() > 4 && relative.compare(relative.size() - 4, 4, ".obj") == 0;
  REQUIRE((obj ? readObjFile(path, mesh) : readOffFile(path, mesh)));
  return true;
}

}  // namespace lodkit::test
