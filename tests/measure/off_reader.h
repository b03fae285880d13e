// off_reader.h — a tiny OFF reader for the measure tests (the product's readers live in pipeline/).
// Reads "OFF", the counts line, vertices and polygon faces (fan-triangulated); '#' starts a comment.
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "lodkit/wedge_mesh.h"

namespace lodkit::test {

// Fills *mesh (no attributes) from an OFF file. Returns false on anything it cannot read.
inline bool readOff(const std::string& path, IndexedMesh* mesh) {
  std::ifstream file(path);
  if (!file) return false;
  std::stringstream content;
  std::string line;
  while (std::getline(file, line)) content << line.substr(0, line.find('#')) << '\n';
  std::string magic;
  size_t vertexCount = 0, faceCount = 0, edgeCount = 0;
  if (!(content >> magic >> vertexCount >> faceCount >> edgeCount) || magic != "OFF") return false;
  *mesh = IndexedMesh{};
  mesh->positions.resize(3 * vertexCount);
  for (float& coordinate : mesh->positions)
    if (!(content >> coordinate)) return false;
  for (size_t face = 0; face < faceCount; ++face) {
    size_t cornerCount = 0;
    if (!(content >> cornerCount) || cornerCount < 3) return false;
    uint32_t first = 0, previous = 0, corner = 0;
    for (size_t k = 0; k < cornerCount; ++k) {
      if (!(content >> corner) || corner >= vertexCount) return false;
      if (k == 0) first = corner;
      if (k >= 2) mesh->indices.insert(mesh->indices.end(), {first, previous, corner});
      previous = corner;
    }
  }
  return true;
}

}  // namespace lodkit::test
