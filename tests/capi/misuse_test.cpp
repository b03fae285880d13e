// misuse_test.cpp — every misuse of the C ABI returns an error code and a message naming what and
// where; nothing crashes, nothing is written to the caller's output, no chain is left behind. Built in
// the project's build type (Release by default), so this holds without assertions too.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "lodkit.h"

namespace {

// Stores an int into an enum field the way a C caller can: C++ may not even form an enum value outside
// its enumerators' range (static_cast would be undefined), so the bytes are written directly.
template <typename Enum>
void storeRaw(Enum* field, int value) {
  static_assert(sizeof(Enum) == sizeof(int), "lodkit.h enums are int-sized");
  std::memcpy(field, &value, sizeof(value));
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInfinity = std::numeric_limits<float>::infinity();

// Two triangles forming the unit square:
//   3---2
//   | / |
//   0---1
struct Square {
  std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  lodkit_vertex_stream streams[2] = {
      {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, nullptr, 12, 0.0f, 0},
      {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 3, nullptr, 12, 0.0f, 0}};
  lodkit_mesh_desc mesh;

  Square() {
    lodkit_mesh_desc_init(&mesh);
    refresh();
  }
  // Points the description at the (possibly edited) arrays.
  void refresh() {
    streams[0].data = positions.data();
    streams[1].data = normals.data();
    mesh.vertex_count = positions.size() / 3;
    mesh.streams = streams;
    mesh.stream_count = 2;
    mesh.indices = indices.data();
    mesh.index_count = indices.size();
    mesh.index_type = LODKIT_INDEX_UINT32;
  }
};

class Context {
 public:
  Context() { REQUIRE(lodkit_context_create(nullptr, &context_) == LODKIT_OK); }
  ~Context() { lodkit_context_destroy(context_); }
  lodkit_context* get() const { return context_; }
  std::string message() const { return lodkit_last_error(context_); }

 private:
  lodkit_context* context_ = nullptr;
};

// Generates a chain that must fail with `expected`; returns the message, which must name something.
std::string generateFails(const lodkit_mesh_desc* mesh, const lodkit_chain_options* options,
                          lodkit_result expected) {
  Context context;
  lodkit_chain* chain = reinterpret_cast<lodkit_chain*>(&context);  // must come back NULL
  lodkit_result result = lodkit_generate_chain(context.get(), mesh, options, &chain);
  CHECK(result == expected);
  CHECK(chain == nullptr);
  std::string message = context.message();
  CHECK(!message.empty());
  return message;
}

}  // namespace

TEST_CASE("context: null arguments are errors, not crashes") {
  CHECK(lodkit_context_create(nullptr, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  lodkit_allocator halfAllocator = {nullptr, nullptr, nullptr};
  lodkit_context* context = reinterpret_cast<lodkit_context*>(&halfAllocator);
  CHECK(lodkit_context_create(&halfAllocator, &context) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(context == nullptr);
  lodkit_context_destroy(nullptr);
  lodkit_chain_destroy(nullptr);
  lodkit_asset_destroy(nullptr);
  CHECK(std::string(lodkit_last_error(nullptr)).find("NULL") != std::string::npos);
  Square square;
  lodkit_chain* chain = nullptr;
  CHECK(lodkit_generate_chain(nullptr, &square.mesh, nullptr, &chain) == LODKIT_ERROR_INVALID_ARGUMENT);
  Context valid;
  CHECK(lodkit_generate_chain(valid.get(), &square.mesh, nullptr, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(valid.message().find("out_chain") != std::string::npos);
  CHECK(lodkit_chain_level_count(nullptr) == 0);
  CHECK(lodkit_chain_level_info(nullptr, 0, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_asset_mesh_count(nullptr) == 0);
}

TEST_CASE("chain: null and empty mesh descriptions") {
  CHECK(generateFails(nullptr, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("mesh is NULL") !=
        std::string::npos);
  Square square;
  lodkit_mesh_desc unsized = square.mesh;
  unsized.struct_size = 0;
  CHECK(generateFails(&unsized, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("struct_size") !=
        std::string::npos);
  lodkit_mesh_desc noStreams = square.mesh;
  noStreams.streams = nullptr;
  CHECK(generateFails(&noStreams, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("POSITION") !=
        std::string::npos);
  lodkit_mesh_desc noIndices = square.mesh;
  noIndices.indices = nullptr;
  CHECK(generateFails(&noIndices, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("indices is NULL") !=
        std::string::npos);
  lodkit_mesh_desc noVertices = square.mesh;
  noVertices.vertex_count = 0;
  CHECK(generateFails(&noVertices, nullptr, LODKIT_ERROR_EMPTY_MESH).find("vertex_count") !=
        std::string::npos);
  lodkit_mesh_desc noTriangles = square.mesh;
  noTriangles.index_count = 0;
  CHECK(generateFails(&noTriangles, nullptr, LODKIT_ERROR_EMPTY_MESH).find("index_count") !=
        std::string::npos);
  Square nullData;
  nullData.streams[1].data = nullptr;
  CHECK(generateFails(&nullData.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "mesh->streams[1] (NORMAL_0): data is NULL");
}

TEST_CASE("chain: zero and tiny strides, bad component counts and types, duplicate streams") {
  Square zero;
  zero.streams[0].stride = 0;
  CHECK(generateFails(&zero.mesh, nullptr, LODKIT_ERROR_SIZE_MISMATCH)
            .find("streams[0] (POSITION_0): stride = 0") != std::string::npos);
  Square tiny;
  tiny.streams[1].stride = 8;
  CHECK(generateFails(&tiny.mesh, nullptr, LODKIT_ERROR_SIZE_MISMATCH).find("stride = 8") !=
        std::string::npos);
  Square twoComponents;
  twoComponents.streams[0].component_count = 2;
  CHECK(generateFails(&twoComponents.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT)
            .find("component_count = 2") != std::string::npos);
  Square halfPositions;
  halfPositions.streams[0].component_type = LODKIT_COMPONENT_UNORM16;
  CHECK(generateFails(&halfPositions.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("FLOAT32") !=
        std::string::npos);
  Square unknownType;
  storeRaw(&unknownType.streams[1].component_type, 77);
  CHECK(
      generateFails(&unknownType.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("component_type = 77") !=
      std::string::npos);
  Square unknownSemantic;
  storeRaw(&unknownSemantic.streams[1].semantic, -3);
  CHECK(generateFails(&unknownSemantic.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("semantic = -3") !=
        std::string::npos);
  Square twice;
  twice.streams[1] = twice.streams[0];
  CHECK(generateFails(&twice.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("are both POSITION_0") !=
        std::string::npos);
  Square negativeWeight;
  negativeWeight.streams[1].weight = -1.0f;
  CHECK(generateFails(&negativeWeight.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("weight = -1") !=
        std::string::npos);
}

TEST_CASE("chain: indices out of range, a count not divisible by 3, a bad index type") {
  Square outOfRange;
  outOfRange.indices[4] = 9001;
  CHECK(generateFails(&outOfRange.mesh, nullptr, LODKIT_ERROR_INDEX_OUT_OF_RANGE) ==
        "mesh->indices[4] = 9001 but vertex_count is 4");
  Square sixteenBit;
  std::vector<uint16_t> narrow = {0, 1, 2, 0, 2, 4};
  sixteenBit.mesh.indices = narrow.data();
  sixteenBit.mesh.index_type = LODKIT_INDEX_UINT16;
  CHECK(generateFails(&sixteenBit.mesh, nullptr, LODKIT_ERROR_INDEX_OUT_OF_RANGE) ==
        "mesh->indices[5] = 4 but vertex_count is 4");
  Square notTriangles;
  notTriangles.mesh.index_count = 5;
  CHECK(generateFails(&notTriangles.mesh, nullptr, LODKIT_ERROR_SIZE_MISMATCH) ==
        "mesh->index_count = 5 is not a multiple of 3");
  Square badType;
  storeRaw(&badType.mesh.index_type, 5);
  CHECK(generateFails(&badType.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("index_type = 5") !=
        std::string::npos);
}

TEST_CASE("chain: NaN and infinity name the vertex and stream") {
  Square nanPosition;
  nanPosition.positions[7] = kNaN;
  CHECK(generateFails(&nanPosition.mesh, nullptr, LODKIT_ERROR_NON_FINITE).find("vertex 2: POSITION") !=
        std::string::npos);
  Square infiniteNormal;
  infiniteNormal.normals[3] = kInfinity;
  CHECK(generateFails(&infiniteNormal.mesh, nullptr, LODKIT_ERROR_NON_FINITE) ==
        "vertex 1: NORMAL_0 component 0 = inf is not finite");
}

TEST_CASE("chain: submeshes that overlap, leave triangles out or run past the end") {
  Square overlap;
  lodkit_submesh overlapping[2] = {{0, 6, 1}, {3, 3, 2}};
  overlap.mesh.submeshes = overlapping;
  overlap.mesh.submesh_count = 2;
  CHECK(generateFails(&overlap.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "mesh->submeshes[1] overlaps submeshes[0] at triangle 1");
  Square gap;
  lodkit_submesh partial[1] = {{0, 3, 1}};
  gap.mesh.submeshes = partial;
  gap.mesh.submesh_count = 1;
  CHECK(generateFails(&gap.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "triangle 1 (mesh->indices[3..5]) is in no submesh");
  Square past;
  lodkit_submesh beyond[1] = {{3, 6, 1}};
  past.mesh.submeshes = beyond;
  past.mesh.submesh_count = 1;
  CHECK(
      generateFails(&past.mesh, nullptr, LODKIT_ERROR_INDEX_OUT_OF_RANGE).find("run past index_count = 6") !=
      std::string::npos);
  Square unaligned;
  lodkit_submesh odd[1] = {{1, 3, 1}};
  unaligned.mesh.submeshes = odd;
  unaligned.mesh.submesh_count = 1;
  CHECK(generateFails(&unaligned.mesh, nullptr, LODKIT_ERROR_SIZE_MISMATCH).find("multiples of 3") !=
        std::string::npos);
  Square nullRanges;
  nullRanges.mesh.submesh_count = 2;
  CHECK(generateFails(&nullRanges.mesh, nullptr, LODKIT_ERROR_INVALID_ARGUMENT).find("submeshes is NULL") !=
        std::string::npos);
}

TEST_CASE("chain: every triangle of zero area leaves nothing to work on") {
  Square flat;
  flat.positions = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};  // all on one line
  flat.refresh();
  CHECK(generateFails(&flat.mesh, nullptr, LODKIT_ERROR_EMPTY_MESH).find("zero area") != std::string::npos);
}

TEST_CASE("chain: options out of range") {
  Square square;
  lodkit_chain_options options;
  lodkit_chain_options_init(&options);
  options.struct_size = 8;
  CHECK(
      generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT).find("options->struct_size = 8") !=
      std::string::npos);
  lodkit_chain_options_init(&options);
  options.target_count = 33;
  std::vector<double> many(33, 0.5);
  options.targets = many.data();
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "options->target_count = 33, at most 32");
  lodkit_chain_options_init(&options);
  options.target_count = 2;
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT).find("targets is NULL") !=
        std::string::npos);
  double ratio = 1.5;
  options.targets = &ratio;
  options.target_count = 1;
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "options->targets[0] = 1.5 is out of range [0, 1]");
  lodkit_chain_options_init(&options);
  options.max_error = std::nan("");
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT).find("max_error = nan") !=
        std::string::npos);
  lodkit_chain_options_init(&options);
  storeRaw(&options.metric, 9);
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT).find("metric = 9") !=
        std::string::npos);
  lodkit_chain_options_init(&options);
  options.pixel_error = 0.0;
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT).find("pixel_error") !=
        std::string::npos);
  lodkit_chain_options_init(&options);
  options.measure_samples = UINT32_MAX;  // issue 15, defect 6: ran for minutes
  CHECK(generateFails(&square.mesh, &options, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "options->measure_samples = 4294967295, at most 10000000");
}

TEST_CASE(
    "chain: a triangle target beyond any size_t keeps every triangle, as any target above the count does") {
  // Issue 15, defect 6: size_t(1e300) is undefined behaviour, and gave a one-triangle level.
  Square square;
  Context context;
  for (double target : {1e300, 1e19, 3.0}) {
    CAPTURE(target);
    lodkit_chain_options options;
    lodkit_chain_options_init(&options);
    options.target_kind = LODKIT_TARGET_TRIANGLES;
    options.targets = &target;
    options.target_count = 1;
    lodkit_chain* chain = nullptr;
    REQUIRE(lodkit_generate_chain(context.get(), &square.mesh, &options, &chain) == LODKIT_OK);
    lodkit_level_info info;
    info.struct_size = sizeof(info);
    REQUIRE(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
    CHECK(info.triangle_count == 2);
    lodkit_chain_destroy(chain);
  }
}

TEST_CASE("chain getters: wrong level, short buffers, unknown streams, 16-bit overflow") {
  Square square;
  Context context;
  lodkit_chain* chain = nullptr;
  REQUIRE(lodkit_generate_chain(context.get(), &square.mesh, nullptr, &chain) == LODKIT_OK);
  lodkit_level_info info;
  info.struct_size = 4;
  CHECK(lodkit_chain_level_info(chain, 0, &info) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(context.message().find("struct_size = 4") != std::string::npos);
  CHECK(lodkit_chain_level_info(chain, 0, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  uint32_t indices[6] = {77, 77, 77, 77, 77, 77};
  CHECK(lodkit_chain_copy_indices(chain, 99, LODKIT_INDEX_UINT32, indices, 6) ==
        LODKIT_ERROR_INDEX_OUT_OF_RANGE);
  CHECK(context.message() == "lodkit_chain_copy_indices: level 99 but the chain has 5 levels");
  CHECK(lodkit_chain_copy_indices(chain, 0, LODKIT_INDEX_UINT32, indices, 2) == LODKIT_ERROR_SIZE_MISMATCH);
  CHECK(indices[0] == 77);
  CHECK(lodkit_chain_copy_indices(chain, 0, LODKIT_INDEX_UINT32, nullptr, 6) ==
        LODKIT_ERROR_INVALID_ARGUMENT);
  // An unknown index_type argument is tested from C (abi_test.c): C++ cannot pass one without undefined
  // behaviour.
  float values[4 * 3];
  lodkit_output_stream texcoord = {LODKIT_SEMANTIC_TEXCOORD, 0, LODKIT_COMPONENT_FLOAT32, 2, values, 8};
  CHECK(lodkit_chain_copy_stream(chain, 0, &texcoord) == LODKIT_ERROR_INDEX_OUT_OF_RANGE);
  CHECK(context.message() == "lodkit_chain_copy_stream: the input has no TEXCOORD_0 stream");
  lodkit_output_stream unknownSemantic = {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 3, values, 12};
  storeRaw(&unknownSemantic.semantic, 40);
  CHECK(lodkit_chain_copy_stream(chain, 0, &unknownSemantic) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(context.message() == "lodkit_chain_copy_stream: semantic = 40 is not a lodkit_semantic");
  lodkit_output_stream wide = {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 4, values, 16};
  CHECK(lodkit_chain_copy_stream(chain, 0, &wide) == LODKIT_ERROR_INVALID_ARGUMENT);
  lodkit_output_stream narrowStride = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, values, 4};
  CHECK(lodkit_chain_copy_stream(chain, 0, &narrowStride) == LODKIT_ERROR_SIZE_MISMATCH);
  lodkit_output_stream nullData = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, nullptr, 12};
  CHECK(lodkit_chain_copy_stream(chain, 0, &nullData) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_chain_copy_stream(chain, 0, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  lodkit_submesh ranges[1];
  CHECK(lodkit_chain_copy_submeshes(chain, 0, ranges, 0) == LODKIT_ERROR_SIZE_MISMATCH);
  uint32_t sources[4];
  CHECK(lodkit_chain_copy_source_vertices(chain, 0, sources, 3) == LODKIT_ERROR_SIZE_MISMATCH);
  lodkit_chain_destroy(chain);

  // 16-bit output of a mesh with more than 65535 vertices: a strip of 2 × 40000 vertices.
  const size_t columns = 40000;
  std::vector<float> positions;
  std::vector<uint32_t> strip;
  for (size_t x = 0; x < columns; ++x) {
    for (float y : {0.0f, 1.0f}) {
      positions.insert(positions.end(), {float(x), y, float(x % 2)});
    }
    if (x + 1 < columns) {
      uint32_t a = uint32_t(2 * x), b = a + 2, c = a + 1, d = a + 3;
      strip.insert(strip.end(), {a, b, d, a, d, c});
    }
  }
  lodkit_vertex_stream position = {
      LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, positions.data(), 12, 0, 0};
  lodkit_mesh_desc large;
  lodkit_mesh_desc_init(&large);
  large.vertex_count = positions.size() / 3;
  large.streams = &position;
  large.stream_count = 1;
  large.indices = strip.data();
  large.index_count = strip.size();
  lodkit_chain_options options;
  lodkit_chain_options_init(&options);
  double keepAll = 1.0;
  options.targets = &keepAll;
  options.target_count = 1;
  options.measure_error = 0;
  REQUIRE(lodkit_generate_chain(context.get(), &large, &options, &chain) == LODKIT_OK);
  std::vector<uint16_t> narrow(strip.size());
  CHECK(lodkit_chain_copy_indices(chain, 0, LODKIT_INDEX_UINT16, narrow.data(), narrow.size()) ==
        LODKIT_ERROR_UNSUPPORTED);
  CHECK(context.message().find("too many for 16-bit") != std::string::npos);
  lodkit_chain_destroy(chain);
}

TEST_CASE("asset: null and missing paths") {
  Context context;
  lodkit_asset* asset = nullptr;
  CHECK(lodkit_asset_load(context.get(), nullptr, &asset) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_asset_load(context.get(), "x.glb", nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_asset_load(nullptr, "x.glb", &asset) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(lodkit_asset_load(context.get(), "/definitely/not/here.glb", &asset) == LODKIT_ERROR_IO);
  CHECK(asset == nullptr);
  CHECK(context.message().find("not/here.glb") != std::string::npos);
  lodkit_mesh_desc mesh;
  CHECK(lodkit_asset_primitive(nullptr, 0, 0, &mesh, nullptr) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(lodkit_asset_warning(nullptr, 0)).empty());
}

namespace {

// Calls the drop-in, expecting it to refuse: returns 0, writes nothing, zeroes result_error and names the
// problem in lodkit_simplify_last_error().
std::string dropInFails(const unsigned int* indices, size_t indexCount, const float* positions,
                        size_t vertexCount, size_t stride, const float* attributes = nullptr,
                        size_t attributeStride = 0, const float* weights = nullptr, size_t attributeCount = 0,
                        float targetError = 0.01f, bool nullDestination = false) {
  std::vector<unsigned int> destination(indexCount + 3, 0xDEADBEEFu);
  float error = 123.0f;
  size_t count = lodkit_simplifyWithAttributes(
      nullDestination ? nullptr : destination.data(), indices, indexCount, positions, vertexCount, stride,
      attributes, attributeStride, weights, attributeCount, nullptr, 0, targetError, 0, &error);
  CHECK(count == 0);
  CHECK(error == 0.0f);
  for (unsigned int value : destination) CHECK(value == 0xDEADBEEFu);
  std::string message = lodkit_simplify_last_error();
  CHECK(!message.empty());
  return message;
}

}  // namespace

TEST_CASE("drop-in: misuse returns 0 with a message") {
  Square square;
  const float* positions = square.positions.data();
  const unsigned int* indices = square.indices.data();
  CHECK(dropInFails(nullptr, 6, positions, 4, 12) == "indices is NULL");
  CHECK(dropInFails(indices, 6, nullptr, 4, 12) == "vertex_positions is NULL");
  CHECK(dropInFails(indices, 6, positions, 4, 12, nullptr, 0, nullptr, 0, 0.01f, true) ==
        "destination is NULL");
  CHECK(dropInFails(indices, 6, positions, 4, 0).find("vertex_positions_stride = 0") != std::string::npos);
  CHECK(dropInFails(indices, 6, positions, 4, 8).find("vertex_positions_stride = 8") != std::string::npos);
  CHECK(dropInFails(indices, 6, positions, 4, 13).find("vertex_positions_stride = 13") != std::string::npos);
  CHECK(dropInFails(indices, 5, positions, 4, 12) == "index_count = 5 is not a multiple of 3");
  std::vector<unsigned int> outOfRange = {0, 1, 2, 0, 2, 4};
  CHECK(dropInFails(outOfRange.data(), 6, positions, 4, 12) == "indices[5] = 4 but vertex_count is 4");
  std::vector<float> nanPositions = square.positions;
  nanPositions[4] = kNaN;
  CHECK(dropInFails(indices, 6, nanPositions.data(), 4, 12).find("vertex 1: position") != std::string::npos);
  CHECK(dropInFails(indices, 6, positions, 4, 12, nullptr, 0, nullptr, 0, kNaN).find("target_error") !=
        std::string::npos);
  const float weights[3] = {1, 1, 1};
  const float* normals = square.normals.data();
  CHECK(dropInFails(indices, 6, positions, 4, 12, nullptr, 12, weights, 3) == "vertex_attributes is NULL");
  CHECK(dropInFails(indices, 6, positions, 4, 12, normals, 12, nullptr, 3) == "attribute_weights is NULL");
  CHECK(dropInFails(indices, 6, positions, 4, 12, normals, 8, weights, 3)
            .find("vertex_attributes_stride = 8") != std::string::npos);
  std::vector<float> many(33, 1.0f);
  CHECK(dropInFails(indices, 6, positions, 4, 12, many.data(), 33 * 4, many.data(), 33) ==
        "attribute_count = 33, at most 32");
  const float negative[3] = {1, -2, 1};
  CHECK(
      dropInFails(indices, 6, positions, 4, 12, normals, 12, negative, 3).find("attribute_weights[1] = -2") !=
      std::string::npos);
  std::vector<float> nanNormals = square.normals;
  nanNormals[11] = kNaN;
  CHECK(dropInFails(indices, 6, positions, 4, 12, nanNormals.data(), 12, weights, 3) ==
        "vertex 3: attribute 2 = nan is not finite");
}

TEST_CASE("drop-in: NaN in a vertex no index uses is ignored, as meshoptimizer ignores unused vertices") {
  Square square;
  square.positions.insert(square.positions.end(), {kNaN, kNaN, kNaN});
  unsigned int destination[6];
  float error = -1.0f;
  size_t count = lodkit_simplify(destination, square.indices.data(), 6, square.positions.data(), 5, 12, 6,
                                 0.01f, 0, &error);
  CHECK(count == 6);
  CHECK(error == 0.0f);
  CHECK(std::string(lodkit_simplify_last_error()).empty());
}

TEST_CASE("drop-in: zero indices is a valid empty call") {
  Square square;
  unsigned int destination[1] = {7};
  float error = -1.0f;
  CHECK(lodkit_simplify(destination, square.indices.data(), 0, square.positions.data(), 4, 12, 0, 0.01f, 0,
                        &error) == 0);
  CHECK(error == 0.0f);
  CHECK(destination[0] == 7);
}

// Since 0.1.7 the description names its element sizes (stream_size, submesh_size), so the element
// structs can grow: a newer caller's larger elements are read as far as the library knows them, a 0.1
// caller's struct_size (which does not reach the fields) or 0 means the 0.1 layout, and a size smaller
// than the first layout is refused.
TEST_CASE("chain: element sizes — larger elements from a newer header, the 0.1 layout, too small") {
  struct NewerStream {
    lodkit_vertex_stream stream;
    uint64_t laterField;
  };
  struct NewerSubmesh {
    lodkit_submesh submesh;
    double laterField;
  };
  Square square;
  std::vector<lodkit_submesh> plainSubmeshes = {{0, 6, 7}};
  std::vector<NewerStream> streams = {{square.streams[0], ~0ull}, {square.streams[1], ~0ull}};
  std::vector<NewerSubmesh> submeshes = {{plainSubmeshes[0], 1e300}};
  auto triangles = [](const lodkit_mesh_desc& mesh, uint32_t* material) {
    Context context;
    lodkit_chain* chain = nullptr;
    REQUIRE(lodkit_generate_chain(context.get(), &mesh, nullptr, &chain) == LODKIT_OK);
    lodkit_level_info info;
    info.struct_size = sizeof(info);
    REQUIRE(lodkit_chain_level_info(chain, 0, &info) == LODKIT_OK);
    lodkit_submesh range;
    REQUIRE(lodkit_chain_copy_submeshes(chain, 0, &range, 1) == LODKIT_OK);
    *material = range.material_id;
    lodkit_chain_destroy(chain);
    return info.triangle_count;
  };
  uint32_t material = 0;
  lodkit_mesh_desc newer = square.mesh;
  newer.streams = &streams[0].stream;
  newer.stream_size = sizeof(NewerStream);
  newer.submeshes = &submeshes[0].submesh;
  newer.submesh_count = 1;
  newer.submesh_size = sizeof(NewerSubmesh);
  CHECK(triangles(newer, &material) == 2);
  CHECK(material == 7);

  lodkit_mesh_desc old = square.mesh;  // a 0.1 caller: struct_size ends before stream_size
  old.struct_size = offsetof(lodkit_mesh_desc, stream_size);
  old.stream_size = 3;  // beyond its struct_size: never read
  old.submeshes = plainSubmeshes.data();
  old.submesh_count = 1;
  CHECK(triangles(old, &material) == 2);
  CHECK(material == 7);

  lodkit_mesh_desc small = square.mesh;
  small.stream_size = sizeof(lodkit_vertex_stream) - 4;
  CHECK(generateFails(&small, nullptr, LODKIT_ERROR_INVALID_ARGUMENT) ==
        "mesh->stream_size = " + std::to_string(sizeof(lodkit_vertex_stream) - 4) +
            " and submesh_size = " + std::to_string(sizeof(lodkit_submesh)) + ": expected 0 or at least " +
            std::to_string(sizeof(lodkit_vertex_stream)) + " and " + std::to_string(sizeof(lodkit_submesh)) +
            " (call lodkit_mesh_desc_init)");
}
