// LOD chains: seams and creases stay closed, skins and morph targets stay valid, layouts, determinism.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core_convert.h"
#include "gltf_builder.h"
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

using Position = std::tuple<float, float, float>;

// Edges used by exactly one face once every primitive's vertices are welded by exact position: the
// cracks a simplifier would open along seams, creases and material borders (plus real open borders).
size_t weldedBoundaryEdges(const lodkit::Mesh& mesh) {
  std::map<Position, uint32_t> ids;
  std::map<std::pair<uint32_t, uint32_t>, int> edgeUse;
  for (const lodkit::Primitive& primitive : mesh.primitives) {
    if (primitive.kind != lodkit::PrimitiveKind::Triangles) continue;
    std::vector<uint32_t> welded(primitive.vertexCount());
    for (size_t v = 0; v < welded.size(); ++v) {
      Position p{primitive.positions[3 * v], primitive.positions[3 * v + 1], primitive.positions[3 * v + 2]};
      welded[v] = ids.emplace(p, uint32_t(ids.size())).first->second;
    }
    for (size_t t = 0; t < primitive.triangleCount(); ++t) {
      for (int c = 0; c < 3; ++c) {
        uint32_t a = welded[primitive.indices[3 * t + c]], b = welded[primitive.indices[3 * t + (c + 1) % 3]];
        edgeUse[{std::min(a, b), std::max(a, b)}] += 1;
      }
    }
  }
  size_t boundary = 0;
  for (const auto& entry : edgeUse) boundary += entry.second == 1;
  return boundary;
}

// A 9×9-vertex grid in [0, 1]² skinned to three joints and with one morph target:
//   joints {0, 1} on the left half (x < 0.5), {1, 2} on the right — so the joint set changes across
//   the middle column, which is duplicated (a skin discontinuity); weights vary smoothly with x;
//   the target lifts each vertex by (0, 0, x) and tilts its normal delta by (x, 0, 0).
std::vector<uint8_t> skinnedMorphedGrid() {
  lodkit::test::GltfBuilder builder;
  const int n = 9;
  std::vector<float> positions, normals, weights, deltas, normalDeltas;
  std::vector<uint16_t> joints, indices;
  auto addVertex = [&](int i, int j, bool right) {
    float x = float(i) / (n - 1), y = float(j) / (n - 1);
    positions.insert(positions.end(), {x, y, 0.0f});
    normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
    float w = right ? (x - 0.5f) * 2.0f : x * 2.0f;
    weights.insert(weights.end(), {1.0f - w, w, 0.0f, 0.0f});
    if (right)
      joints.insert(joints.end(), {1, 2, 0, 0});
    else
      joints.insert(joints.end(), {0, 1, 0, 0});
    deltas.insert(deltas.end(), {0.0f, 0.0f, x});
    normalDeltas.insert(normalDeltas.end(), {x * 0.1f, 0.0f, 0.0f});
  };
  // Left half columns 0..4, right half columns 4..8 (column 4 twice: once per joint set).
  for (int half = 0; half < 2; ++half) {
    int base = int(positions.size() / 3);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < n; ++j) addVertex(half * 4 + i, j, half == 1);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j + 1 < n; ++j) {
        uint16_t a = uint16_t(base + i * n + j), b = uint16_t(a + n), c = uint16_t(b + 1),
                 d = uint16_t(a + 1);
        indices.insert(indices.end(), {a, b, c, a, c, d});
      }
    }
  }
  int position = builder.addPositions(positions);
  int normal = builder.addAccessor(normals, 5126, "VEC3", 3);
  int weight = builder.addAccessor(weights, 5126, "VEC4", 4);
  int joint = builder.addAccessor(joints, 5123, "VEC4", 4);
  int delta = builder.addPositions(deltas);
  int normalDelta = builder.addAccessor(normalDeltas, 5126, "VEC3", 3);
  int index = builder.addAccessor(indices, 5123, "SCALAR", 1);
  std::vector<float> inverseBind;
  for (int k = 0; k < 3; ++k)
    inverseBind.insert(inverseBind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -0.5f * k, 0, 0, 1});
  int bind = builder.addAccessor(inverseBind, 5126, "MAT4", 16);
  std::vector<float> times = {0.0f, 1.0f}, angles = {0.0f, 0.5f};
  int input = builder.addAccessor(times, 5126, "SCALAR", 1);
  builder.document["accessors"][size_t(input)]["min"] = {0.0};
  builder.document["accessors"][size_t(input)]["max"] = {1.0};
  int output = builder.addAccessor(angles, 5126, "SCALAR", 1);
  builder.document["meshes"].push_back(
      {{"name", "skinned"},
       {"weights", {0.0}},
       {"primitives",
        json::array(
            {{{"attributes",
               {{"POSITION", position}, {"NORMAL", normal}, {"WEIGHTS_0", weight}, {"JOINTS_0", joint}}},
              {"indices", index},
              {"targets", json::array({{{"POSITION", delta}, {"NORMAL", normalDelta}}})}}})}});
  builder.document["nodes"] = json::array({{{"name", "body"}, {"mesh", 0}, {"skin", 0}},
                                           {{"name", "root"}, {"children", {2, 3}}},
                                           {{"name", "joint1"}, {"translation", {0.5, 0, 0}}},
                                           {{"name", "joint2"}, {"translation", {1.0, 0, 0}}}});
  builder.document["skins"] = json::array({{{"joints", {1, 2, 3}}, {"inverseBindMatrices", bind}}});
  builder.document["animations"] = json::array(
      {{{"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})},
        {"samplers", json::array({{{"input", input}, {"output", output}}})}}});
  builder.document["scenes"] = json::array({{{"nodes", {0, 1}}}});
  builder.document["scene"] = 0;
  return builder.glb();
}

}  // namespace

TEST_CASE("seams, creases and material borders stay closed at every level (shared meshes)") {
  // BoxTextured: normal creases and UV seams at every corner (3 wedges per vertex); pirate: UV seams,
  // smooth/crease normals and 7 materials; the CAD engine: crease normals and several primitives per
  // mesh (its first four meshes, to keep the test short); fandisk: a closed mesh without attributes.
  for (const char* file : {"gltf/BoxTextured.glb", "meshes/pirate.obj", "gltf/pirate-meshopt-compressed.glb",
                           "gltf/2CylinderEngine.glb", "meshes/fandisk.off"}) {
    std::string path = lodkit::test::sharedData(file);
    if (path.empty()) continue;
    CAPTURE(path);
    Asset asset;
    REQUIRE(lodkit::readAssetFile(path, &asset).ok());
    if (asset.meshes.size() > 4) asset.meshes.resize(4);
    std::vector<MeshLods> lods;
    Status status = lodkit::buildLods(asset, LodOptions(), &lods);
    REQUIRE_MESSAGE(status.ok(), status.message);
    REQUIRE(lods.size() == asset.meshes.size());
    size_t closedMeshes = 0;
    for (const MeshLods& chain : lods) {
      size_t before = weldedBoundaryEdges(asset.meshes[size_t(chain.mesh)]);
      closedMeshes += before == 0;
      for (size_t level = 0; level < chain.levels.size(); ++level) {
        CAPTURE(chain.mesh);
        CAPTURE(level);
        // Simplifying may shorten a real open border, never lengthen it or open a new one.
        CHECK(weldedBoundaryEdges(chain.levels[level]) <= before);
        if (level > 0) CHECK(chain.reports[level].triangles <= chain.reports[level - 1].triangles);
      }
    }
    MESSAGE(std::string(file) << ": " << closedMeshes << " of " << lods.size()
                              << " meshes closed; no level opened a new border");
  }
}

TEST_CASE("skinned and morphed meshes keep valid skins (weights sum to 1, input joint sets) and targets") {
  Asset asset;
  REQUIRE(lodkit::readAsset("skinned.glb", skinnedMorphedGrid(), nullptr, &asset).ok());
  REQUIRE(asset.warnings.empty());
  // The (joints, weights) pairs the input has: every output vertex must carry one of them.
  std::set<std::vector<float>> inputSkins;
  const lodkit::Primitive& source = asset.meshes[0].primitives[0];
  for (size_t v = 0; v < source.vertexCount(); ++v) {
    std::vector<float> skin(source.joints[0].values.begin() + 4 * v,
                            source.joints[0].values.begin() + 4 * v + 4);
    const float* w = &source.findStream("WEIGHTS_0")->values[4 * v];
    skin.insert(skin.end(), w, w + 4);
    inputSkins.insert(skin);
  }
  LodOptions options;
  options.ratios = {1.0, 0.5, 0.25, 0.1};
  SUBCASE("attributes as the collapses placed them") {}
  SUBCASE("attributes refitted: skins are not, they follow their sources") { options.attributeFit = true; }
  std::vector<MeshLods> lods;
  REQUIRE(lodkit::buildLods(asset, options, &lods).ok());
  for (size_t level = 1; level < lods[0].reports.size(); ++level)
    CHECK(lods[0].reports[level].attributesFitted == options.attributeFit);
  std::vector<uint8_t> glb;
  REQUIRE(lodkit::writeAsset(asset, lods, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &glb).ok());
  Asset written;
  REQUIRE(lodkit::readAsset("written.glb", glb, nullptr, &written).ok());
  CHECK(written.warnings.empty());
  REQUIRE(written.meshes.size() == options.ratios.size());
  for (size_t m = 0; m < written.meshes.size(); ++m) {
    CAPTURE(m);
    const lodkit::Primitive& primitive = written.meshes[m].primitives[0];
    CHECK(primitive.triangleCount() <= size_t(std::ceil(options.ratios[m] * 128.0)) + 2);
    const lodkit::VertexStream* weights = primitive.findStream("WEIGHTS_0");
    REQUIRE(weights);
    REQUIRE(primitive.joints.size() == 1);
    REQUIRE(primitive.targets.size() == 1);
    const lodkit::VertexStream* lift = nullptr;
    for (const lodkit::VertexStream& delta : primitive.targets[0].deltas)
      if (delta.semantic == "POSITION") lift = &delta;
    REQUIRE(lift);
    REQUIRE(lift->values.size() == primitive.positions.size());
    for (size_t v = 0; v < primitive.vertexCount(); ++v) {
      const float* w = &weights->values[4 * v];
      CHECK(std::fabs(double(w[0]) + w[1] + w[2] + w[3] - 1.0) < 1e-6);
      std::vector<float> skin(primitive.joints[0].values.begin() + 4 * v,
                              primitive.joints[0].values.begin() + 4 * v + 4);
      skin.insert(skin.end(), w, w + 4);
      CHECK(inputSkins.count(skin) == 1);
      // The target's lift is linear in x on the input, and the simplified deltas follow it.
      CHECK(std::fabs(lift->values[3 * v + 2] - primitive.positions[3 * v]) < 0.05);
    }
  }
  // The written document keeps the skin, the animation (its accessors copied) and the mesh weights.
  const json document =
      json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + (glb[12] | glb[13] << 8 | glb[14] << 16)),
                  nullptr, false);
  REQUIRE(document.is_object());
  CHECK(document["skins"][0]["joints"] == json({1, 2, 3}));
  CHECK(document["animations"][0]["channels"][0]["target"]["path"] == "weights");
  CHECK(document["meshes"][0]["weights"] == json({0.0}));
  CHECK(document["nodes"][0]["extensions"]["MSFT_lod"]["ids"].size() == 3);
  CHECK(document["nodes"][4]["skin"] == 0);
}

TEST_CASE("the attribute fit changes attributes only, keeps seams closed and is the same on any threads") {
  std::string path = lodkit::test::sharedData("meshes/pirate.obj");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  LodOptions options;
  options.ratios = {1.0, 0.25, 0.05};
  std::vector<MeshLods> placed, fitted, fittedOneThread;
  REQUIRE(lodkit::buildLods(asset, options, &placed).ok());
  options.attributeFit = true;
  REQUIRE(lodkit::buildLods(asset, options, &fitted).ok());
  options.threads = 1;
  REQUIRE(lodkit::buildLods(asset, options, &fittedOneThread).ok());
  CHECK_FALSE(fitted[0].reports[0].attributesFitted);
  for (size_t level = 0; level < options.ratios.size(); ++level) {
    CAPTURE(level);
    const lodkit::Primitive& a = placed[0].levels[level].primitives[0];
    const lodkit::Primitive& b = fitted[0].levels[level].primitives[0];
    CHECK(a.indices == b.indices);
    CHECK(a.positions == b.positions);
    CHECK(weldedBoundaryEdges(placed[0].levels[level]) == weldedBoundaryEdges(fitted[0].levels[level]));
    CHECK(placed[0].reports[level].rmsError == fitted[0].reports[level].rmsError);
    const bool refitted = level > 0;
    CHECK(fitted[0].reports[level].attributesFitted == refitted);
    CHECK((a.findStream("NORMAL")->values != b.findStream("NORMAL")->values) == refitted);
    CHECK((a.findStream("TEXCOORD_0")->values != b.findStream("TEXCOORD_0")->values) == refitted);
    CHECK(b.streams.size() == a.streams.size());
    CHECK(fittedOneThread[0].levels[level].primitives[0].findStream("NORMAL")->values ==
          b.findStream("NORMAL")->values);
  }
}

TEST_CASE("MSFT_screencoverage decreases along the chain and follows the documented formula") {
  std::string path = lodkit::test::sharedData("meshes/cow.off");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  LodOptions options;
  std::vector<MeshLods> lods;
  REQUIRE(lodkit::buildLods(asset, options, &lods).ok());
  const MeshLods& chain = lods[0];
  double worst = 0.0;
  for (size_t level = 0; level + 1 < chain.reports.size(); ++level) {
    worst = std::max(worst, chain.reports[level + 1].maxError);
    double expected = std::min(
        1.0, 2.0 * chain.boundingRadius * options.pixelTolerance / (worst * options.screenHeightPixels));
    CHECK(chain.reports[level].screenCoverage == doctest::Approx(expected));
    CHECK(chain.reports[level].screenCoverage >= chain.reports[level + 1].screenCoverage);
    CHECK(chain.reports[level + 1].maxError > 0.0);
  }
  CHECK(chain.reports.back().screenCoverage == 0.0);
}

TEST_CASE("the shared-vertices layout writes index-only levels over level 0's vertices") {
  std::string path = lodkit::test::sharedData("meshes/pirate.obj");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  LodOptions options;
  options.layout = lodkit::LodLayout::SharedVertices;
  std::vector<MeshLods> lods;
  CHECK(lodkit::buildLods(asset, options, &lods).message ==
        "the shared-vertices layout needs endpoint placement");
  options.simplify.placement = lodkit::Placement::Endpoints;
  Status status = lodkit::buildLods(asset, options, &lods);
  REQUIRE_MESSAGE(status.ok(), status.message);
  const MeshLods& chain = lods[0];
  for (size_t level = 1; level < chain.levels.size(); ++level) {
    for (size_t p = 0; p < chain.levels[level].primitives.size(); ++p) {
      const lodkit::Primitive& primitive = chain.levels[level].primitives[p];
      CHECK(primitive.positions == chain.levels[0].primitives[p].positions);
      for (uint32_t index : primitive.indices) CHECK(index < primitive.vertexCount());
    }
    CHECK(chain.reports[level].triangles < chain.reports[level - 1].triangles);
  }
  std::vector<uint8_t> glb;
  REQUIRE(lodkit::writeAsset(asset, lods, lodkit::LodLayout::SharedVertices, lodkit::OutputFormat::Glb, &glb)
              .ok());
  const json document =
      json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + (glb[12] | glb[13] << 8 | glb[14] << 16)),
                  nullptr, false);
  REQUIRE(document["meshes"].size() == chain.levels.size());
  for (size_t level = 1; level < chain.levels.size(); ++level) {
    CHECK(document["meshes"][level]["primitives"][0]["attributes"] ==
          document["meshes"][0]["primitives"][0]["attributes"]);
    CHECK(document["meshes"][level]["primitives"][0]["indices"] !=
          document["meshes"][0]["primitives"][0]["indices"]);
  }
}

TEST_CASE("--errors levels: larger bounds never keep more triangles; output is deterministic") {
  std::string path = lodkit::test::sharedData("meshes/cow.off");
  if (path.empty()) return;
  Asset asset;
  REQUIRE(lodkit::readAssetFile(path, &asset).ok());
  LodOptions options;
  options.errors = {0.001, 0.01, 0.05};
  std::vector<MeshLods> first, second;
  REQUIRE(lodkit::buildLods(asset, options, &first).ok());
  REQUIRE(lodkit::buildLods(asset, options, &second).ok());
  REQUIRE(first[0].reports.size() == 4);
  for (size_t level = 1; level < 4; ++level) {
    CHECK(first[0].reports[level].triangles <= first[0].reports[level - 1].triangles);
    CHECK(first[0].reports[level].simplifierError <= options.errors[level - 1] + 1e-12);
  }
  std::vector<uint8_t> a, b;
  REQUIRE(lodkit::writeAsset(asset, first, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &a).ok());
  REQUIRE(lodkit::writeAsset(asset, second, lodkit::LodLayout::MsftLod, lodkit::OutputFormat::Glb, &b).ok());
  CHECK(a == b);
}

TEST_CASE("packing for the core and unpacking is exact: union schema, per-primitive streams, neutral fill") {
  // Two primitives of one mesh sharing the edge x = 1:   0---1---2 (y = 0), 3---4---5 (y = 1).
  // Left: COLOR_0 (RGB); right: TEXCOORD_0 and JOINTS_0/WEIGHTS_0.
  lodkit::Mesh mesh;
  lodkit::Primitive left, right;
  left.material = 0, right.material = 1;
  left.sourcePrimitive = 0, right.sourcePrimitive = 1;
  left.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  left.indices = {0, 1, 2, 0, 2, 3};
  left.streams.push_back({"COLOR_0", 3, {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}});
  right.positions = {1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0};
  right.indices = {0, 1, 2, 0, 2, 3};
  right.streams.push_back({"TEXCOORD_0", 2, {0, 0, 1, 0, 1, 1, 0, 1}});
  right.streams.push_back({"WEIGHTS_0", 4, {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0.25f, 0.75f, 0, 0, 1, 0, 0, 0}});
  right.joints.push_back({"JOINTS_0", {0, 1, 0, 0, 0, 1, 0, 0, 2, 3, 0, 0, 0, 1, 0, 0}});
  mesh.primitives = {left, right};
  lodkit::CoreLayout layout = lodkit::makeCoreLayout(mesh, lodkit::AttributeWeights());
  REQUIRE(layout.groups.size() == 4);
  CHECK(layout.schema.groups[0].kind == lodkit::AttributeKind::Color);
  CHECK(layout.schema.groups[1].kind == lodkit::AttributeKind::Texcoord);
  CHECK(layout.schema.groups[2].kind == lodkit::AttributeKind::Weight);
  CHECK(layout.schema.groups[3].kind == lodkit::AttributeKind::Generic);
  CHECK(layout.weights[3] == 0.0f);  // joints never enter the quadric
  lodkit::IndexedMesh packed;
  std::vector<lodkit::VertexOrigin> origins;
  lodkit::packMesh(mesh, layout, &packed, &origins);
  CHECK(packed.vertexCount() == 8);
  CHECK(packed.faceMaterials == std::vector<uint32_t>{0, 0, 1, 1});
  CHECK(packed.indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7});
  // Left vertex 0: its colour, neutral texcoord (0, 0), neutral weight (1, 0, 0, 0), joints 0.
  std::vector<float> first(packed.attributes.begin(), packed.attributes.begin() + 13);
  CHECK(first == std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0});
  // Right vertex 2 (packed 6): neutral colour white, its texcoord, weights and joints as floats.
  std::vector<float> sixth(packed.attributes.begin() + 6 * 13, packed.attributes.begin() + 7 * 13);
  CHECK(sixth == std::vector<float>{1, 1, 1, 1, 1, 0.25f, 0.75f, 0, 0, 2, 3, 0, 0});
  lodkit::Mesh back;
  lodkit::unpackMesh(mesh, origins, layout, packed, &back);
  REQUIRE(back.primitives.size() == 2);
  CHECK(back.primitives[0].positions == left.positions);
  CHECK(back.primitives[0].indices == left.indices);
  REQUIRE(back.primitives[0].streams.size() == 1);
  CHECK(back.primitives[0].streams[0].values == left.streams[0].values);
  CHECK(back.primitives[0].joints.empty());
  CHECK(back.primitives[1].findStream("TEXCOORD_0")->values == right.streams[0].values);
  CHECK(back.primitives[1].findStream("WEIGHTS_0")->values == right.streams[1].values);
  CHECK(back.primitives[1].joints[0].values == right.joints[0].values);
  CHECK(back.primitives[1].findStream("COLOR_0") == nullptr);
}
