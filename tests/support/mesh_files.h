// Small OFF and OBJ readers for the tests (the product's readers live in pipeline/; the core's tests do
// not depend on them). OBJ: v (optionally with r g b), vt, vn, f with v/vt/vn corners, polygons fanned;
// every distinct (v, vt, vn) corner becomes one vertex, so UV and normal seams are vertex splits.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::test {

inline bool readOffFile(const std::string& path, IndexedMesh* mesh) {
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
    size_t corners = 0;
    if (!(content >> corners) || corners < 3) return false;
    uint32_t first = 0, previous = 0, corner = 0;
    for (size_t k = 0; k < corners; ++k) {
      if (!(content >> corner) || corner >= vertexCount) return false;
      if (k == 0) first = corner;
      if (k >= 2) mesh->indices.insert(mesh->indices.end(), {first, previous, corner});
      previous = corner;
    }
  }
  return true;
}

inline bool readObjFile(const std::string& path, IndexedMesh* mesh) {
  std::ifstream file(path);
  if (!file) return false;
  std::vector<float> v, vt, vn;
  std::map<std::tuple<int, int, int>, uint32_t> corners;
  std::vector<std::tuple<int, int, int>> order;
  std::vector<uint32_t> indices;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      float x, y, z;
      in >> x >> y >> z;
      v.insert(v.end(), {x, y, z});
    } else if (tag == "vt") {
      float s, t;
      in >> s >> t;
      vt.insert(vt.end(), {s, t});
    } else if (tag == "vn") {
      float x, y, z;
      in >> x >> y >> z;
      vn.insert(vn.end(), {x, y, z});
    } else if (tag == "f") {
      std::vector<uint32_t> polygon;
      std::string token;
      while (in >> token) {
        int iv = 0, it = 0, in_ = 0;
        std::sscanf(token.c_str(), "%d/%d/%d", &iv, &it, &in_);
        if (token.find("//") != std::string::npos) std::sscanf(token.c_str(), "%d//%d", &iv, &in_);
        auto key = std::make_tuple(iv - 1, it - 1, in_ - 1);
        auto found = corners.find(key);
        if (found == corners.end()) {
          found = corners.emplace(key, uint32_t(order.size())).first;
          order.push_back(key);
        }
        polygon.push_back(found->second);
      }
      for (size_t k = 2; k < polygon.size(); ++k) indices.insert(indices.end(), {polygon[0], polygon[k - 1], polygon[k]});
    }
  }
  *mesh = IndexedMesh{};
  const bool hasUv = !vt.empty(), hasNormal = !vn.empty();
  if (hasNormal) mesh->schema.groups.push_back(makeAttributeGroup(AttributeKind::Normal, 3));
  if (hasUv) mesh->schema.groups.push_back(makeAttributeGroup(AttributeKind::Texcoord, 2));
  for (const auto& [iv, it, in_] : order) {
    if (iv < 0 || size_t(3 * iv + 2) >= v.size()) return false;
    mesh->positions.insert(mesh->positions.end(), {v[3 * iv], v[3 * iv + 1], v[3 * iv + 2]});
    if (hasNormal) {
      if (in_ < 0) return false;
      mesh->attributes.insert(mesh->attributes.end(), {vn[3 * in_], vn[3 * in_ + 1], vn[3 * in_ + 2]});
    }
    if (hasUv) {
      if (it < 0) return false;
      mesh->attributes.insert(mesh->attributes.end(), {vt[2 * it], vt[2 * it + 1]});
    }
  }
  mesh->indices = std::move(indices);
  return true;
}

}  // namespace lodkit::test
