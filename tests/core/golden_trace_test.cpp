// Golden collapse traces: the exact sequence of collapses (endpoints, kept endpoint, cost and new position,
// bit for bit) and the exact output bytes of simplify() on a few meshes under every scheme. A change that
// claims to leave the output unchanged proves it here; one that means to change it re-blesses the table
// (LODKIT_BLESS=1 build/native/tests/core/core_tests -tc='golden*' prints the new rows) and says in its
// commit message which rows changed and why. Along the way the whole structure is validated
// (validation.h) every collapse on small meshes, every faces/400 collapses on larger ones. The bits are
// the Release build's (tests/core/CMakeLists.txt): other builds (sanitizers) run the validation only.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "collapse_engine.h"
#include "mesh_builders.h"
#include "shared_data.h"
#include "validation.h"

using namespace lodkit;
using namespace lodkit::detail;

namespace {

// FNV-1a, 64 bit: stable across platforms and runs.
struct Hash {
  uint64_t value = 1469598103934665603ull;
  void bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) value = (value ^ p[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const T& x) {
    bytes(&x, sizeof x);
  }
  template <class T>
  void addAll(const std::vector<T>& v) {
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
};

struct Observer {
  Hash trace;
  size_t stride = 1;  // validate the whole structure every `stride` collapses
  size_t seen = 0;
  std::string problem;  // the first invariant found broken
};

// After every collapse: the trace, and now and then checkConnectivity / checkQuadrics (validation.h).
void observeCollapse(const SimplifyContext& constCtx, const Evaluation& applied, void* user) {
  Observer& observer = *static_cast<Observer*>(user);
  Hash& trace = observer.trace;
  trace.add(applied.v1);
  trace.add(applied.v2);
  trace.add(applied.keptEndpoint);
  trace.add(applied.cost);
  for (int k = 0; k < 3; ++k) trace.add(constCtx.positions[3 * size_t(applied.v1) + k]);
  if (++observer.seen % observer.stride != 0 || !observer.problem.empty()) return;
  // checkQuadrics rebuilds and restores quadrics: it changes nothing the run can see.
  SimplifyContext& ctx = const_cast<SimplifyContext&>(constCtx);
  observer.problem = checkConnectivity(ctx);
  if (observer.problem.empty()) observer.problem = checkQuadrics(ctx);
  if (!observer.problem.empty())
    observer.problem += " (after collapse " + std::to_string(observer.seen) + ")";
}

struct Golden {
  const char* name;
  uint64_t trace, output;
  size_t collapses;
};

// Expected figures; LODKIT_BLESS=1 prints the actual table instead of checking.
const Golden kGolden[] = {
    {"sphere+normals default", 0xd75062830457812dull, 0xf552e5b0a6ac26e4ull, 324},
    {"sphere+normals memory-based", 0x7d922036aba93a84ull, 0x44f21865f5807c59ull, 324},
    {"sphere+normals no volume", 0xfe261858743193c8ull, 0x40f1dedd1a6f8b66ull, 324},
    {"sphere+normals gh97", 0x67a8ec42b455eb15ull, 0xc069d2a4638f3c21ull, 324},
    {"sphere+normals gh98", 0xe15b60e5575306daull, 0xa94869d40c08f59eull, 324},
    {"sphere+normals gh98 memory-based", 0xca6e35a685054c9dull, 0x65b517d32317bf63ull, 324},
    {"sphere+normals endpoints", 0x577591bb52d2c0acull, 0xd54338f2a894ade0ull, 324},
    {"sphere+normals endpoints memory-based", 0x96743b7590eaffc2ull, 0x125e2424e0563930ull, 324},
    {"sphere+normals locked borders", 0xd75062830457812dull, 0xf552e5b0a6ac26e4ull, 324},
    {"colour grid default", 0xfca3160b2d925209ull, 0xc264d622facf5452ull, 553},
    {"colour grid memory-based", 0xe191dc3f99729ad1ull, 0x2c513d74db9c4169ull, 555},
    {"colour grid no volume", 0xfca3160b2d925209ull, 0xc264d622facf5452ull, 553},
    {"colour grid gh97", 0x009041d873375b62ull, 0x1dc92e8f6c44be0full, 551},
    {"colour grid gh98", 0x25f4a983c22db27eull, 0x3607a70d987cfdcaull, 553},
    {"colour grid gh98 memory-based", 0x75fa5e9267c245ddull, 0x6949d567386a550eull, 555},
    {"colour grid endpoints", 0x9783b77bacdd9d1eull, 0xcc53518f7808c076ull, 553},
    {"colour grid endpoints memory-based", 0xfc2582cdbd999b1aull, 0x0612df5a77b563c6ull, 554},
    {"colour grid locked borders", 0x7345ae670dc869b8ull, 0xcc3d183abb221a7cull, 519},
    {"meshes/pirate.obj default", 0xfda2995b4e19b483ull, 0xad170868ea2815ffull, 2338},
    {"meshes/pirate.obj memory-based", 0x34e6e0f6ef57da2full, 0xe33e8bf166478343ull, 2344},
    {"meshes/pirate.obj no volume", 0xc38d290ef7dee168ull, 0xd2b2adef58ece78full, 2341},
    {"meshes/pirate.obj gh97", 0x7e6481501578f82aull, 0x14f5895cf926af43ull, 2341},
    {"meshes/pirate.obj gh98", 0x31b79c146296d5fdull, 0x5ab4b8099ca8a70dull, 2339},
    {"meshes/pirate.obj gh98 memory-based", 0x74293e12a399ebe9ull, 0xefe534e463aa5497ull, 2345},
    {"meshes/pirate.obj endpoints", 0x2cde4e4663e51c65ull, 0xa903a0a7f12d1a04ull, 2355},
    {"meshes/pirate.obj endpoints memory-based", 0x09fb27b692d5641cull, 0x84708d936563cb44ull, 2357},
    {"meshes/pirate.obj locked borders", 0xa04112c012359577ull, 0x10c5a7060f9b627cull, 2255},
    {"meshes/mesh_with_border.off default", 0xf8912a4d4a41ed86ull, 0x324ecb9bc525a71aull, 487},
    {"meshes/mesh_with_border.off memory-based", 0x2ab128500d9893e5ull, 0x752f5ebf688542f6ull, 487},
    {"meshes/mesh_with_border.off no volume", 0x19638fa7a4b6cf52ull, 0x100d12accf370b81ull, 487},
    {"meshes/mesh_with_border.off gh97", 0xf8912a4d4a41ed86ull, 0x324ecb9bc525a71aull, 487},
    {"meshes/mesh_with_border.off endpoints", 0x07bfb82fc76349e7ull, 0x2b13b510d4cc53dbull, 486},
    {"meshes/mesh_with_border.off endpoints memory-based", 0x7341cac4eeb0ed85ull, 0xe4dc457d80ed7572ull, 486},
    {"meshes/mesh_with_border.off locked borders", 0x2b3d62045088c7e0ull, 0xb216632646ed17daull, 457},
    {"meshes/cow.off default", 0xabcf34ce8ae27a4aull, 0x74eac7f7827a5e5bull, 2612},
    {"meshes/cow.off memory-based", 0x7157ba246db9acefull, 0x267a8f2e15a7bed7ull, 2612},
    {"meshes/cow.off no volume", 0x2bdb1292d365ff16ull, 0x4b9fdafaae47789eull, 2612},
    {"meshes/cow.off gh97", 0xabcf34ce8ae27a4aull, 0x74eac7f7827a5e5bull, 2612},
    {"meshes/cow.off endpoints", 0xebe4d7cdde4fe2b2ull, 0x6b8cb4c6a51a72dbull, 2612},
    {"meshes/cow.off endpoints memory-based", 0x89a4dea2fb7709cdull, 0x5ede4f0a88f498fbull, 2612},
    {"meshes/cow.off locked borders", 0xabcf34ce8ae27a4aull, 0x74eac7f7827a5e5bull, 2612},
    {"meshes/fandisk.off default", 0x34f5cd9de0771452ull, 0xc1b330c7b0cd6aa6ull, 5826},
    {"meshes/fandisk.off memory-based", 0xf805e6bc2d0c8e06ull, 0x7d4927ad8b785405ull, 5826},
    {"meshes/fandisk.off no volume", 0x5cd2a2fc1a2b3545ull, 0x21d22fb4a067fb28ull, 5826},
    {"meshes/fandisk.off gh97", 0x34f5cd9de0771452ull, 0xc1b330c7b0cd6aa6ull, 5826},
    {"meshes/fandisk.off endpoints", 0x7cc034c118168c51ull, 0xbc1bea2dc4a44c2dull, 5826},
    {"meshes/fandisk.off endpoints memory-based", 0xa7d939e6f1cc8a66ull, 0xa40a3ece9ff54aefull, 5826},
    {"meshes/fandisk.off locked borders", 0x34f5cd9de0771452ull, 0xc1b330c7b0cd6aa6ull, 5826},
};

const Golden* expected(const std::string& name) {
  for (const Golden& g : kGolden)
    if (name == g.name) return &g;
  return nullptr;
}

void checkGolden(const std::string& name, const WedgeMesh& input, const SimplifyOptions& options) {
  WedgeMesh mesh = input;
  SimplifyContext ctx;
  Observer observer;
  observer.stride = std::max<size_t>(1, input.faceCount() / 400);
  ctx.afterCollapse = observeCollapse;
  ctx.afterCollapseUser = &observer;
  const SimplifyResult result = runSimplification(&mesh, options, &ctx);
  REQUIRE(result.status.ok());
  CAPTURE(name);
  CHECK_MESSAGE(observer.problem.empty(), observer.problem);
  const Hash& trace = observer.trace;
  Hash output;
  output.addAll(mesh.positions);
  output.addAll(mesh.wedgeVertex);
  output.addAll(mesh.wedgeAttributes);
  output.addAll(mesh.wedgeSource);
  output.addAll(mesh.cornerWedge);
  output.addAll(mesh.faceMaterial);
  if (std::getenv("LODKIT_BLESS")) {
    std::printf("    {\"%s\", 0x%016llxull, 0x%016llxull, %zu},\n", name.c_str(),
                static_cast<unsigned long long>(trace.value), static_cast<unsigned long long>(output.value),
                result.collapses);
    return;
  }
  const Golden* golden = expected(name);
  REQUIRE(golden != nullptr);
#ifdef LODKIT_GOLDEN_BITS
  CHECK(result.collapses == golden->collapses);
  CHECK(trace.value == golden->trace);
  CHECK(output.value == golden->output);
#endif
}

WedgeMesh build(const test::OwnedMesh& owned) {
  WedgeMesh mesh;
  REQUIRE(buildWedgeMesh(owned.view(), {}, &mesh, nullptr).ok());
  return mesh;
}

// Every scheme the options select, on one mesh, to a tenth of its faces (GH98 only with attributes).
void checkSchemes(const std::string& name, const WedgeMesh& mesh, double ratio) {
  struct Scheme {
    const char* label;
    void (*set)(SimplifyOptions*);
  };
  const Scheme schemes[] = {
      {"default", [](SimplifyOptions*) {}},
      {"memory-based", [](SimplifyOptions* o) { o->memoryless = false; }},
      {"no volume", [](SimplifyOptions* o) { o->preserveVolume = false; }},
      {"gh97", [](SimplifyOptions* o) { o->metric = Metric::GH97; }},
      {"gh98", [](SimplifyOptions* o) { o->metric = Metric::GH98; }},
      {"gh98 memory-based",
       [](SimplifyOptions* o) {
         o->metric = Metric::GH98;
         o->memoryless = false;
       }},
      {"endpoints", [](SimplifyOptions* o) { o->placement = Placement::Endpoints; }},
      {"endpoints memory-based",
       [](SimplifyOptions* o) {
         o->placement = Placement::Endpoints;
         o->memoryless = false;
       }},
      {"locked borders", [](SimplifyOptions* o) { o->lockBorders = true; }},
  };
  for (const Scheme& scheme : schemes) {
    SimplifyOptions options;
    options.targetRatio = ratio;
    scheme.set(&options);
    if (options.metric == Metric::GH98 && mesh.attributeWidth() == 0) continue;
    checkGolden(name + " " + scheme.label, mesh, options);
  }
}

}  // namespace

TEST_CASE("golden traces: a sphere with normals") {
  checkSchemes("sphere+normals", build(test::makeSphere(16, 24, 1.0f, true)), 0.1);
}

TEST_CASE("golden traces: a colour grid with straight borders") {
  test::OwnedMesh grid = test::makeGrid(24, 3, [](float x, float y, float* rgb) {
    rgb[0] = 0.5f + 0.5f * std::sin(9.0f * x) * std::cos(7.0f * y);
    rgb[1] = 0.5f + 0.5f * std::sin(13.0f * x * y);
    rgb[2] = x * y;
  });
  grid.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  checkSchemes("colour grid", build(grid), 0.1);
}

TEST_CASE("golden traces: real meshes (seams, creases, borders)") {
  for (const char* file :
       {"meshes/pirate.obj", "meshes/mesh_with_border.off", "meshes/cow.off", "meshes/fandisk.off"}) {
    IndexedMesh input;
    if (!test::readSharedMesh(file, &input)) continue;
    WedgeMesh mesh;
    REQUIRE(buildWedgeMesh(viewOf(input), {}, &mesh, nullptr).ok());
    checkSchemes(file, mesh, 0.1);
  }
}
