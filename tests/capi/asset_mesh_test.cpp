// asset_mesh_test.cpp — the asset loader's morph targets (MORPH_* streams), a mesh's primitives as one
// description (lodkit_asset_mesh_desc) simplified jointly with the border between them closed, and the
// asset's chains written as glTF (lodkit_asset_write) (issue 18, item 4). The input is generated: a grid over
// [0, 1]² in two primitives split at x = 1/2,
//
//   primitive 0 (material 0):  x ≤ 1/2, NORMAL, TEXCOORD_0        +-----+-----+
//   primitive 1 (material 1):  x ≥ 1/2, NORMAL, COLOR_0 (vec4)    |  0  |  1  |
//   both: morph target 0 with POSITION delta (0, 0, x)            +-----+-----+
//
// with the column x = 1/2 in both primitives (the same positions, as exporters write a material border).
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gltf_builder.h"
#include "lodkit.h"

namespace {

constexpr int kCells = 8;  // per axis over the whole grid

struct Half {
  std::vector<float> positions, normals, extra, deltas;
  std::vector<uint32_t> indices;
};

// Columns firstColumn..lastColumn of the (kCells + 1)² grid lattice; `extraWidth` floats per vertex of
// TEXCOORD_0 (u, v) or COLOR_0 (r, g, b, a).
Half makeHalf(int firstColumn, int lastColumn, int extraWidth) {
  Half half;
  const int columns = lastColumn - firstColumn + 1;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = firstColumn; i <= lastColumn; ++i) {
      const float x = float(i) / kCells, y = float(j) / kCells;
      half.positions.insert(half.positions.end(), {x, y, 0.0f});
      half.normals.insert(half.normals.end(), {0.0f, 0.0f, 1.0f});
      for (int k = 0; k < extraWidth; ++k) half.extra.push_back(k == 0 ? x : 0.5f);
      half.deltas.insert(half.deltas.end(), {0.0f, 0.0f, x});
    }
  }
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i + 1 < columns; ++i) {
      const uint32_t a = uint32_t(j * columns + i), b = a + 1, c = a + uint32_t(columns) + 1,
                     d = a + uint32_t(columns);
      half.indices.insert(half.indices.end(), {a, b, c, a, c, d});
    }
  }
  return half;
}

std::string writeTwoPrimitiveAsset() {
  lodkit::test::GltfBuilder builder;
  nlohmann::json primitives = nlohmann::json::array();
  const Half halves[2] = {makeHalf(0, kCells / 2, 2), makeHalf(kCells / 2, kCells, 4)};
  for (int p = 0; p < 2; ++p) {
    const Half& half = halves[p];
    nlohmann::json attributes = {{"POSITION", builder.addPositions(half.positions)},
                                 {"NORMAL", builder.addAccessor(half.normals, 5126, "VEC3", 3)}};
    if (p == 0)
      attributes["TEXCOORD_0"] = builder.addAccessor(half.extra, 5126, "VEC2", 2);
    else
      attributes["COLOR_0"] = builder.addAccessor(half.extra, 5126, "VEC4", 4);
    const int delta = builder.addAccessor(half.deltas, 5126, "VEC3", 3);
    builder.document["accessors"][size_t(delta)]["min"] = {0.0, 0.0, 0.0};
    builder.document["accessors"][size_t(delta)]["max"] = {0.0, 0.0, 1.0};
    primitives.push_back({{"attributes", attributes},
                          {"indices", builder.addAccessor(half.indices, 5125, "SCALAR", 1)},
                          {"material", p},
                          {"targets", {{{"POSITION", delta}}}}});
  }
  builder.document["materials"] = {{{"name", "left"}}, {{"name", "right"}}};
  builder.addMeshNode(primitives);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("lodkit_asset_mesh_test_" + std::to_string(getpid()) + ".glb"))
                               .string();
  const std::vector<uint8_t> bytes = builder.glb();
  FILE* file = std::fopen(path.c_str(), "wb");
  REQUIRE(file != nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), file);
  std::fclose(file);
  return path;
}

const lodkit_vertex_stream* findStream(const lodkit_mesh_desc& desc, lodkit_semantic semantic, uint32_t set) {
  for (size_t s = 0; s < desc.stream_count; ++s) {
    if (desc.streams[s].semantic == semantic && desc.streams[s].set_index == set) return &desc.streams[s];
  }
  return nullptr;
}

float component(const lodkit_vertex_stream& stream, size_t vertex, uint32_t c) {
  return static_cast<const float*>(stream.data)[vertex * stream.stride / sizeof(float) + c];
}

struct Loaded {
  lodkit_context* context = nullptr;
  lodkit_asset* asset = nullptr;
  Loaded() {
    REQUIRE(lodkit_context_create(nullptr, &context) == LODKIT_OK);
    const std::string path = writeTwoPrimitiveAsset();
    REQUIRE(lodkit_asset_load(context, path.c_str(), &asset) == LODKIT_OK);
    std::filesystem::remove(path);
  }
  ~Loaded() {
    lodkit_asset_destroy(asset);
    lodkit_context_destroy(context);
  }
};

}  // namespace

TEST_CASE("the loader gives morph target deltas as MORPH_POSITION streams of their target") {
  Loaded loaded;
  lodkit_mesh_desc desc;
  REQUIRE(lodkit_asset_primitive(loaded.asset, 0, 1, &desc, nullptr) == LODKIT_OK);
  const lodkit_vertex_stream* deltas = findStream(desc, LODKIT_SEMANTIC_MORPH_POSITION, 0);
  const lodkit_vertex_stream* positions = findStream(desc, LODKIT_SEMANTIC_POSITION, 0);
  REQUIRE(deltas != nullptr);
  REQUIRE(positions != nullptr);
  CHECK(deltas->component_count == 3);
  for (size_t v = 0; v < desc.vertex_count; ++v)
    CHECK(component(*deltas, v, 2) == component(*positions, v, 0));
}

TEST_CASE("a mesh's primitives as one description: union of streams, neutral fill, one submesh each") {
  Loaded loaded;
  lodkit_mesh_desc left, right, whole;
  REQUIRE(lodkit_asset_primitive(loaded.asset, 0, 0, &left, nullptr) == LODKIT_OK);
  REQUIRE(lodkit_asset_primitive(loaded.asset, 0, 1, &right, nullptr) == LODKIT_OK);
  REQUIRE(lodkit_asset_mesh_desc(loaded.asset, 0, &whole) == LODKIT_OK);
  CHECK(whole.vertex_count == left.vertex_count + right.vertex_count);
  CHECK(whole.index_count == left.index_count + right.index_count);
  REQUIRE(whole.submesh_count == 2);
  CHECK(whole.submeshes[0].index_offset == 0);
  CHECK(whole.submeshes[0].index_count == left.index_count);
  CHECK(whole.submeshes[0].material_id == 0);
  CHECK(whole.submeshes[1].index_offset == left.index_count);
  CHECK(whole.submeshes[1].material_id == 1);
  const uint32_t* indices = static_cast<const uint32_t*>(whole.indices);
  CHECK(indices[left.index_count] == static_cast<const uint32_t*>(right.indices)[0] + left.vertex_count);
  REQUIRE(whole.stream_count == 5);  // POSITION, NORMAL, TEXCOORD_0, MORPH_POSITION 0, COLOR_0
  const lodkit_vertex_stream* uv = findStream(whole, LODKIT_SEMANTIC_TEXCOORD, 0);
  const lodkit_vertex_stream* color = findStream(whole, LODKIT_SEMANTIC_COLOR, 0);
  REQUIRE(uv != nullptr);
  REQUIRE(color != nullptr);
  CHECK(color->component_count == 4);
  const size_t firstRight = left.vertex_count;
  CHECK(component(*uv, firstRight + 3, 0) == 0.0f);  // primitive 1 had no UV: 0
  CHECK(component(*color, 0, 0) == 1.0f);            // primitive 0 had no colour: opaque white
  CHECK(component(*color, 0, 3) == 1.0f);
  CHECK(component(*color, firstRight + 1, 1) == 0.5f);  // its own colour where it had one
  lodkit_mesh_desc none;
  CHECK(lodkit_asset_mesh_desc(loaded.asset, 1, &none) == LODKIT_ERROR_INDEX_OUT_OF_RANGE);
  CHECK(std::string(lodkit_last_error(loaded.context)) ==
        "lodkit_asset_mesh_desc: mesh 1 but the asset has 1");
}

TEST_CASE("simplified jointly, the primitives keep their shared border closed and their morph deltas") {
  Loaded loaded;
  lodkit_mesh_desc whole;
  REQUIRE(lodkit_asset_mesh_desc(loaded.asset, 0, &whole) == LODKIT_OK);
  lodkit_chain* chain = nullptr;
  REQUIRE(lodkit_generate_chain(loaded.context, &whole, nullptr, &chain) == LODKIT_OK);
  REQUIRE(lodkit_chain_level_count(chain) == 5);
  for (uint32_t level = 1; level < lodkit_chain_level_count(chain); ++level) {
    lodkit_level_info info;
    info.struct_size = sizeof(info);
    REQUIRE(lodkit_chain_level_info(chain, level, &info) == LODKIT_OK);
    std::vector<float> positions(3 * info.vertex_count), deltas(3 * info.vertex_count);
    std::vector<uint32_t> indices(info.index_count);
    lodkit_output_stream position = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3,
                                     positions.data(),         12};
    lodkit_output_stream delta = {
        LODKIT_SEMANTIC_MORPH_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, deltas.data(), 12};
    REQUIRE(lodkit_chain_copy_stream(chain, level, &position) == LODKIT_OK);
    REQUIRE(lodkit_chain_copy_stream(chain, level, &delta) == LODKIT_OK);
    REQUIRE(lodkit_chain_copy_indices(chain, level, LODKIT_INDEX_UINT32, indices.data(), indices.size()) ==
            LODKIT_OK);
    // Edges by position: one used by a single triangle is a crack unless it lies on the grid's outline.
    std::map<std::pair<std::vector<float>, std::vector<float>>, int> uses;
    auto at = [&](uint32_t v) {
      return std::vector<float>(positions.data() + 3 * v, positions.data() + 3 * v + 3);
    };
    for (size_t f = 0; f < indices.size(); f += 3) {
      for (int k = 0; k < 3; ++k) {
        std::vector<float> a = at(indices[f + k]), b = at(indices[f + (k + 1) % 3]);
        if (b < a) std::swap(a, b);
        ++uses[{a, b}];
      }
    }
    for (const auto& [edge, count] : uses) {
      if (count != 1) continue;
      const auto& [a, b] = edge;
      const bool outline = (a[0] == b[0] && (a[0] == 0.0f || a[0] == 1.0f)) ||
                           (a[1] == b[1] && (a[1] == 0.0f || a[1] == 1.0f));
      CHECK_MESSAGE(outline, "level ", level, ": open edge (", a[0], ", ", a[1], ") - (", b[0], ", ", b[1],
                    ")");
    }
    // The delta (0, 0, x) is linear in the position, so every level's deltas are (0, 0, x) too.
    for (size_t v = 0; v < info.vertex_count; ++v)
      CHECK(deltas[3 * v + 2] == doctest::Approx(positions[3 * v]).epsilon(1e-4).scale(1.0));
  }
  lodkit_chain_destroy(chain);
}

TEST_CASE("lodkit_asset_write writes every mesh's chain, which loads back with its primitives and targets") {
  Loaded loaded;
  for (const char* extension : {".glb", ".gltf"}) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("lodkit_asset_write_" + std::to_string(getpid()) + extension))
                                 .string();
    REQUIRE(lodkit_asset_write(loaded.asset, nullptr, path.c_str()) == LODKIT_OK);
    CHECK(std::string(lodkit_last_error(loaded.context)).empty());
    lodkit_asset* written = nullptr;
    REQUIRE(lodkit_asset_load(loaded.context, path.c_str(), &written) == LODKIT_OK);
    std::filesystem::remove(path);
    // The original mesh, then one mesh per further level (MSFT_lod nodes), each with both primitives.
    REQUIRE(lodkit_asset_mesh_count(written) == 5);
    size_t previous = SIZE_MAX;
    for (uint32_t mesh = 0; mesh < 5; ++mesh) {
      lodkit_asset_mesh_info info;
      info.struct_size = sizeof(info);
      REQUIRE(lodkit_asset_mesh(written, mesh, &info) == LODKIT_OK);
      CHECK(info.primitive_count == 2);
      CHECK(info.triangle_count < previous);
      previous = info.triangle_count;
      lodkit_mesh_desc desc;
      REQUIRE(lodkit_asset_primitive(written, mesh, 1, &desc, nullptr) == LODKIT_OK);
      CHECK(findStream(desc, LODKIT_SEMANTIC_MORPH_POSITION, 0) != nullptr);
    }
    lodkit_asset_destroy(written);
  }
}

TEST_CASE("lodkit_asset_write refuses what it cannot do, naming it, and writes nothing") {
  Loaded loaded;
  CHECK(lodkit_asset_write(loaded.asset, nullptr, "levels.fbx") == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(lodkit_last_error(loaded.context)) ==
        "lodkit_asset_write: levels.fbx: the name must end in .glb, .gltf or .obj");
  lodkit_chain_options options;
  lodkit_chain_options_init(&options);
  const double triangles[] = {100};
  options.target_kind = LODKIT_TARGET_TRIANGLES;
  options.targets = triangles;
  options.target_count = 1;
  CHECK(lodkit_asset_write(loaded.asset, &options, "levels.glb") == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(lodkit_last_error(loaded.context)).find("TRIANGLES targets") != std::string::npos);
  CHECK(lodkit_asset_write(loaded.asset, nullptr, "/nonexistent-folder/levels.glb") == LODKIT_ERROR_IO);
  CHECK(std::string(lodkit_last_error(loaded.context)).find("/nonexistent-folder/levels.glb") !=
        std::string::npos);
  CHECK(!std::filesystem::exists("levels.glb"));
  CHECK(lodkit_asset_write(nullptr, nullptr, "levels.glb") == LODKIT_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("lodkit_write_warning lists what lodkit_asset_write did to images: a TGA converted to PNG") {
  // One quad whose material's texture is a 2 × 2 uncompressed true-colour TGA embedded in the .glb.
  lodkit::test::GltfBuilder builder;
  const Half quad = makeHalf(0, kCells, 2);
  std::vector<uint8_t> tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, 0};
  for (int pixel = 0; pixel < 4; ++pixel) tga.insert(tga.end(), {uint8_t(40 * pixel), 128, 255});
  builder.document["images"] = {
      {{"bufferView", builder.addView(tga.data(), tga.size())}, {"mimeType", "image/png"}}};
  builder.document["textures"] = {{{"source", 0}}};
  builder.document["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  builder.addMeshNode({{{"attributes",
                         {{"POSITION", builder.addPositions(quad.positions)},
                          {"TEXCOORD_0", builder.addAccessor(quad.extra, 5126, "VEC2", 2)}}},
                        {"indices", builder.addAccessor(quad.indices, 5125, "SCALAR", 1)},
                        {"material", 0}}});
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  const std::string input = (folder / ("lodkit_tga_" + std::to_string(getpid()) + ".glb")).string();
  const std::string output = (folder / ("lodkit_tga_out_" + std::to_string(getpid()) + ".glb")).string();
  const std::vector<uint8_t> bytes = builder.glb();
  FILE* file = std::fopen(input.c_str(), "wb");
  REQUIRE(file != nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), file);
  std::fclose(file);
  lodkit_context* context = nullptr;
  REQUIRE(lodkit_context_create(nullptr, &context) == LODKIT_OK);
  lodkit_asset* asset = nullptr;
  REQUIRE(lodkit_asset_load(context, input.c_str(), &asset) == LODKIT_OK);
  CHECK(lodkit_write_warning_count(context) == 0);
  REQUIRE(lodkit_asset_write(asset, nullptr, output.c_str()) == LODKIT_OK);
  REQUIRE(lodkit_write_warning_count(context) == 1);
  const std::string warning = lodkit_write_warning(context, 0);
  CHECK(warning.find("/images/0") != std::string::npos);
  CHECK(warning.find("PNG") != std::string::npos);
  CHECK(std::string(lodkit_write_warning(context, 1)).empty());
  // A later write without images to convert leaves none.
  CHECK(lodkit_asset_write(asset, nullptr, "levels.fbx") == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_write_warning_count(context) == 0);
  lodkit_asset_destroy(asset);
  lodkit_context_destroy(context);
  std::filesystem::remove(input);
  std::filesystem::remove(output);
}
