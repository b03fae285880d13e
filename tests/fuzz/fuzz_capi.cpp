// Fuzz target: the C ABI (engine_integration/include/lodkit.h) as an engine would misuse it — the
// meshoptimizer-style drop-in with indices out of range, odd counts, any target, error and option bits,
// attributes and locks; and lodkit_generate_chain with streams of every component type, submeshes and
// targets of every kind. Every call returns its documented result; on success the output is in range.
#include <cstdint>
#include <vector>

#include "fuzz_input.h"
#include "lodkit.h"

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

void dropIn(lodkit::fuzz::FuzzInput& in, const std::vector<float>& positions, size_t vertexCount) {
  std::vector<unsigned int> indices(3 * in.below(500) + in.below(3));  // sometimes not a multiple of 3
  for (unsigned int& i : indices) i = in.byte() < 4 ? in.u32() : in.below(uint32_t(vertexCount));
  const size_t attributeCount = in.below(6);
  std::vector<float> attributes(vertexCount * attributeCount), weights(attributeCount);
  for (float& a : attributes) a = in.coordinate();
  for (float& w : weights) w = float(in.byte()) / 64.0f;
  std::vector<unsigned char> lock(vertexCount);
  for (unsigned char& l : lock) l = in.byte() < 16;
  const size_t target = in.below(uint32_t(indices.size() + 1));
  const float targetError = in.byte() < 200 ? float(in.byte()) / 255.0f : in.rawFloat();
  const unsigned int options = in.u32();
  std::vector<unsigned int> destination(indices.size() + 1);
  float error = 0.0f;
  const size_t written =
      attributeCount == 0
          ? lodkit_simplify(destination.data(), indices.data(), indices.size(), positions.data(), vertexCount,
                            12, target, targetError, options, &error)
          : lodkit_simplifyWithAttributes(destination.data(), indices.data(), indices.size(), positions.data(),
                                          vertexCount, 12, attributes.data(), attributeCount * sizeof(float),
                                          weights.data(), attributeCount, in.byte() & 1 ? lock.data() : nullptr,
                                          target, targetError, options, &error);
  require(written <= indices.size() && written % 3 == 0);
  for (size_t i = 0; i < written; ++i) require(destination[i] < vertexCount);
}

void chain(lodkit::fuzz::FuzzInput& in, const std::vector<float>& positions, size_t vertexCount) {
  lodkit_context* context = nullptr;
  require(lodkit_context_create(nullptr, &context) == LODKIT_OK);
  std::vector<uint16_t> extra(vertexCount * 4);
  for (uint16_t& e : extra) e = uint16_t(in.u32());
  std::vector<lodkit_vertex_stream> streams(1 + in.below(3));
  streams[0] = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, positions.data(), 12, 0.0f, 0};
  for (size_t s = 1; s < streams.size(); ++s) {
    lodkit_vertex_stream& stream = streams[s];
    stream.semantic = lodkit_semantic(1 + in.below(7));
    stream.set_index = uint32_t(s);
    stream.component_type = lodkit_component_type(in.below(7));
    stream.component_count = 1 + in.below(4);
    stream.data = extra.data();
    stream.stride = 8;
    stream.weight = float(in.byte()) / 32.0f;
    stream.flags = in.byte() & 1;
  }
  std::vector<uint32_t> indices(3 * in.below(400));
  for (uint32_t& i : indices) i = in.below(uint32_t(vertexCount));
  lodkit_submesh submeshes[2] = {{0, 3 * (indices.size() / 6), 0},
                                 {3 * (indices.size() / 6), indices.size() - 3 * (indices.size() / 6), 1}};
  lodkit_mesh_desc mesh;
  lodkit_mesh_desc_init(&mesh);
  mesh.vertex_count = vertexCount;
  mesh.streams = streams.data();
  mesh.stream_count = streams.size();
  mesh.indices = indices.data();
  mesh.index_count = indices.size();
  mesh.index_type = LODKIT_INDEX_UINT32;
  if (in.byte() & 1) {
    mesh.submeshes = submeshes;
    mesh.submesh_count = 2;
  }
  lodkit_chain_options options;
  lodkit_chain_options_init(&options);
  double targets[4];
  options.target_kind = lodkit_target_kind(in.below(3));
  options.target_count = in.below(5);
  for (double& t : targets) t = in.byte() < 240 ? double(in.byte()) / 64.0 : double(in.rawFloat());
  options.targets = targets;
  options.metric = lodkit_metric(in.below(3));
  options.placement = lodkit_placement(in.below(2));
  options.memoryless = in.byte() & 1;
  options.measure_samples = 1 + in.below(2000);
  options.threads = 1;
  lodkit_chain* result = nullptr;
  if (lodkit_generate_chain(context, &mesh, &options, &result) == LODKIT_OK) {
    const uint32_t levels = lodkit_chain_level_count(result);
    require(levels >= 1 && levels <= 33);
    lodkit_chain_destroy(result);
  } else {
    require(result == nullptr && lodkit_last_error(context)[0] != '\0');
  }
  lodkit_context_destroy(context);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lodkit::fuzz::FuzzInput in(data, size);
  const size_t vertexCount = 1 + in.below(300);
  std::vector<float> positions(3 * vertexCount);
  for (float& p : positions) p = in.coordinate();
  if (in.byte() & 1)
    dropIn(in, positions, vertexCount);
  else
    chain(in, positions, vertexCount);
  return 0;
}
