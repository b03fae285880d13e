// Golden collapse traces: the exact sequence of collapses (endpoints, kept endpoint, cost and new position,
// bit for bit) and the exact output bytes of simplify() on a few meshes under every scheme. A change that
// claims to leave the output unchanged proves it here; one that means to change it re-blesses the table
// (LODKIT_BLESS=1 build/native/tests/core/core_tests -tc='golden*' prints the new rows) and says in its
// commit message which rows changed and why. Along the way the whole structure is validated
// (validation.h) every collapse on small meshes, every faces/400 collapses on larger ones. The bits are
// the Release build's (tests/core/CMakeLists.txt): other builds (sanitizers) run the validation only. The
// traces run twice there: against lodkit_core_checked (core_tests) and against the shipped lodkit_core
// (core_golden_shipped), whose code generation must give the same bits.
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
    {"sphere+normals default", 0x79abfc440ec35d5dull, 0xd6e197ff3315f73aull, 324},
    {"sphere+normals memory-based", 0xea16eda3627da5bfull, 0x7f052bdcb590d2f5ull, 324},
    {"sphere+normals no volume", 0xc7801789532100caull, 0x433400cfc8a77712ull, 324},
    {"sphere+normals gh97", 0x77767c56fc8ab18full, 0x6bf2b03b892329fcull, 324},
    {"sphere+normals gh98", 0xe15b60e5575306daull, 0xa94869d40c08f59eull, 324},
    {"sphere+normals gh98 memory-based", 0xca6e35a685054c9dull, 0x65b517d32317bf63ull, 324},
    {"sphere+normals endpoints", 0x7ad7c65fc2a01d94ull, 0xc0cbe1996e2f91a9ull, 324},
    {"sphere+normals endpoints memory-based", 0xf47f84c5a875d1d5ull, 0x0bb59cfc4fe6d2e1ull, 324},
    {"sphere+normals locked borders", 0x79abfc440ec35d5dull, 0xd6e197ff3315f73aull, 324},
    {"colour grid default", 0xe1735fb7e9969ef6ull, 0x9e7fa909f4338a57ull, 553},
    {"colour grid memory-based", 0xee9968af602f52cfull, 0x528503cc3b786b12ull, 555},
    {"colour grid no volume", 0xe1735fb7e9969ef6ull, 0x9e7fa909f4338a57ull, 553},
    {"colour grid gh97", 0x39c234854907b6b6ull, 0xe3051fe5380bc342ull, 551},
    {"colour grid gh98", 0x25f4a983c22db27eull, 0x3607a70d987cfdcaull, 553},
    {"colour grid gh98 memory-based", 0x75fa5e9267c245ddull, 0x6949d567386a550eull, 555},
    {"colour grid endpoints", 0x65969470f893a64aull, 0x7f637f555a7c8b17ull, 553},
    {"colour grid endpoints memory-based", 0xb2fcd9b3090646c5ull, 0x1b15ab679717689full, 556},
    {"colour grid locked borders", 0xcefc52eab302f70bull, 0x1b046c960a919273ull, 519},
    {"meshes/pirate.obj default", 0xd39af86ec03fe6f6ull, 0x88f072af74d339e9ull, 2339},
    {"meshes/pirate.obj memory-based", 0x46519ba750ef0bf6ull, 0x58a8ea8194e00e07ull, 2344},
    {"meshes/pirate.obj no volume", 0x9c6e1c7f624ebc53ull, 0x6bde6e601337542bull, 2341},
    {"meshes/pirate.obj gh97", 0x81704d2fde15a7a2ull, 0x38d3ea99b3106ffeull, 2341},
    {"meshes/pirate.obj gh98", 0x31b79c146296d5fdull, 0x5ab4b8099ca8a70dull, 2339},
    {"meshes/pirate.obj gh98 memory-based", 0x74293e12a399ebe9ull, 0xefe534e463aa5497ull, 2345},
    {"meshes/pirate.obj endpoints", 0x88840c7a6c62d108ull, 0xa10a405839da0f7bull, 2342},
    {"meshes/pirate.obj endpoints memory-based", 0xb57284c8a4394117ull, 0x995bcfd9db4da7b7ull, 2345},
    {"meshes/pirate.obj locked borders", 0x6f8f49760d7b3bc1ull, 0xb354af97857c9f81ull, 2255},
    {"meshes/mesh_with_border.off default", 0x00380395e6678ce8ull, 0xc33a170be072c020ull, 487},
    {"meshes/mesh_with_border.off memory-based", 0xa9be9d5acd3d5d37ull, 0xa095282146086883ull, 487},
    {"meshes/mesh_with_border.off no volume", 0xc0b643dc9faa6398ull, 0x8176f91674c2bab1ull, 487},
    {"meshes/mesh_with_border.off gh97", 0x00380395e6678ce8ull, 0xc33a170be072c020ull, 487},
    {"meshes/mesh_with_border.off endpoints", 0xfdd1ab26caf7e322ull, 0x47bf0ec6d17a0fc0ull, 487},
    {"meshes/mesh_with_border.off endpoints memory-based", 0x6678b6c920fd371cull, 0x93cc62877905035full, 486},
    {"meshes/mesh_with_border.off locked borders", 0x22d9973b444c63a3ull, 0xe3ae74a70c595d18ull, 457},
    {"meshes/cow.off default", 0x3c039028c8e460a8ull, 0x3383b536e83f7dc2ull, 2612},
    {"meshes/cow.off memory-based", 0xc28e0e4bd1cd953dull, 0x42afbdd0f19c29f5ull, 2612},
    {"meshes/cow.off no volume", 0xd17e0d2a0d092055ull, 0x6c7e0908427634fbull, 2612},
    {"meshes/cow.off gh97", 0x3c039028c8e460a8ull, 0x3383b536e83f7dc2ull, 2612},
    {"meshes/cow.off endpoints", 0xf871ccd147f3e82cull, 0x780fd2226102bc52ull, 2612},
    {"meshes/cow.off endpoints memory-based", 0xb0bf8a796a9c468full, 0xb056ed5d728ef6c5ull, 2612},
    {"meshes/cow.off locked borders", 0x3c039028c8e460a8ull, 0x3383b536e83f7dc2ull, 2612},
    {"meshes/fandisk.off default", 0x82b576ac504ed8f8ull, 0xed697a60086164a5ull, 5826},
    {"meshes/fandisk.off memory-based", 0x1d350a6eebbd79caull, 0x96568d0f984a4cb2ull, 5826},
    {"meshes/fandisk.off no volume", 0x1798c4cc315b8207ull, 0xc588cd90d63d9fecull, 5826},
    {"meshes/fandisk.off gh97", 0x82b576ac504ed8f8ull, 0xed697a60086164a5ull, 5826},
    {"meshes/fandisk.off endpoints", 0x67ae3f42ecf2337eull, 0xb3d078a0508c62ceull, 5826},
    {"meshes/fandisk.off endpoints memory-based", 0x3ab8d182378605a0ull, 0x82f68b03064e96c4ull, 5826},
    {"meshes/fandisk.off locked borders", 0x82b576ac504ed8f8ull, 0xed697a60086164a5ull, 5826},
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
