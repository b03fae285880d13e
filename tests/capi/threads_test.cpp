// threads_test.cpp — independent contexts on different threads at the same time: every thread gets the
// same levels as a run on its own (the library has no shared mutable state), and the drop-in's
// thread-local error message belongs to the thread that failed.
#include <doctest/doctest.h>

#include <string>
#include <thread>
#include <vector>

#include "lodkit.h"

namespace {

// A wavy 40 × 40 height field: enough triangles for the simplifier to run a while.
struct HeightField {
  static constexpr int kSide = 40;
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  HeightField() {
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        positions.insert(positions.end(), {float(x), float(y), float((x * x + 3 * y) % 7) * 0.25f});
      }
    }
    for (int y = 0; y + 1 < kSide; ++y) {
      for (int x = 0; x + 1 < kSide; ++x) {
        uint32_t a = uint32_t(y * kSide + x), b = a + 1, c = a + kSide, d = c + 1;
        indices.insert(indices.end(), {a, b, d, a, d, c});
      }
    }
  }
};

// The chain's per-level index buffers, or the error message.
std::vector<std::vector<uint32_t>> chainOf(const HeightField& field) {
  lodkit_vertex_stream position = {
      LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, field.positions.data(), 12, 0.0f, 0};
  lodkit_mesh_desc mesh;
  lodkit_mesh_desc_init(&mesh);
  mesh.vertex_count = field.positions.size() / 3;
  mesh.streams = &position;
  mesh.stream_count = 1;
  mesh.indices = field.indices.data();
  mesh.index_count = field.indices.size();
  lodkit_chain_options options;
  lodkit_chain_options_init(&options);
  options.measure_samples = 20000;
  lodkit_context* context = nullptr;
  lodkit_chain* chain = nullptr;
  std::vector<std::vector<uint32_t>> levels;
  if (lodkit_context_create(nullptr, &context) != LODKIT_OK) return levels;
  if (lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK) {
    for (uint32_t level = 0; level < lodkit_chain_level_count(chain); ++level) {
      lodkit_level_info info;
      info.struct_size = sizeof(info);
      lodkit_chain_level_info(chain, level, &info);
      std::vector<uint32_t> indices(info.index_count);
      lodkit_chain_copy_indices(chain, level, LODKIT_INDEX_UINT32, indices.data(), indices.size());
      levels.push_back(indices);
    }
  }
  lodkit_chain_destroy(chain);
  lodkit_context_destroy(context);
  return levels;
}

}  // namespace

TEST_CASE("four threads, four contexts: the same chain as one thread alone") {
  HeightField field;
  std::vector<std::vector<uint32_t>> alone = chainOf(field);
  REQUIRE(alone.size() == 5);
  std::vector<std::vector<std::vector<uint32_t>>> results(4);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < results.size(); ++t) {
    threads.emplace_back([&field, &results, t] { results[t] = chainOf(field); });
  }
  for (std::thread& thread : threads) thread.join();
  for (const auto& result : results) CHECK(result == alone);
}

TEST_CASE("the drop-in's error message is per thread") {
  HeightField field;
  std::string failedMessage, succeededMessage;
  std::thread failing([&] {
    unsigned int destination[3];
    lodkit_simplify(destination, field.indices.data(), 5, field.positions.data(), 1600, 12, 0, 0.01f, 0,
                    nullptr);
    failedMessage = lodkit_simplify_last_error();
  });
  failing.join();
  std::thread succeeding([&] {
    std::vector<unsigned int> destination(field.indices.size());
    lodkit_simplify(destination.data(), field.indices.data(), field.indices.size(), field.positions.data(),
                    1600, 12, field.indices.size() / 2, 0.01f, 0, nullptr);
    succeededMessage = lodkit_simplify_last_error();
  });
  succeeding.join();
  CHECK(failedMessage == "index_count = 5 is not a multiple of 3");
  CHECK(succeededMessage.empty());
}
