// Bad input: every file in ../shared/data/bad has a documented outcome, and generated hostile inputs
// (lying GLB lengths, offsets near 2^32, deep JSON, truncation, byte flips) fail with a clear message.
#include <doctest/doctest.h>

#include "gltf_builder.h"
#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/writers.h"
#include "shared_data.h"

using lodkit::Asset;
using lodkit::readAsset;
using lodkit::Status;
using lodkit::test::GltfBuilder;
using nlohmann::json;

namespace {

GltfBuilder triangleBuilder() {
  GltfBuilder builder;
  int positions = builder.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  int indices = builder.addAccessor(std::vector<uint16_t>{0, 1, 2}, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}}}, {"indices", indices}}}));
  return builder;
}

std::string errorOf(const std::vector<uint8_t>& bytes, const char* name = "bad.glb") {
  Asset asset;
  Status status = readAsset(name, bytes, nullptr, &asset);
  CHECK(asset.meshes.empty());
  return status.ok() ? "(loaded)" : status.message;
}

void put32(std::vector<uint8_t>* bytes, size_t offset, uint32_t value) {
  for (int k = 0; k < 4; ++k) (*bytes)[offset + k] = uint8_t(value >> (8 * k));
}

}  // namespace

TEST_CASE("shared bad files: documented outcomes") {
  struct Outcome {
    const char* file;
    const char* error;    // expected message after the path, "" when the file loads
    const char* warning;  // expected start of the first warning after the path, "" for none
  };
  // BoxBadNormals: zero and short normals are repaired (recoverable). BoxWithInfinites: infinite
  // positions cannot be repaired (error). IndexOutOfRange: the triangle naming vertex 255 is dropped
  // (recoverable); AllIndicesOutOfRange: nothing would be left (error). MissingBin: the buffer is
  // required (error). NoScene: loads with no meshes; simplify/lods then fail (checked below).
  const Outcome outcomes[] = {
      {"bad/BoxBadNormals.glb", "",
       ": /meshes/0/primitives/0/attributes/NORMAL: zero-length normals replaced by face normals (4 "
       "vertices)"},
      {"bad/BoxWithInfinites.glb",
       ": /accessors/2: element 0 component 0 is -infinity (used by "
       "/meshes/0/primitives/0/attributes/POSITION)",
       ""},
      {"bad/IndexOutOfRange/IndexOutOfRange.gltf", "",
       ": /meshes/0/primitives/0/indices: dropped 1 of 12 triangles: they name vertices that do not exist "
       "(e.g. index 255, but there are 24 vertices)"},
      {"bad/IndexOutOfRange/AllIndicesOutOfRange.gltf",
       ": /meshes/0/primitives/0/indices: all 12 triangles: they name vertices that do not exist (e.g. index "
       "65535, but there are 24 vertices); nothing left to load",
       ""},
      {"bad/MissingBin/BoxTextured.gltf", ": /buffers/0/uri: cannot open '", ""},
      {"bad/NoScene.gltf", "", ""},
  };
  for (const Outcome& outcome : outcomes) {
    std::string path = lodkit::test::sharedData(outcome.file);
    if (path.empty()) continue;
    CAPTURE(path);
    Asset asset;
    Status status = lodkit::readAssetFile(path, &asset);
    if (*outcome.error) {
      REQUIRE_FALSE(status.ok());
      CHECK(status.message.rfind(path + outcome.error, 0) == 0);
      CHECK(asset.meshes.empty());
      continue;
    }
    REQUIRE_MESSAGE(status.ok(), status.message);
    if (*outcome.warning) {
      REQUIRE_FALSE(asset.warnings.empty());
      CHECK(asset.warnings[0] == path + outcome.warning);
    } else {
      CHECK(asset.warnings.empty());
    }
  }
  std::string noScene = lodkit::test::sharedData("bad/NoScene.gltf");
  if (!noScene.empty()) {
    Asset asset;
    REQUIRE(lodkit::readAssetFile(noScene, &asset).ok());
    std::vector<lodkit::MeshLods> lods;
    Status status = lodkit::buildLods(asset, lodkit::LodOptions(), &lods);
    CHECK(status.message == noScene + ": no triangle meshes to simplify");
  }
}

TEST_CASE("GLB chunk lengths that lie") {
  std::vector<uint8_t> good = triangleBuilder().glb();
  std::vector<uint8_t> bytes = good;
  put32(&bytes, 8, uint32_t(good.size() + 100));
  CHECK(errorOf(bytes) == "bad.glb: GLB header: declares " + std::to_string(good.size() + 100) +
                              " bytes but the file has " + std::to_string(good.size()) + " (truncated)");
  bytes = good;
  put32(&bytes, 12, 0xFFFFFFF0u);
  CHECK(errorOf(bytes) == "bad.glb: GLB chunk 0: length 4294967280 runs past the end of the file");
  bytes = good;
  uint32_t jsonLength =
      uint32_t(good[12]) | uint32_t(good[13]) << 8 | uint32_t(good[14]) << 16 | uint32_t(good[15]) << 24;
  put32(&bytes, 20 + jsonLength, 0x7FFFFFFFu);
  CHECK(errorOf(bytes) == "bad.glb: GLB chunk 1: length 2147483647 runs past the end of the file");
  bytes = good;
  put32(&bytes, 4, 1);
  CHECK(errorOf(bytes) == "bad.glb: GLB header: version 1, expected 2");
}

TEST_CASE("byte offsets and counts near 2^32 (and 2^53) are range errors, not wraparounds") {
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["bufferViews"][0]["byteOffset"] = 4294967292u;
    CHECK(errorOf(builder.glb())
              .rfind("bad.glb: /bufferViews/0/byteLength: range 4294967292+36 exceeds buffer 0", 0) == 0);
  }
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["accessors"][0]["byteOffset"] = 4294967292u;
    CHECK(errorOf(builder.glb()) ==
          "bad.glb: /accessors/0/byteOffset: elements run past the end of their bufferView (36 bytes) "
          "(used by /meshes/0/primitives/0/attributes/POSITION)");
  }
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["accessors"][0]["count"] = 4294967295u;
    CHECK(errorOf(builder.glb()) ==
          "bad.glb: /accessors/0/count: too large (used by /meshes/0/primitives/0/attributes/POSITION)");
  }
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["accessors"][0]["byteOffset"] = 9007199254740993.0;  // 2^53 + 1: not an exact integer
    CHECK(errorOf(builder.glb()).find("/accessors/0/byteOffset: not a non-negative integer below 2^53") !=
          std::string::npos);
  }
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["bufferViews"][0]["byteStride"] = 4294967296u;
    CHECK(errorOf(builder.glb()) == "bad.glb: /bufferViews/0/byteStride: must be a multiple of 4 in 4..252");
  }
}

TEST_CASE(
    "decoding is bounded by a budget: an 89 M-element accessor with no bufferView, one reused 300 times") {
  // Issue 15, defect 2: the first took 3 GB and 52 s before failing, the second 24 s.
  {
    GltfBuilder builder = triangleBuilder();
    builder.document["accessors"].push_back({{"componentType", 5126}, {"count", 89000000}, {"type", "VEC3"}});
    builder.document["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
        builder.document["accessors"].size() - 1;
    const std::string error = errorOf(builder.glb());
    CHECK(error.find("/accessors/2/count: decoding 1068000000 more bytes would exceed the decode budget of "
                     "67108864") != std::string::npos);
  }
  {
    GltfBuilder builder;
    std::vector<float> positions;
    for (int i = 0; i < 3 * 100000; ++i) positions.push_back(float(i % 977) * 0.01f);
    int accessor = builder.addPositions(positions);
    json primitives = json::array();
    for (int p = 0; p < 300; ++p)
      primitives.push_back({{"attributes", {{"POSITION", accessor}}}, {"mode", 0}});
    builder.addMeshNode(primitives);
    const std::string error = errorOf(builder.glb());
    CHECK(error.find("would exceed the decode budget") != std::string::npos);
  }
  // The budget is the caller's to set: a small one refuses even the triangle, a default one reads it.
  Asset asset;
  lodkit::ReadLimits tight;
  tight.maxDecodedBytes = 16;
  CHECK(readAsset("tight.glb", triangleBuilder().glb(), nullptr, &asset, tight)
            .message.find("decode budget of 16 bytes") != std::string::npos);
  CHECK(readAsset("fine.glb", triangleBuilder().glb(), nullptr, &asset).ok());
}

TEST_CASE("a chain has at most 33 levels") {
  Asset asset;
  REQUIRE(readAsset("triangle.glb", triangleBuilder().glb(), nullptr, &asset).ok());
  lodkit::LodOptions options;
  options.ratios.assign(34, 1.0);
  std::vector<lodkit::MeshLods> lods;
  CHECK(lodkit::buildLods(asset, options, &lods).message == "at most 33 levels (--levels / --errors)");
  options.ratios.assign(33, 1.0);
  CHECK(lodkit::buildLods(asset, options, &lods).ok());
}

TEST_CASE("path-traversal URIs in buffers are refused; in images they cost the image, with a warning") {
  GltfBuilder builder = triangleBuilder();
  auto resources = lodkit::makeMemoryResources({{"t.bin", builder.bin}});
  Asset asset;
  Status status = readAsset("t.gltf", builder.gltfWithSideFile("../../etc/passwd"), resources.get(), &asset);
  CHECK(status.message ==
        "t.gltf: /buffers/0/uri: refused URI '../../etc/passwd': '..' leaves the asset's folder");
  builder.document["images"] = json::array({{{"uri", "..%2F..%2Fsecret.png"}}});
  REQUIRE(readAsset("t.gltf", builder.gltfWithSideFile("t.bin"), resources.get(), &asset).ok());
  REQUIRE(asset.warnings.size() == 1);
  CHECK(asset.warnings[0] ==
        "t.gltf: /images/0/uri: refused URI '..%2F..%2Fsecret.png': '..' leaves the asset's folder (image 0 "
        "is left out of the output, with the textures that use it)");
}

TEST_CASE("JSON nested 100,000 deep is rejected before parsing") {
  std::string text = "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + std::string(100000, '[') +
                     std::string(100000, ']') + "}";
  CHECK(errorOf(lodkit::test::bytesOf(text), "deep.gltf") ==
        "deep.gltf: byte 163: JSON nests deeper than 128 levels");
  // Brackets inside strings are not nesting.
  std::string quoted = "{\"asset\":{\"version\":\"2.0\"},\"extras\":\"" + std::string(1000, '[') + "\"}";
  Asset asset;
  CHECK(readAsset("quoted.gltf", lodkit::test::bytesOf(quoted), nullptr, &asset).ok());
}

TEST_CASE("KHR_draco_mesh_compression gives a clear 'not supported'") {
  GltfBuilder builder = triangleBuilder();
  builder.document["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  CHECK(errorOf(builder.glb())
            .rfind("bad.glb: /extensionsRequired/0: KHR_draco_mesh_compression is not supported", 0) == 0);
  builder.document.erase("extensionsRequired");
  builder.document["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_draco_mesh_compression", {{"bufferView", 0}}}};
  CHECK(errorOf(builder.glb()) ==
        "bad.glb: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: Draco-compressed geometry is "
        "not "
        "supported (decompress it first)");
}

TEST_CASE("every truncation of a GLB and of a .gltf fails cleanly") {
  std::vector<uint8_t> glb = triangleBuilder().glb();
  for (size_t length = 0; length < glb.size(); ++length) {
    std::vector<uint8_t> cut(glb.begin(), glb.begin() + length);
    CAPTURE(length);
    CHECK(errorOf(cut) != "(loaded)");
  }
  std::string text = triangleBuilder().document.dump();
  for (size_t length = 0; length < text.size(); length += 7) {
    CAPTURE(length);
    CHECK(errorOf(lodkit::test::bytesOf(text.substr(0, length)), "cut.gltf") != "(loaded)");
  }
}

TEST_CASE("byte flips in a real GLB never crash the reader") {
  std::string path = lodkit::test::sharedData("gltf/BoxTextured.glb");
  if (path.empty()) return;
  std::vector<uint8_t> original;
  REQUIRE(lodkit::readWholeFile(path, lodkit::kMaxResourceBytes, &original).ok());
  // A fixed xorshift sequence: the same flips every run.
  uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&state]() {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  size_t loaded = 0, refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> bytes = original;
    for (int flip = 0; flip < 4; ++flip) bytes[next() % bytes.size()] ^= uint8_t(1u << (next() % 8));
    Asset asset;
    Status status = readAsset("flipped.glb", bytes, nullptr, &asset);
    if (status.ok()) {
      ++loaded;
      // Whatever loads must also write: the writer copies every accessor and image it keeps.
      std::vector<uint8_t> out;
      Status written =
          lodkit::writeAsset(asset, {}, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &out);
      CHECK((written.ok() ? !out.empty() : written.message.rfind("flipped.glb: ", 0) == 0));
    } else {
      ++refused;
      CHECK(status.message.rfind("flipped.glb: ", 0) == 0);
    }
  }
  MESSAGE("byte flips: " << loaded << " loaded, " << refused << " refused");
}

TEST_CASE("a side-file URI naming a directory is refused before any allocation") {
  std::string folder = lodkit::test::sharedData("gltf");
  if (folder.empty()) return;
  auto resources = lodkit::makeFolderResources(folder + "/..");
  std::vector<uint8_t> bytes;
  Status status = resources->read("gltf", lodkit::kMaxResourceBytes, &bytes);
  CHECK(status.message == "'" + folder + "/../gltf' is not a regular file");
  CHECK(bytes.empty());
}

TEST_CASE("byte flips in OBJ and OFF text never crash the readers") {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\nusemtl a\nf 1/1/1 2/2/1 3/2/1 4/1/1\n";
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  uint64_t state = 0x2545F4914F6CDD1Dull;
  auto next = [&state]() {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  for (const auto& [name, text] : {std::pair<const char*, std::string>{"f.obj", obj}, {"f.off", off}}) {
    for (int trial = 0; trial < 1000; ++trial) {
      std::string flipped = text;
      for (int flip = 0; flip < 3; ++flip) flipped[next() % flipped.size()] = char(next() % 256);
      Asset asset;
      Status status = readAsset(name, lodkit::test::bytesOf(flipped), nullptr, &asset);
      if (status.ok()) {
        // Whatever loads is a valid triangle list.
        for (const lodkit::Primitive& primitive : asset.meshes[0].primitives) {
          for (uint32_t index : primitive.indices) CHECK(index < primitive.vertexCount());
        }
      } else {
        CHECK(status.message.rfind(std::string(name) + ": line ", 0) == 0);
      }
    }
  }
}
