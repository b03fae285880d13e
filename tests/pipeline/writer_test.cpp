// Writers: everything else of the document survives, binary data is repacked exactly, OBJ round trips,
// files are written atomically.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "gltf_builder.h"
#include "gltf_source.h"
#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/writers.h"
#include "shared_data.h"

using lodkit::Asset;
using lodkit::LodOptions;
using lodkit::MeshLods;
using lodkit::Status;
using nlohmann::json;

namespace {

lodkit::GltfSource sourceOf(const std::vector<uint8_t>& bytes) {
  lodkit::GltfSource source;
  std::vector<std::string> warnings;
  Status status = lodkit::loadGltfSource("out.glb", bytes, nullptr, &source, &warnings);
  REQUIRE_MESSAGE(status.ok(), status.message);
  return source;
}

std::vector<uint8_t> simplified(const Asset& asset, lodkit::OutputFormat format, double ratio = 0.5) {
  LodOptions options;
  options.ratios = {ratio};
  std::vector<MeshLods> lods;
  Status status = lodkit::buildLods(asset, options, &lods);
  REQUIRE_MESSAGE(status.ok(), status.message);
  std::vector<uint8_t> out;
  REQUIRE(lodkit::writeAsset(asset, lods, lodkit::LodLayout::MsftLod, format, &out).ok());
  return out;
}

}  // namespace

TEST_CASE("glTF output keeps materials, textures, samplers and the image's exact bytes") {
  std::string path = lodkit::test::sharedData("gltf/BoxTextured.glb");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  lodkit::GltfSource output = sourceOf(simplified(asset, lodkit::OutputFormat::Glb));
  const json& before = asset.gltf->document;
  const json& after = output.document;
  for (const char* key : {"asset", "materials", "textures", "samplers", "scenes", "scene"}) {
    CAPTURE(key);
    CHECK(after[key] == before[key]);
  }
  CHECK(after["nodes"].size() == before["nodes"].size());
  REQUIRE(output.imageBytes.size() == 1);
  CHECK(output.imageBytes[0] == asset.gltf->imageBytes[0]);
  CHECK(after["images"][0]["mimeType"] == "image/png");
}

TEST_CASE("extras, unknown extensions, animation data and point primitives pass through exactly") {
  lodkit::test::GltfBuilder builder;
  std::vector<float> grid;
  std::vector<uint16_t> indices;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) grid.insert(grid.end(), {float(i), float(j), float(i * j % 3) * 0.1f});
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i) {
      uint16_t a = uint16_t(j * 6 + i);
      indices.insert(indices.end(),
                     {a, uint16_t(a + 1), uint16_t(a + 7), a, uint16_t(a + 7), uint16_t(a + 6)});
    }
  }
  int positions = builder.addPositions(grid);
  int index = builder.addAccessor(indices, 5123, "SCALAR", 1);
  std::vector<uint8_t> colors = {255, 0, 0, 255, 0, 255, 0, 255};
  int pointPositions = builder.addPositions({0, 0, 1, 1, 1, 1});
  int pointColors = builder.addAccessor(colors, 5121, "VEC4", 4, true);
  std::vector<float> times = {0, 1, 2}, translations = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  int input = builder.addAccessor(times, 5126, "SCALAR", 1);
  builder.document["accessors"][size_t(input)]["min"] = {0.0};
  builder.document["accessors"][size_t(input)]["max"] = {2.0};
  int output = builder.addAccessor(translations, 5126, "VEC3", 3);
  builder.addMeshNode(json::array(
      {{{"attributes", {{"POSITION", positions}}}, {"indices", index}, {"extras", {{"tag", "kept"}}}},
       {{"attributes", {{"POSITION", pointPositions}, {"COLOR_0", pointColors}}}, {"mode", 0}}}));
  builder.document["nodes"][0]["extras"] = {{"gameplay", {{"health", 7}}}};
  builder.document["nodes"][0]["extensions"] = {{"VENDOR_custom", {{"flag", true}}}};
  builder.document["extensionsUsed"] = {"VENDOR_custom"};
  builder.document["animations"] = json::array(
      {{{"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})},
        {"samplers", json::array({{{"input", input}, {"output", output}}})}}});
  Asset asset;
  REQUIRE(lodkit::readAsset("in.glb", builder.glb(), nullptr, &asset).ok());
  lodkit::GltfSource written = sourceOf(simplified(asset, lodkit::OutputFormat::Glb));
  const json& document = written.document;
  CHECK(document["nodes"][0]["extras"]["gameplay"]["health"] == 7);
  CHECK(document["nodes"][0]["extensions"]["VENDOR_custom"]["flag"] == true);
  CHECK(document["extensionsUsed"] == json({"VENDOR_custom"}));
  CHECK(document["meshes"][0]["primitives"][0]["extras"]["tag"] == "kept");
  // The animation's accessors were copied byte for byte.
  lodkit::AccessorData copied;
  REQUIRE(lodkit::readAccessor(written, document["animations"][0]["samplers"][0]["output"].get<int64_t>(),
                               &copied)
              .ok());
  CHECK(lodkit::accessorFloats(copied) == translations);
  // The point primitive kept its mode and its normalized colours (VEC4 bytes, stride 4).
  const json& points = document["meshes"][0]["primitives"][1];
  CHECK(points["mode"] == 0);
  REQUIRE(lodkit::readAccessor(written, points["attributes"]["COLOR_0"].get<int64_t>(), &copied).ok());
  CHECK(copied.bytes == colors);
  CHECK(copied.normalized);
}

TEST_CASE("OBJ output reads back with its materials, triangles and flipped texture coordinates") {
  std::string path = lodkit::test::sharedData("meshes/pirate.obj");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  LodOptions options;
  options.ratios = {0.5};
  std::vector<MeshLods> lods;
  REQUIRE(lodkit::buildLods(asset, options, &lods).ok());
  std::vector<uint8_t> obj;
  REQUIRE(lodkit::writeAsset(asset, lods, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Obj, &obj).ok());
  Asset back;
  REQUIRE(lodkit::readAsset("back.obj", obj, nullptr, &back).ok());
  CHECK(back.meshes[0].triangleCount() == lods[0].reports[0].triangles);
  // Primitives left with triangles come back in order, one per usemtl, under their material's name.
  std::vector<const lodkit::Primitive*> kept;
  for (const lodkit::Primitive& primitive : lods[0].levels[0].primitives)
    if (!primitive.indices.empty()) kept.push_back(&primitive);
  REQUIRE(back.meshes[0].primitives.size() == kept.size());
  for (size_t p = 0; p < kept.size(); ++p) {
    const lodkit::Primitive& read = back.meshes[0].primitives[p];
    CHECK(back.materialNames[size_t(read.material)] == asset.materialNames[size_t(kept[p]->material)]);
    CHECK(read.indices == kept[p]->indices);
    // %.9g round-trips a float; the two flips (1 - (1 - v)) may cost an ulp.
    const lodkit::VertexStream* uvWritten = kept[p]->findStream("TEXCOORD_0");
    const lodkit::VertexStream* uvRead = read.findStream("TEXCOORD_0");
    REQUIRE(uvRead);
    REQUIRE(uvRead->values.size() == uvWritten->values.size());
    for (size_t i = 0; i < uvRead->values.size(); ++i)
      CHECK(uvRead->values[i] == doctest::Approx(uvWritten->values[i]).epsilon(1e-6));
    CHECK(read.positions == kept[p]->positions);
  }
}

TEST_CASE("files are written atomically: no partial or temporary file survives a failure") {
  std::string directory = "build/pipeline_test_output";
  ::mkdir("build", 0755);
  ::mkdir(directory.c_str(), 0755);
  std::string target = directory + "/atomic.bin";
  std::remove(target.c_str());
  REQUIRE(lodkit::writeFileAtomically(target, {1, 2, 3}).ok());
  std::vector<uint8_t> back;
  REQUIRE(lodkit::readWholeFile(target, 16, &back).ok());
  CHECK(back == std::vector<uint8_t>{1, 2, 3});
  Status status = lodkit::writeFileAtomically(directory + "/missing/dir/out.glb", {1});
  CHECK_FALSE(status.ok());
  CHECK(status.message.find("missing/dir/out.glb") != std::string::npos);
  struct stat info;
  CHECK(::stat((directory + "/missing").c_str(), &info) != 0);
  std::remove(target.c_str());
}

TEST_CASE(
    "the atomic writer follows no planted symlink, keeps the replaced file's mode, leaves no temporary") {
  // Issue 15, defect 5: "<out>.tmp-<pid>" was opened without O_EXCL | O_NOFOLLOW (a symlink planted there
  // had its target overwritten), and the output's mode was reset.
  namespace fs = std::filesystem;
  const std::string directory = "build/pipeline_test_output/atomic";
  fs::remove_all(directory);
  fs::create_directories(directory);
  const std::string target = directory + "/out.glb", victim = directory + "/victim.txt";
  REQUIRE(lodkit::writeFileAtomically(victim, {'v'}).ok());
  for (int n = 0; n < 4; ++n)  // every name the fallback would try first, and the old one
    fs::create_symlink("victim.txt",
                       target + ".tmp-" + std::to_string(long(getpid())) + "-" + std::to_string(n));
  fs::create_symlink("victim.txt", target + ".tmp-" + std::to_string(long(getpid())));
  REQUIRE(lodkit::writeFileAtomically(target, {1, 2, 3}).ok());
  std::vector<uint8_t> back;
  REQUIRE(lodkit::readWholeFile(victim, 16, &back).ok());
  CHECK(back == std::vector<uint8_t>{'v'});
  REQUIRE(lodkit::readWholeFile(target, 16, &back).ok());
  CHECK(back == std::vector<uint8_t>{1, 2, 3});
  CHECK(!fs::is_symlink(target));
  ::chmod(target.c_str(), 0640);
  REQUIRE(lodkit::writeFileAtomically(target, {4, 5}).ok());
  struct stat info;
  REQUIRE(::stat(target.c_str(), &info) == 0);
  CHECK((info.st_mode & 07777) == 0640);
  size_t temporaries = 0;
  for (const auto& entry : fs::directory_iterator(directory))
    if (entry.path().filename().string().find("out.glb.tmp-") == 0 && !fs::is_symlink(entry.symlink_status()))
      ++temporaries;
  CHECK(temporaries == 0);
  fs::remove_all(directory);
}

TEST_CASE(
    "valid inputs give valid outputs: image types from their bytes, required extensions used, no foreign "
    "colours") {
  // Issue 15, defect 7.
  lodkit::test::GltfBuilder builder;
  int positions = builder.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  int indices = builder.addAccessor(std::vector<uint16_t>{0, 1, 2, 2, 1, 3}, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}, {"indices", indices}}}));
  const std::vector<uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0, 16, 'J', 'F', 'I', 'F', 0, 1};
  const std::vector<uint8_t> tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 24, 0, 0, 0, 255};
  builder.document["images"] = json::array({{{"uri", "texture"}}, {{"uri", "old.tga"}}});
  builder.document["extensionsRequired"] = {"KHR_materials_unlit"};
  std::map<std::string, std::vector<uint8_t>> files = {
      {"scene.bin", builder.bin}, {"texture", jpeg}, {"old.tga", tga}};
  auto resources = lodkit::makeMemoryResources(files);
  Asset asset;
  REQUIRE(
      lodkit::readAsset("scene.gltf", builder.gltfWithSideFile("scene.bin"), resources.get(), &asset).ok());
  const lodkit::GltfSource written = sourceOf(simplified(asset, lodkit::OutputFormat::Glb, 1.0));
  const json& images = written.document["images"];
  CHECK(images[0]["mimeType"] == "image/jpeg");  // was image/png: the URI has no extension
  CHECK(images[0].contains("bufferView"));
  CHECK(images[1]["mimeType"] == "image/png");  // a TGA is not glTF: converted (image_output_test.cpp)
  CHECK(!images[1].contains("uri"));
  const json& used = written.document["extensionsUsed"];
  CHECK(std::find(used.begin(), used.end(), "KHR_materials_unlit") != used.end());
  // COLOR_0 from unsigned ints is not glTF: refused by name (it was read as colours of 1e9).
  lodkit::test::GltfBuilder colours;
  int p = colours.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  int c = colours.addAccessor(std::vector<uint32_t>{1000000000, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 5125,
                              "VEC4", 4);
  colours.addMeshNode(json::array({{{"attributes", {{"POSITION", p}, {"COLOR_0", c}}}}}));
  Status status = lodkit::readAsset("colours.glb", colours.glb(), nullptr, &asset);
  CHECK_FALSE(status.ok());
  CHECK(status.message.find(
            "COLOR_0 (accessor componentType 5125): must be float, or normalized unsigned byte or short") !=
        std::string::npos);
}

TEST_CASE("meshes without a chain are written as read, never dropped") {
  std::string path = lodkit::test::sharedData("gltf/2CylinderEngine.glb");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  std::vector<uint8_t> glb;
  REQUIRE(lodkit::writeAsset(asset, {}, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &glb).ok());
  Asset back;
  REQUIRE(lodkit::readAsset("copy.glb", glb, nullptr, &back).ok());
  REQUIRE(back.meshes.size() == asset.meshes.size());
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    REQUIRE(back.meshes[m].primitives.size() == asset.meshes[m].primitives.size());
    for (size_t p = 0; p < asset.meshes[m].primitives.size(); ++p) {
      CHECK(back.meshes[m].primitives[p].indices == asset.meshes[m].primitives[p].indices);
      CHECK(back.meshes[m].primitives[p].positions == asset.meshes[m].primitives[p].positions);
      CHECK(back.meshes[m].primitives[p].material == asset.meshes[m].primitives[p].material);
    }
  }
}
