// OBJ and OFF readers: micro files with exact expectations, and their error messages.
#include <doctest/doctest.h>

#include "gltf_builder.h"
#include "lodkit/asset.h"
#include "shared_data.h"

using lodkit::Asset;
using lodkit::readAsset;
using lodkit::test::bytesOf;

TEST_CASE("OBJ: a quad is fan-triangulated, usemtl groups become primitives, vt flips to glTF's v") {
  // 4---3      red: the quad 1 2 3 4 → triangles (1 2 3) (1 3 4)
  // |   |      blue: one triangle with negative (relative) indices
  // 1---2
  const char* text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
      "usemtl red\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
      "usemtl blue\nf -4/1/1 -3/2/1 -2/3/1\n";
  Asset asset;
  REQUIRE(readAsset("quad.obj", bytesOf(text), nullptr, &asset).ok());
  REQUIRE(asset.meshes.size() == 1);
  CHECK(asset.materialNames == std::vector<std::string>{"red", "blue"});
  const auto& primitives = asset.meshes[0].primitives;
  REQUIRE(primitives.size() == 2);
  CHECK(primitives[0].material == 0);
  CHECK(primitives[0].indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
  CHECK(primitives[0].vertexCount() == 4);
  const lodkit::VertexStream* uv = primitives[0].findStream("TEXCOORD_0");
  REQUIRE(uv);
  CHECK(uv->values == std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0});  // v_gltf = 1 - v_obj
  REQUIRE(primitives[0].findStream("NORMAL"));
  CHECK(primitives[0].findStream("COLOR_0") == nullptr);
  CHECK(primitives[1].material == 1);
  CHECK(primitives[1].indices == std::vector<uint32_t>{0, 1, 2});
  CHECK(primitives[1].positions == std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0});
  CHECK(asset.warnings.empty());
}

TEST_CASE("OBJ: vertex colours 'v x y z r g b' become COLOR_0; corners sharing v/vt/vn share a vertex") {
  const char* text = "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 1 1 1\nf 1 2 3\nf 3 2 4\n";
  Asset asset;
  REQUIRE(readAsset("colours.obj", bytesOf(text), nullptr, &asset).ok());
  const auto& primitive = asset.meshes[0].primitives[0];
  CHECK(primitive.vertexCount() == 4);
  CHECK(primitive.indices == std::vector<uint32_t>{0, 1, 2, 2, 1, 3});
  const lodkit::VertexStream* color = primitive.findStream("COLOR_0");
  REQUIRE(color);
  CHECK(color->width == 3);
  CHECK(color->values == std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1});
}

TEST_CASE("OBJ errors name the line") {
  Asset asset;
  lodkit::Status status = readAsset("bad.obj", bytesOf("v 0 0 0\nv 1 0 0\nf 1 2 5\n"), nullptr, &asset);
  CHECK_FALSE(status.ok());
  CHECK(status.message == "bad.obj: line 3: vertex index 5 but only 2 defined so far");
  status = readAsset("nan.obj", bytesOf("v 0 nan 0\n"), nullptr, &asset);
  CHECK(status.message == "nan.obj: line 1: 'nan' is not a finite number");
  status = readAsset("empty.obj", bytesOf("# nothing\n"), nullptr, &asset);
  CHECK(status.message == "empty.obj: line 1: no faces");
  CHECK(asset.meshes.empty());
}

TEST_CASE("OFF: polygons fan-triangulated, COFF colours in [0, 1], lying counts refused") {
  Asset asset;
  REQUIRE(
      readAsset("quad.off", bytesOf("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), nullptr, &asset)
          .ok());
  CHECK(asset.meshes[0].primitives[0].indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
  REQUIRE(
      readAsset("c.off",
                bytesOf("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n"),
                nullptr, &asset)
          .ok());
  const lodkit::VertexStream* color = asset.meshes[0].primitives[0].findStream("COLOR_0");
  REQUIRE(color);
  CHECK(color->values == std::vector<float>{1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1});
  lodkit::Status status = readAsset("lie.off", bytesOf("OFF\n3000000000 1 0\n0 0 0\n"), nullptr, &asset);
  CHECK_FALSE(status.ok());
  CHECK(status.message.find("more vertices and faces than the file holds") != std::string::npos);
  status = readAsset("range.off", bytesOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), nullptr, &asset);
  CHECK(status.message == "range.off: line 6: face 0 names vertex 7 but there are 3");
}

TEST_CASE("shared meshes load with their documented sizes") {
  struct Expected {
    const char* file;
    size_t triangles;
    size_t primitives;
  };
  // Triangle counts after fan triangulation (pirate.obj has quads: 2527 faces → 5010 triangles).
  for (const Expected& expected :
       {Expected{"meshes/bunny00.off", 75408, 1}, Expected{"meshes/fandisk.off", 12946, 1},
        Expected{"meshes/pirate.obj", 5010, 7}}) {
    std::string path = lodkit::test::sharedData(expected.file);
    if (path.empty()) continue;
    Asset asset;
    REQUIRE(lodkit::readAssetFile(path, &asset).ok());
    CHECK(asset.meshes[0].triangleCount() == expected.triangles);
    CHECK(asset.meshes[0].primitives.size() == expected.primitives);
  }
}
