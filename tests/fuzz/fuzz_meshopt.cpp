// Fuzz target: lodkit_meshopt's meshoptimizer API (engine_integration/meshopt/meshopt_simplifier.h, the
// 1.x signatures) as a program calling meshoptimizer would misuse it — indices out of range, odd
// counts, any target, error, lock and option bits, NaN positions, colours and weights. Every call
// returns within its documented bounds: indices name input vertices, clustering leaves no degenerate
// or repeated triangle, points are distinct and at most the target, an update writes finite values
// from finite input, and nothing is written past the destination.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "fuzz_input.h"
#include "meshopt_simplifier.h"

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

struct Call {
  std::vector<float> positions;
  size_t vertexCount = 0;
  bool finite = true;
  std::vector<unsigned int> indices;
  bool inRange = true;
};

Call makeCall(lodkit::fuzz::FuzzInput& in) {
  Call call;
  call.vertexCount = 1 + in.below(300);
  call.positions.resize(3 * call.vertexCount);
  for (float& p : call.positions) {
    p = in.coordinate();
    call.finite = call.finite && std::isfinite(p);
  }
  call.indices.resize(3 * in.below(400) +
                      (in.byte() < 8 ? in.below(3) : 0));  // sometimes not whole triangles
  for (unsigned int& i : call.indices) {
    i = in.byte() < 4 ? in.u32() : in.below(uint32_t(call.vertexCount));
    call.inRange = call.inRange && i < call.vertexCount;
  }
  return call;
}

void requireTriangles(const std::vector<unsigned int>& out, size_t written, size_t limit, size_t vertexCount,
                      bool distinctCorners) {
  require(written <= limit && written % 3 == 0);
  std::set<std::vector<unsigned int>> seen;
  for (size_t f = 0; f < written; f += 3) {
    for (size_t k = 0; k < 3; ++k) require(out[f + k] < vertexCount);
    if (!distinctCorners) continue;
    std::vector<unsigned int> face(out.begin() + long(f), out.begin() + long(f) + 3);
    require(face[0] != face[1] && face[1] != face[2] && face[0] != face[2]);
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    require(seen.insert(face).second);
  }
}

void sloppyOrPrune(lodkit::fuzz::FuzzInput& in, const Call& call) {
  std::vector<unsigned char> lock(call.vertexCount);
  for (unsigned char& l : lock) l = in.byte();
  const float targetError = in.byte() < 200 ? float(in.byte()) / 255.0f : in.rawFloat();
  std::vector<unsigned int> out(call.indices.size() + 1, 0xDEADBEEFu);
  if (in.byte() & 1) {
    float error = -1.0f;
    const size_t target = in.below(uint32_t(call.indices.size() + 4));
    const size_t written = meshopt_simplifySloppy(
        out.data(), call.indices.data(), call.indices.size(), call.positions.data(), call.vertexCount, 12,
        in.byte() & 1 ? lock.data() : nullptr, target, targetError, &error);
    requireTriangles(out, written, call.indices.size(), call.vertexCount, true);
    require(error >= 0.0f && std::isfinite(error));
  } else {
    const size_t written = meshopt_simplifyPrune(out.data(), call.indices.data(), call.indices.size(),
                                                 call.positions.data(), call.vertexCount, 12, targetError);
    requireTriangles(out, written, call.indices.size(), call.vertexCount, false);
  }
  require(out.back() == 0xDEADBEEFu);
}

void points(lodkit::fuzz::FuzzInput& in, const Call& call) {
  std::vector<float> colors(3 * call.vertexCount);
  for (float& c : colors) c = in.coordinate();
  const size_t target = in.below(uint32_t(call.vertexCount + 4));
  std::vector<unsigned int> out(call.vertexCount + 1, 0xDEADBEEFu);
  const size_t written =
      meshopt_simplifyPoints(out.data(), call.positions.data(), call.vertexCount, 12,
                             in.byte() & 1 ? colors.data() : nullptr, 12, float(in.byte()) / 32.0f, target);
  require(written <= std::min(call.vertexCount, std::max(target, size_t(0))));
  std::set<unsigned int> distinct(out.begin(), out.begin() + long(written));
  require(distinct.size() == written);
  for (unsigned int v : distinct) require(v < call.vertexCount);
  require(out.back() == 0xDEADBEEFu);
}

void withUpdate(lodkit::fuzz::FuzzInput& in, Call call) {
  const size_t attributeCount = in.below(4);
  std::vector<float> attributes(call.vertexCount * std::max<size_t>(attributeCount, 1)),
      weights(attributeCount);
  bool finite = call.finite;
  for (float& a : attributes) {
    a = in.coordinate();
    finite = finite && std::isfinite(a);
  }
  for (float& w : weights) w = float(in.byte()) / 64.0f;
  const size_t target = in.below(uint32_t(call.indices.size() + 1));
  float error = 0.0f;
  const size_t written = meshopt_simplifyWithUpdate(
      call.indices.data(), call.indices.size(), call.positions.data(), call.vertexCount, 12,
      attributes.data(), std::max<size_t>(attributeCount, 1) * sizeof(float), weights.data(), attributeCount,
      nullptr, target, float(in.byte()) / 255.0f, in.u32(), &error);
  requireTriangles(call.indices, written, call.indices.size(), call.vertexCount, false);
  if (written == 0 || !finite || !call.inRange) return;
  for (size_t i = 0; i < written; ++i) {
    const unsigned int v = call.indices[i];
    for (int k = 0; k < 3; ++k) require(std::isfinite(call.positions[3 * v + k]));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lodkit::fuzz::FuzzInput in(data, size);
  Call call = makeCall(in);
  // The largest side: never negative or NaN (infinite when finite coordinates span more than a float).
  const float scale = meshopt_simplifyScale(call.positions.data(), call.vertexCount, 12);
  require(scale >= 0.0f);
  switch (in.byte() % 3) {
    case 0:
      sloppyOrPrune(in, call);
      break;
    case 1:
      points(in, call);
      break;
    default:
      withUpdate(in, call);
      break;
  }
  return 0;
}
