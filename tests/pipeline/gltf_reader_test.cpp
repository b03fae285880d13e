// glTF reader: modes, quantization, sparse accessors, side files, meshopt compression.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "gltf_builder.h"
#include "lodkit/asset.h"
#include "shared_data.h"

using lodkit::Asset;
using lodkit::readAsset;
using lodkit::test::GltfBuilder;
using nlohmann::json;

namespace {

// Four vertices of a unit square (z = 0):  3---2
//                                           |   |
//                                           0---1
const std::vector<float> kSquare = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};

Asset load(GltfBuilder& builder) {
  Asset asset;
  lodkit::Status status = readAsset("test.glb", builder.glb(), nullptr, &asset);
  REQUIRE_MESSAGE(status.ok(), status.message);
  return asset;
}

}  // namespace

TEST_CASE("strips, fans and non-indexed lists become indexed triangle lists") {
  GltfBuilder builder;
  int positions = builder.addPositions(kSquare);
  int strip = builder.addAccessor(std::vector<uint16_t>{0, 1, 3, 2}, 5123, "SCALAR", 1);
  int fan = builder.addAccessor(std::vector<uint16_t>{0, 1, 2, 3}, 5123, "SCALAR", 1);
  builder.addMeshNode(
      json::array({{{"attributes", {{"POSITION", positions}}}, {"indices", strip}, {"mode", 5}},
                   {{"attributes", {{"POSITION", positions}}}, {"indices", fan}, {"mode", 6}},
                   {{"attributes", {{"POSITION", positions}}}, {"mode", 4}}}));
  Asset asset = load(builder);
  const auto& primitives = asset.meshes[0].primitives;
  // Strip 0 1 3 2: (0 1 3), then the second triangle flips its first two to keep the winding: (3 1 2).
  CHECK(primitives[0].indices == std::vector<uint32_t>{0, 1, 3, 3, 1, 2});
  CHECK(primitives[1].indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
  // Non-indexed: 4 vertices make one triangle and one incomplete, dropped with a warning.
  CHECK(primitives[2].indices == std::vector<uint32_t>{0, 1, 2});
  REQUIRE(asset.warnings.size() == 1);
  CHECK(asset.warnings[0] ==
        "test.glb: /meshes/0/primitives/2/indices: 1 trailing indices of an incomplete triangle dropped");
}

TEST_CASE("KHR_mesh_quantization: normalized integers dequantize per glTF 2.0 section 3.11") {
  GltfBuilder builder;
  builder.document["extensionsUsed"] = {"KHR_mesh_quantization"};
  builder.document["extensionsRequired"] = {"KHR_mesh_quantization"};
  int positions = builder.addAccessor(std::vector<uint16_t>{0, 0, 0, 2, 0, 0, 0, 2, 0, 0}, 5123, "VEC3", 3);
  builder.document["accessors"][0]["min"] = {0, 0, 0};
  builder.document["accessors"][0]["max"] = {2, 2, 0};
  int normals =
      builder.addAccessor(std::vector<int8_t>{0, 0, 127, 0, 0, 0, -128, 0, 0}, 5120, "VEC3", 3, true);
  int uvs = builder.addAccessor(std::vector<uint16_t>{0, 65535, 65535, 0, 0, 0}, 5123, "VEC2", 2, true);
  builder.addMeshNode(
      json::array({{{"attributes", {{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}}}}));
  Asset asset = load(builder);
  const auto& primitive = asset.meshes[0].primitives[0];
  CHECK(primitive.positions == std::vector<float>{0, 0, 0, 2, 0, 0, 0, 2, 0});
  const lodkit::VertexStream* normal = primitive.findStream("NORMAL");
  REQUIRE(normal);
  // 127 → 1; -128 → max(-128/127, -1) = -1; the zero normal is repaired from its face (+z).
  CHECK(normal->values == std::vector<float>{0, 0, 1, 0, 0, 1, -1, 0, 0});
  REQUIRE(asset.warnings.size() == 1);
  CHECK(asset.warnings[0] ==
        "test.glb: /meshes/0/primitives/0/attributes/NORMAL: zero-length normals replaced by face normals (1 "
        "vertices)");
  const lodkit::VertexStream* uv = primitive.findStream("TEXCOORD_0");
  CHECK(uv->values == std::vector<float>{0, 1, 1, 0, 0, 0});
}

TEST_CASE("sparse accessors substitute the listed elements") {
  GltfBuilder builder;
  int positions = builder.addPositions(kSquare);
  int sparseIndices = builder.addView(std::vector<uint8_t>{2, 0, 0, 0}.data(), 1);
  std::vector<float> replacement = {5, 6, 7};
  int sparseValues = builder.addView(replacement.data(), 12);
  builder.document["accessors"][size_t(positions)]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", sparseIndices}, {"componentType", 5121}}},
      {"values", {{"bufferView", sparseValues}}}};
  builder.document["accessors"][size_t(positions)]["max"] = {5, 6, 7};
  int indices = builder.addAccessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}, {"indices", indices}}}));
  Asset asset = load(builder);
  CHECK(asset.meshes[0].primitives[0].positions == std::vector<float>{0, 0, 0, 1, 0, 0, 5, 6, 7, 0, 1, 0});
}

TEST_CASE("points and lines pass through; an index out of range drops its triangle with a warning") {
  GltfBuilder builder;
  int positions = builder.addPositions(kSquare);
  int indices = builder.addAccessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 9}, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}, {"indices", indices}},
                                   {{"attributes", {{"POSITION", positions}}}, {"mode", 0}}}));
  Asset asset = load(builder);
  const auto& primitives = asset.meshes[0].primitives;
  CHECK(primitives[0].indices == std::vector<uint32_t>{0, 1, 2});
  CHECK(primitives[1].kind == lodkit::PrimitiveKind::PassThrough);
  REQUIRE(asset.warnings.size() == 1);
  CHECK(asset.warnings[0] ==
        "test.glb: /meshes/0/primitives/0/indices: dropped 1 of 2 triangles: they name vertices that do not "
        "exist "
        "(e.g. index 9, but there are 4 vertices)");
}

TEST_CASE("a .gltf's side files come from the resource provider, confined to the asset's folder") {
  GltfBuilder builder;
  int positions = builder.addPositions(kSquare);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}}}));
  auto resources = lodkit::makeMemoryResources({{"data/square.bin", builder.bin}});
  Asset asset;
  REQUIRE(
      readAsset("square.gltf", builder.gltfWithSideFile("data/square.bin"), resources.get(), &asset).ok());
  CHECK(asset.meshes[0].primitives[0].positions.size() == 12);
  // Percent-encoded names are decoded before the lookup.
  REQUIRE(
      readAsset("square.gltf", builder.gltfWithSideFile("data%2Fsquare.bin"), resources.get(), &asset).ok());
  for (const char* uri :
       {"../square.bin", "/etc/passwd", "file:///etc/passwd", "data/..%2F..%2Fsecret.bin", "C:\\x.bin"}) {
    lodkit::Status status = readAsset("square.gltf", builder.gltfWithSideFile(uri), resources.get(), &asset);
    CHECK_FALSE(status.ok());
    CHECK(status.message.find("square.gltf: /buffers/0/uri: refused URI") == 0);
  }
}

TEST_CASE("a side file that is a symlink out of the asset's folder is refused, one inside it is read") {
  // Issue 15, defect 5: the URI's text stayed inside the folder, so the file it pointed at was read and
  // embedded.
  const std::string root = "build/pipeline_test_output/symlinks", asset = root + "/asset";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(asset);
  GltfBuilder builder;
  int positions = builder.addPositions(kSquare);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}}}));
  const std::string outsideFile = root + "/secret.bin";
  FILE* file = std::fopen(outsideFile.c_str(), "wb");
  REQUIRE(file != nullptr);
  std::fwrite(builder.bin.data(), 1, builder.bin.size(), file);
  std::fclose(file);
  std::filesystem::create_symlink("../secret.bin", asset + "/outside.bin");
  std::filesystem::copy_file(outsideFile, asset + "/real.bin");
  std::filesystem::create_symlink("real.bin", asset + "/inside.bin");
  auto resources = lodkit::makeFolderResources(asset);
  Asset read;
  lodkit::Status status =
      readAsset("square.gltf", builder.gltfWithSideFile("outside.bin"), resources.get(), &read);
  CHECK_FALSE(status.ok());
  CHECK(status.message.find("outside the asset's folder") != std::string::npos);
  CHECK(readAsset("square.gltf", builder.gltfWithSideFile("inside.bin"), resources.get(), &read).ok());
  std::filesystem::remove_all(root);
}

TEST_CASE("EXT_meshopt_compression: the shared pirate decodes to its 5010 triangles") {
  std::string path = lodkit::test::sharedData("gltf/pirate-meshopt-compressed.glb");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  const auto& primitive = asset.meshes[0].primitives[0];
  CHECK(primitive.triangleCount() == 5010);
  CHECK(primitive.vertexCount() == 2887);
  // Positions are unnormalized uint16 (the node's scale dequantizes them): within the accessor's max.
  float maximum[3] = {0, 0, 0};
  for (size_t i = 0; i < primitive.positions.size(); ++i)
    maximum[i % 3] = std::max(maximum[i % 3], primitive.positions[i]);
  CHECK(maximum[0] == 13081.0f);
  CHECK(maximum[1] == 16383.0f);
  CHECK(maximum[2] == 3915.0f);
}
