// Images and morph animations in glTF output (issue 18, item 6): external images resolved relative to
// the asset (backslashes, percent-escapes), embedded in .glb and copied beside .gltf, formats glTF does
// not allow converted to PNG or kept as side files, missing images left out cleanly, morph-weight
// channels repeated onto the LOD nodes.
#include <doctest/doctest.h>

#include <map>

#include "gltf_builder.h"
#include "gltf_source.h"
#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/writers.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

using lodkit::Asset;
using lodkit::Status;
using lodkit::WrittenAsset;
using lodkit::test::GltfBuilder;
using nlohmann::json;

namespace {

using Bytes = std::vector<uint8_t>;

const Bytes kPng = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
const Bytes kJpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0, 16, 'J', 'F', 'I', 'F', 0, 1};
const Bytes kDds = {'D', 'D', 'S', ' ', 124, 0, 0, 0, 7, 16, 8, 0, 4, 0, 0, 0};

// 2×1 pixels, left red, right blue, as RGB rows top-first.
const Bytes kPixels = {255, 0, 0, 0, 0, 255};

// An uncompressed 24-bit TGA (type 2, origin top-left) of 2×1 kPixels: no magic number at all.
Bytes tga2x1() {
  Bytes bytes = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 24, 0x20};
  for (size_t p = 0; p < kPixels.size(); p += 3)
    bytes.insert(bytes.end(), {kPixels[p + 2], kPixels[p + 1], kPixels[p]});
  return bytes;
}

// A 24-bit BMP (BITMAPINFOHEADER, rows bottom-up, BGR, padded to 4 bytes) of 2×1 kPixels.
Bytes bmp2x1() {
  auto put32 = [](Bytes* out, uint32_t value) {
    for (int k = 0; k < 4; ++k) out->push_back(uint8_t(value >> (8 * k)));
  };
  Bytes bytes = {'B', 'M'};
  put32(&bytes, 14 + 40 + 8);
  put32(&bytes, 0);
  put32(&bytes, 14 + 40);
  for (uint32_t value : {40u, 2u, 1u}) put32(&bytes, value);
  bytes.insert(bytes.end(), {1, 0, 24, 0});  // planes, bits per pixel
  for (uint32_t value : {0u, 8u, 2835u, 2835u, 0u, 0u}) put32(&bytes, value);
  bytes.insert(bytes.end(), {0, 0, 255, 255, 0, 0, 0, 0});  // red, blue (BGR), 2 bytes of row padding
  return bytes;
}

// RGB pixels of a PNG, decoded by stb (the conversions' bytes are checked by what they show).
Bytes pixelsOf(const Bytes& png, int* width, int* height) {
  int channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(png.data(), int(png.size()), width, height, &channels, 3);
  REQUIRE(pixels != nullptr);
  Bytes rgb(pixels, pixels + size_t(*width) * size_t(*height) * 3);
  stbi_image_free(pixels);
  return rgb;
}

bool isPng(const Bytes& bytes) {
  return bytes.size() > 8 && Bytes(bytes.begin(), bytes.begin() + 8) == Bytes(kPng.begin(), kPng.begin() + 8);
}

// A textured quad: 2 triangles with TEXCOORD_0, material 0, plus the given images/textures/material.
GltfBuilder texturedQuad(const json& images, const json& textures, const json& material) {
  GltfBuilder builder;
  int positions = builder.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  int texcoords = builder.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1}, 5126, "VEC2", 2);
  int indices = builder.addAccessor(std::vector<uint16_t>{0, 1, 2, 2, 1, 3}, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", texcoords}}},
                                    {"indices", indices},
                                    {"material", 0}}}));
  builder.document["images"] = images;
  builder.document["textures"] = textures;
  builder.document["materials"] = json::array({material});
  return builder;
}

json baseColour(int texture) {
  return {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}}}}};
}

Asset readGltf(GltfBuilder& builder, std::map<std::string, Bytes> files) {
  files["scene.bin"] = builder.bin;
  auto resources = lodkit::makeMemoryResources(std::move(files));
  Asset asset;
  Status status =
      lodkit::readAsset("scene.gltf", builder.gltfWithSideFile("scene.bin"), resources.get(), &asset);
  REQUIRE_MESSAGE(status.ok(), status.message);
  return asset;
}

WrittenAsset written(const Asset& asset, lodkit::OutputFormat format, const std::string& name) {
  WrittenAsset out;
  Status status = lodkit::writeAssetFiles(asset, {}, lodkit::LodLayout::MsftLod, format, name, &out);
  REQUIRE_MESSAGE(status.ok(), status.message);
  return out;
}

lodkit::GltfSource glbSource(const Bytes& bytes) {
  lodkit::GltfSource source;
  std::vector<std::string> warnings;
  Status status = lodkit::loadGltfSource("out.glb", bytes, nullptr, &source, &warnings);
  REQUIRE_MESSAGE(status.ok(), status.message);
  return source;
}

json gltfDocument(const Bytes& bytes) {
  return json::parse(bytes.begin(), bytes.end());
}

}  // namespace

TEST_CASE(
    "image URIs: '\\' separates folders, %-escapes are decoded, and they stay inside the asset's folder") {
  GltfBuilder builder = texturedQuad(json::array({{{"uri", "textures\\Spider%20Tex.jpg"}},
                                                  {{"uri", "..\\..\\secret.png"}},
                                                  {{"uri", "C:\\art\\tex.png"}},
                                                  {{"uri", "\\\\server\\share\\tex.png"}}}),
                                     json::array({{{"source", 0}}}), baseColour(0));
  Asset asset = readGltf(builder, {{"textures/Spider Tex.jpg", kJpeg}, {"secret.png", kPng}});
  CHECK(asset.gltf->imageFiles[0] == "textures/Spider Tex.jpg");
  CHECK(asset.gltf->imageBytes[0] == kJpeg);
  const std::string left = " is left out of the output, with the textures that use it)";
  REQUIRE(asset.warnings.size() == 3);
  CHECK(
      asset.warnings[0] ==
      "scene.gltf: /images/1/uri: refused URI '..\\..\\secret.png': '..' leaves the asset's folder (image 1" +
          left);
  CHECK(asset.warnings[1] ==
        "scene.gltf: /images/2/uri: refused URI 'C:\\art\\tex.png': URI scheme or drive letter (image 2" +
            left);
  CHECK(asset.warnings[2] ==
        "scene.gltf: /images/3/uri: refused URI '\\\\server\\share\\tex.png': absolute path (image 3" + left);
  // The side-file name is also what a build records as read (the CLI's depfile).
  CHECK(lodkit::sideFileName("a%5Cb\\c%2Fd.png") == "a/b/c/d.png");
}

TEST_CASE("a .glb embeds external images; a .gltf copies them beside itself at the same relative path") {
  GltfBuilder builder =
      texturedQuad(json::array({{{"uri", "textures\\Spider%20Tex.jpg"}}, {{"uri", "b.png"}}}),
                   json::array({{{"source", 0}}, {{"source", 1}}}), baseColour(0));
  Asset asset = readGltf(builder, {{"textures/Spider Tex.jpg", kJpeg}, {"b.png", kPng}});

  WrittenAsset glb = written(asset, lodkit::OutputFormat::Glb, "out.glb");
  CHECK(glb.sideFiles.empty());
  CHECK(glb.warnings.empty());
  lodkit::GltfSource inside = glbSource(glb.bytes);
  const json& images = inside.document["images"];
  REQUIRE(images.size() == 2);
  CHECK(images[0] == json{{"bufferView", images[0]["bufferView"]}, {"mimeType", "image/jpeg"}});
  CHECK(images[1] == json{{"bufferView", images[1]["bufferView"]}, {"mimeType", "image/png"}});
  CHECK(inside.imageBytes[0] == kJpeg);
  CHECK(inside.imageBytes[1] == kPng);

  WrittenAsset gltf = written(asset, lodkit::OutputFormat::Gltf, "out.gltf");
  const json document = gltfDocument(gltf.bytes);
  CHECK(document["images"][0] == json{{"uri", "textures/Spider%20Tex.jpg"}, {"mimeType", "image/jpeg"}});
  CHECK(document["images"][1] == json{{"uri", "b.png"}, {"mimeType", "image/png"}});
  REQUIRE(gltf.sideFiles.size() == 2);
  CHECK(gltf.sideFiles[0].path == "textures/Spider Tex.jpg");
  CHECK(gltf.sideFiles[0].uri == "textures/Spider%20Tex.jpg");
  CHECK(gltf.sideFiles[0].bytes == kJpeg);
  CHECK(gltf.sideFiles[1].path == "b.png");
  CHECK(gltf.warnings.empty());

  // A data: URI image stays inside the output, whichever the format.
  builder.document["images"][1] = {{"uri", "data:image/png;base64,iVBORw0KGgoAAAANSUhEUg=="}};
  Asset inlined = readGltf(builder, {{"textures/Spider Tex.jpg", kJpeg}});
  CHECK(inlined.gltf->imageBytes[1] == kPng);
  CHECK(glbSource(written(inlined, lodkit::OutputFormat::Glb, "out.glb").bytes).imageBytes[1] == kPng);
  WrittenAsset inlineGltf = written(inlined, lodkit::OutputFormat::Gltf, "out.gltf");
  CHECK(inlineGltf.sideFiles.size() == 1);
  CHECK(gltfDocument(inlineGltf.bytes)["images"][1]["mimeType"] == "image/png");
  CHECK(gltfDocument(inlineGltf.bytes)["images"][1].contains("bufferView"));

  // The one-file form (WebAssembly, writeAsset) embeds them in the .gltf's own buffer, as before.
  Bytes single;
  REQUIRE(
      lodkit::writeAsset(asset, {}, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Gltf, &single).ok());
  CHECK(gltfDocument(single)["images"][0].contains("bufferView"));
  CHECK(!gltfDocument(single)["images"][0].contains("uri"));
}

TEST_CASE("TGA and BMP images become PNG, recognised by their bytes and not their names") {
  // Image 1 is a TGA named .png-less "paint.tga", image 2 a BMP called "wall.dat", image 0 a real
  // "paint.png" that the converted TGA must not overwrite.
  GltfBuilder builder =
      texturedQuad(json::array({{{"uri", "paint.png"}},
                                {{"uri", "maps\\paint.tga"}},
                                {{"uri", "wall.dat"}, {"mimeType", "image/png"}}}),
                   json::array({{{"source", 0}}, {{"source", 1}}, {{"source", 2}}}), baseColour(1));
  builder.document["images"][0]["uri"] = "maps/paint.png";
  Asset asset =
      readGltf(builder, {{"maps/paint.png", kPng}, {"maps/paint.tga", tga2x1()}, {"wall.dat", bmp2x1()}});
  CHECK(asset.gltf->imageMimeTypes == std::vector<std::string>{"image/png", "", ""});

  WrittenAsset glb = written(asset, lodkit::OutputFormat::Glb, "out.glb");
  lodkit::GltfSource inside = glbSource(glb.bytes);
  for (size_t i : {1, 2}) {
    CAPTURE(i);
    CHECK(inside.document["images"][i]["mimeType"] == "image/png");
    CHECK(isPng(inside.imageBytes[i]));
    int width = 0, height = 0;
    CHECK(pixelsOf(inside.imageBytes[i], &width, &height) == kPixels);
    CHECK(width == 2);
    CHECK(height == 1);
  }
  CHECK(glb.sideFiles.empty());
  CHECK(glb.warnings ==
        std::vector<std::string>{
            "scene.gltf: /images/1 ('maps/paint.tga'): TGA image converted to PNG (glTF allows PNG "
            "and JPEG); embedded",
            "scene.gltf: /images/2 ('wall.dat'): BMP image converted to PNG (glTF allows PNG and "
            "JPEG); embedded"});

  WrittenAsset gltf = written(asset, lodkit::OutputFormat::Gltf, "out.gltf");
  const json document = gltfDocument(gltf.bytes);
  CHECK(document["images"][0]["uri"] == "maps/paint.png");
  CHECK(document["images"][1]["uri"] == "maps/paint_1.png");  // maps/paint.png is image 0's
  CHECK(document["images"][2]["uri"] == "wall.png");
  REQUIRE(gltf.sideFiles.size() == 3);
  CHECK(gltf.sideFiles[1].path == "maps/paint_1.png");
  CHECK(isPng(gltf.sideFiles[1].bytes));
  CHECK(gltf.sideFiles[2].path == "wall.png");
  CHECK(gltf.warnings[0] ==
        "scene.gltf: /images/1 ('maps/paint.tga'): TGA image converted to PNG (glTF allows PNG and JPEG); "
        "written as "
        "the side file 'maps/paint_1.png'");
  // The same input converts to the same bytes (outputs are deterministic).
  CHECK(written(asset, lodkit::OutputFormat::Glb, "out.glb").bytes == glb.bytes);
}

TEST_CASE("GIF and PSD become PNG too, and so does a TGA the input embedded in its .glb") {
  // The classic 1×1 GIF: a two-colour palette (red, black), pixel 0 = red.
  const Bytes gif = {'G', 'I', 'F', '8', '9',  'a',  1, 0, 1, 0,    0x80, 0, 0,    0xFF, 0,
                     0,   0,   0,   0,   0x21, 0xF9, 4, 0, 0, 0,    0,    0, 0x2C, 0,    0,
                     0,   0,   1,   0,   1,    0,    0, 2, 2, 0x44, 1,    0, 0x3B};
  // A raw (uncompressed) 8-bit RGB PSD of 2×1 kPixels: header, three empty sections, planar channels.
  Bytes psd = {'8', 'B', 'P', 'S', 0, 1, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 1, 0, 0, 0, 2, 0, 8, 0, 3};
  psd.insert(psd.end(), {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  for (size_t channel = 0; channel < 3; ++channel)
    psd.insert(psd.end(), {kPixels[channel], kPixels[3 + channel]});
  GltfBuilder builder =
      texturedQuad(json::array({{{"uri", "a.gif"}}, {{"uri", "b.psd"}}}),
                   json::array({{{"source", 0}}, {{"source", 1}}, {{"source", 2}}}), baseColour(2));
  const Bytes tga = tga2x1();
  builder.document["images"].push_back(
      {{"bufferView", builder.addView(tga.data(), tga.size())}, {"mimeType", "image/png"}});
  Asset asset = readGltf(builder, {{"a.gif", gif}, {"b.psd", psd}});
  WrittenAsset glb = written(asset, lodkit::OutputFormat::Glb, "out.glb");
  lodkit::GltfSource inside = glbSource(glb.bytes);
  const std::vector<Bytes> expected = {{255, 0, 0}, kPixels, kPixels};
  for (size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(inside.document["images"][i] ==
          json{{"bufferView", inside.document["images"][i]["bufferView"]}, {"mimeType", "image/png"}});
    int width = 0, height = 0;
    CHECK(pixelsOf(inside.imageBytes[i], &width, &height) == expected[i]);
  }
  CHECK(
      glb.warnings ==
      std::vector<std::string>{
          "scene.gltf: /images/0 ('a.gif'): GIF image converted to PNG (glTF allows PNG and JPEG); embedded",
          "scene.gltf: /images/1 ('b.psd'): PSD image converted to PNG (glTF allows PNG and JPEG); embedded",
          "scene.gltf: /images/2: TGA image converted to PNG (glTF allows PNG and JPEG); embedded"});
  // A .gltf keeps the embedded one embedded (as PNG) and copies the others, converted, beside itself.
  WrittenAsset gltf = written(asset, lodkit::OutputFormat::Gltf, "out.gltf");
  const json images = gltfDocument(gltf.bytes)["images"];
  CHECK(images[0] == json{{"uri", "a.png"}, {"mimeType", "image/png"}});
  CHECK(images[1] == json{{"uri", "b.png"}, {"mimeType", "image/png"}});
  CHECK(images[2]["mimeType"] == "image/png");
  CHECK(images[2].contains("bufferView"));
  CHECK(gltf.sideFiles.size() == 2);
}

TEST_CASE("an image nothing here decodes is a side file, never embedded; a one-file output leaves it out") {
  GltfBuilder builder =
      texturedQuad(json::array({{{"uri", "tex.dds"}}}), json::array({{{"source", 0}}}), baseColour(0));
  int view = builder.addView(kDds.data(), kDds.size());
  builder.document["images"].push_back({{"bufferView", view}, {"mimeType", "image/vnd-ms.dds"}});
  builder.document["textures"].push_back({{"source", 1}});
  Asset asset = readGltf(builder, {{"tex.dds", kDds}});

  WrittenAsset glb = written(asset, lodkit::OutputFormat::Glb, "ship.lods.glb");
  const json images = glbSource(glb.bytes).document["images"];
  CHECK(images[0] == json{{"uri", "tex.dds"}});
  CHECK(images[1] == json{{"uri", "ship.lods_image1.dds"}});
  REQUIRE(glb.sideFiles.size() == 2);
  CHECK(glb.sideFiles[0].path == "tex.dds");
  CHECK(glb.sideFiles[0].bytes == kDds);
  CHECK(glb.sideFiles[1].path == "ship.lods_image1.dds");
  REQUIRE(glb.warnings.size() == 2);
  CHECK(glb.warnings[0] ==
        "scene.gltf: /images/0 ('tex.dds'): DDS image, which glTF does not allow and stb cannot read it "
        "(unknown "
        "image type): not embedded; written as the side file 'tex.dds'");

  Bytes single;
  REQUIRE(lodkit::writeAsset(asset, {}, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &single).ok());
  const json alone = glbSource(single).document;
  CHECK(!alone.contains("images"));
  CHECK(!alone.contains("textures"));
  CHECK(alone["materials"][0] == json{{"pbrMetallicRoughness", json::object()}});
}

TEST_CASE("a missing image is left out with the textures and material slots using it; the rest renumbered") {
  json material = baseColour(0);
  material["normalTexture"] = {{"index", 1}, {"scale", 0.5}};
  material["emissiveTexture"] = {{"index", 2}};
  material["extensions"] = {
      {"KHR_materials_clearcoat",
       {{"clearcoatTexture", {{"index", 2}}}, {"clearcoatNormalTexture", {{"index", 1}}}}}};
  GltfBuilder builder = texturedQuad(
      json::array({{{"uri", "missing.png"}}, {{"uri", "normal.png"}}}),
      json::array({{{"source", 0}}, {{"source", 1}, {"sampler", 0}}, {{"source", 0}}}), material);
  builder.document["samplers"] = json::array({json::object()});
  Asset asset = readGltf(builder, {{"normal.png", kPng}});
  REQUIRE(asset.warnings.size() == 1);
  CHECK(asset.warnings[0] ==
        "scene.gltf: /images/0/uri: side file 'missing.png' was not provided (image 0 is left out of the "
        "output, "
        "with the textures that use it)");
  for (lodkit::OutputFormat format : {lodkit::OutputFormat::Glb, lodkit::OutputFormat::Gltf}) {
    WrittenAsset out = written(asset, format, "out");
    const json document =
        format == lodkit::OutputFormat::Glb ? glbSource(out.bytes).document : gltfDocument(out.bytes);
    REQUIRE(document["images"].size() == 1);
    CHECK(document["textures"] == json::array({{{"source", 0}, {"sampler", 0}}}));
    CHECK(document["materials"][0] ==
          json{{"pbrMetallicRoughness", json::object()},
               {"normalTexture", {{"index", 0}, {"scale", 0.5}}},
               {"extensions", {{"KHR_materials_clearcoat", {{"clearcoatNormalTexture", {{"index", 0}}}}}}}});
  }
}

TEST_CASE("WebP and KTX2 images used through their extensions are kept as they are") {
  const Bytes webp = {'R', 'I', 'F', 'F', 4, 0, 0, 0, 'W', 'E', 'B', 'P', 'V', 'P', '8', ' '};
  const Bytes ktx2 = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 0};
  GltfBuilder builder =
      texturedQuad(json::array({{{"uri", "a.webp"}}, {{"uri", "b.ktx2"}}}),
                   json::array({{{"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}},
                                {{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}}}),
                   baseColour(0));
  builder.document["extensionsUsed"] = {"EXT_texture_webp", "KHR_texture_basisu"};
  Asset asset = readGltf(builder, {{"a.webp", webp}, {"b.ktx2", ktx2}});
  WrittenAsset glb = written(asset, lodkit::OutputFormat::Glb, "out.glb");
  lodkit::GltfSource inside = glbSource(glb.bytes);
  CHECK(inside.document["images"][0]["mimeType"] == "image/webp");
  CHECK(inside.document["images"][1]["mimeType"] == "image/ktx2");
  CHECK(inside.imageBytes[0] == webp);
  CHECK(inside.imageBytes[1] == ktx2);
  CHECK(inside.document["textures"] == builder.document["textures"]);
  CHECK(glb.warnings.empty());
  WrittenAsset gltf = written(asset, lodkit::OutputFormat::Gltf, "out.gltf");
  CHECK(gltfDocument(gltf.bytes)["images"][0] == json{{"uri", "a.webp"}, {"mimeType", "image/webp"}});
  CHECK(gltf.sideFiles[1].bytes == ktx2);
}

TEST_CASE(
    "morph-weight channels of a host node are repeated onto each of its LOD nodes, sharing the sampler") {
  // A 9×9 vertex grid with one morph target (a lift growing with x), its weight animated 0 → 1, and a
  // translation channel on the same node (which the LOD nodes do not need: they are not in the scene,
  // an engine places them at the host).
  GltfBuilder builder;
  const int n = 9;
  std::vector<float> positions, lift;
  std::vector<uint16_t> indices;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      positions.insert(positions.end(),
                       {float(i) / (n - 1), float(j) / (n - 1), 0.01f * float((i * 7 + j * 3) % 5)});
      lift.insert(lift.end(), {0, 0, float(i) / (n - 1)});
    }
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const uint16_t a = uint16_t(i * n + j), b = uint16_t(a + n);
      indices.insert(indices.end(), {a, b, uint16_t(b + 1), a, uint16_t(b + 1), uint16_t(a + 1)});
    }
  const int position = builder.addPositions(positions);
  const int target = builder.addAccessor(lift, 5126, "VEC3", 3);
  const int index = builder.addAccessor(indices, 5123, "SCALAR", 1);
  builder.addMeshNode(json::array({{{"attributes", {{"POSITION", position}}},
                                    {"indices", index},
                                    {"targets", {{{"POSITION", target}}}}}}));
  builder.document["meshes"][0]["weights"] = {0.0};
  const int times = builder.addAccessor(std::vector<float>{0, 1}, 5126, "SCALAR", 1);
  builder.document["accessors"][size_t(times)]["min"] = {0.0};
  builder.document["accessors"][size_t(times)]["max"] = {1.0};
  const int weights = builder.addAccessor(std::vector<float>{0, 1}, 5126, "SCALAR", 1);
  const int moves = builder.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, 5126, "VEC3", 3);
  builder.document["animations"] = json::array(
      {{{"samplers", {{{"input", times}, {"output", weights}}, {{"input", times}, {"output", moves}}}},
        {"channels",
         {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}},
          {{"sampler", 1}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}});
  Asset asset;
  REQUIRE(lodkit::readAsset("morph.glb", builder.glb(), nullptr, &asset).ok());
  lodkit::LodOptions options;
  options.ratios = {1.0, 0.5, 0.25};
  std::vector<lodkit::MeshLods> lods;
  REQUIRE(lodkit::buildLods(asset, options, &lods).ok());
  for (lodkit::LodLayout layout : {lodkit::LodLayout::MsftLod, lodkit::LodLayout::Nodes}) {
    WrittenAsset out;
    REQUIRE(
        lodkit::writeAssetFiles(asset, lods, layout, lodkit::OutputFormat::Glb, "morph.lods.glb", &out).ok());
    const json document = glbSource(out.bytes).document;
    REQUIRE(document["nodes"].size() == 3);
    CHECK(document["animations"][0]["channels"] ==
          json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}},
                       {{"sampler", 1}, {"target", {{"node", 0}, {"path", "translation"}}}},
                       {{"sampler", 0}, {"target", {{"node", 1}, {"path", "weights"}}}},
                       {{"sampler", 0}, {"target", {{"node", 2}, {"path", "weights"}}}}}));
    // The chain keeps the morph target on every level, so the repeated channels drive something.
    for (size_t node = 1; node < 3; ++node) {
      const json& mesh = document["meshes"][document["nodes"][node]["mesh"].get<size_t>()];
      CHECK(mesh["primitives"][0]["targets"].size() == 1);
      CHECK(mesh["weights"] == json::array({0.0}));
    }
    CHECK(out.warnings.empty());
  }
  // A channel whose path is not a string is copied as it was, never repeated (and never a crash).
  builder.document["animations"][0]["channels"].push_back(
      {{"sampler", 0}, {"target", {{"node", 0}, {"path", 5}}}});
  REQUIRE(lodkit::readAsset("morph.glb", builder.glb(), nullptr, &asset).ok());
  REQUIRE(lodkit::buildLods(asset, options, &lods).ok());
  WrittenAsset odd;
  REQUIRE(lodkit::writeAssetFiles(asset, lods, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb,
                                  "odd.glb", &odd)
              .ok());
  CHECK(glbSource(odd.bytes).document["animations"][0]["channels"].size() == 5);
}
