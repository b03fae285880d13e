// A tiny glTF/GLB writer for tests: accessors over one binary buffer, assembled into a GLB or a .gltf
// with a data: URI, so each test states its input in a few lines.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lodkit::test {

class GltfBuilder {
 public:
  nlohmann::json document = {{"asset", {{"version", "2.0"}}}};
  std::vector<uint8_t> bin;

  // Appends raw bytes as one bufferView (4-byte aligned) and returns its index.
  int addView(const void* data, size_t size, size_t stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (stride) view["byteStride"] = stride;
    const uint8_t* bytes = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), bytes, bytes + size);
    document["bufferViews"].push_back(view);
    return int(document["bufferViews"].size()) - 1;
  }

  template <typename T>
  int addAccessor(const std::vector<T>& values, int componentType, const char* type, size_t components,
                  bool normalized = false) {
    int view = addView(values.data(), values.size() * sizeof(T));
    nlohmann::json accessor = {{"bufferView", view},
                               {"componentType", componentType},
                               {"count", values.size() / components},
                               {"type", type}};
    if (normalized) accessor["normalized"] = true;
    document["accessors"].push_back(accessor);
    return int(document["accessors"].size()) - 1;
  }

  // Float VEC3 positions with the min/max glTF requires.
  int addPositions(const std::vector<float>& xyz) {
    int index = addAccessor(xyz, 5126, "VEC3", 3);
    nlohmann::json lo = {1e30, 1e30, 1e30}, hi = {-1e30, -1e30, -1e30};
    for (size_t i = 0; i < xyz.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3].get<double>(), double(xyz[i]));
      hi[i % 3] = std::max(hi[i % 3].get<double>(), double(xyz[i]));
    }
    document["accessors"][size_t(index)]["min"] = lo;
    document["accessors"][size_t(index)]["max"] = hi;
    return index;
  }

  // One mesh with the given primitives on one node in scene 0.
  void addMeshNode(const nlohmann::json& primitives) {
    document["meshes"].push_back({{"primitives", primitives}});
    document["nodes"].push_back({{"mesh", document["meshes"].size() - 1}});
    document["scenes"] = nlohmann::json::array({{{"nodes", {0}}}});
    document["scene"] = 0;
  }

  std::vector<uint8_t> glb() {
    nlohmann::json json = document;
    while (bin.size() % 4) bin.push_back(0);
    if (!bin.empty()) json["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
    std::string text = json.dump();
    while (text.size() % 4) text.push_back(' ');
    std::vector<uint8_t> out;
    auto put32 = [&out](uint32_t value) {
      for (int k = 0; k < 4; ++k) out.push_back(uint8_t(value >> (8 * k)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    put32(2);
    put32(uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
    put32(uint32_t(text.size()));
    put32(0x4E4F534Au);
    out.insert(out.end(), text.begin(), text.end());
    if (!bin.empty()) {
      put32(uint32_t(bin.size()));
      put32(0x004E4942u);
      out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
  }

  // The document as .gltf text whose buffer lives in a side file called `binName`.
  std::vector<uint8_t> gltfWithSideFile(const std::string& binName) {
    nlohmann::json json = document;
    json["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", binName}}});
    std::string text = json.dump();
    return std::vector<uint8_t>(text.begin(), text.end());
  }
};

inline std::vector<uint8_t> bytesOf(const std::string& text) {
  return std::vector<uint8_t>(text.begin(), text.end());
}

}  // namespace lodkit::test
