// Golden collapse traces: the exact sequence of collapses (endpoints, kept endpoint, cost and new position,
// bit for bit) and the exact output bytes of simplify() on a few meshes under every scheme. A change that
// claims to leave the output unchanged proves it here; one that means to change it re-blesses the table
// (LODKIT_BLESS=1 build/native/tests/core/core_tests -tc='golden*' prints the new rows) and says in its
// commit message which rows changed and why. Along the way the whole structure is validated
// (validation.h) every collapse on small meshes, every faces/400 collapses on larger ones.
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
    {"sphere+normals default", 0x53ba13cbe3f912beull, 0x8f2c1881a27edc46ull, 324},
    {"sphere+normals memory-based", 0x417ade089df6c876ull, 0x4ae97543635dde20ull, 324},
    {"sphere+normals no volume", 0x5662c85599070660ull, 0x83b47eeabaaab594ull, 324},
    {"sphere+normals gh97", 0x949a44604e29cf90ull, 0x7eb32329af1520e5ull, 324},
    {"sphere+normals gh98", 0xe15b60e5575306daull, 0xa94869d40c08f59eull, 324},
    {"sphere+normals gh98 memory-based", 0xca6e35a685054c9dull, 0x65b517d32317bf63ull, 324},
    {"sphere+normals endpoints", 0xa245f009a99cfa24ull, 0xe99023ce58f6a08aull, 324},
    {"sphere+normals endpoints memory-based", 0x7cd392363f331a27ull, 0xb82a30886bf18affull, 324},
    {"sphere+normals locked borders", 0x53ba13cbe3f912beull, 0x8f2c1881a27edc46ull, 324},
    {"colour grid default", 0x8b7c5366a5c0d7e1ull, 0x5a82a2cedd0f098full, 553},
    {"colour grid memory-based", 0xbbc69cb4070f31cbull, 0xbc925c200223b3b7ull, 555},
    {"colour grid no volume", 0x8b7c5366a5c0d7e1ull, 0x5a82a2cedd0f098full, 553},
    {"colour grid gh97", 0x009041d873375b62ull, 0x8ca125375befdc86ull, 551},
    {"colour grid gh98", 0x25f4a983c22db27eull, 0x3607a70d987cfdcaull, 553},
    {"colour grid gh98 memory-based", 0x75fa5e9267c245ddull, 0x6949d567386a550eull, 555},
    {"colour grid endpoints", 0x9ab943502a18f053ull, 0x78c90ff7b161f430ull, 553},
    {"colour grid endpoints memory-based", 0x1f831cc23fade944ull, 0x0612df5a77b563c6ull, 554},
    {"colour grid locked borders", 0xf38915681261759dull, 0x9b944d79a011cdd0ull, 519},
    {"meshes/pirate.obj default", 0x0100e82df8980de0ull, 0x999fb7da7d152d63ull, 2341},
    {"meshes/pirate.obj memory-based", 0x14b2b7b783f5c805ull, 0x30118f40a61a7ec9ull, 2346},
    {"meshes/pirate.obj no volume", 0xdc4fafcbc8a5b2edull, 0xd407d00f9a7443aaull, 2345},
    {"meshes/pirate.obj gh97", 0x95201351ebe1a157ull, 0x257878ed9bbbce5aull, 2342},
    {"meshes/pirate.obj gh98", 0x82d33c26521f6c0aull, 0x2c975555ce181229ull, 2342},
    {"meshes/pirate.obj gh98 memory-based", 0x8f61761e4c9245c3ull, 0x3c5e931c06f39495ull, 2345},
    {"meshes/pirate.obj endpoints", 0xe7eafcf5a96d9a6aull, 0xbb5ff290b6b655efull, 2356},
    {"meshes/pirate.obj endpoints memory-based", 0xf7c9ad5e0947100bull, 0x2199dc35149b77ccull, 2357},
    {"meshes/pirate.obj locked borders", 0x0512a7fce7b48012ull, 0xe8a1605c7c116584ull, 2233},
    {"meshes/mesh_with_border.off default", 0x2c57dc45335a2a3dull, 0x9f171e5812cf6e2full, 487},
    {"meshes/mesh_with_border.off memory-based", 0x234e353054c3e3e3ull, 0x65875dca8ce13466ull, 487},
    {"meshes/mesh_with_border.off no volume", 0x4b33376ad893cf55ull, 0xc9ab77085dea91ccull, 487},
    {"meshes/mesh_with_border.off gh97", 0x2c57dc45335a2a3dull, 0x9f171e5812cf6e2full, 487},
    {"meshes/mesh_with_border.off endpoints", 0x150bf6e1cea53e43ull, 0x2b13b510d4cc53dbull, 486},
    {"meshes/mesh_with_border.off endpoints memory-based", 0xc0d4dcd20b51e04full, 0xe4dc457d80ed7572ull, 486},
    {"meshes/mesh_with_border.off locked borders", 0x8f67766ea173f82dull, 0xf687a314d5e92b86ull, 457},
    {"meshes/cow.off default", 0x61f90fb4d1723a8cull, 0x97258b0935e3afb1ull, 2612},
    {"meshes/cow.off memory-based", 0x6cde215ea7730fe3ull, 0x118bada7fd97a121ull, 2612},
    {"meshes/cow.off no volume", 0xf1c5e1a410df9bbcull, 0x15cc5049755e4b3aull, 2612},
    {"meshes/cow.off gh97", 0x61f90fb4d1723a8cull, 0x97258b0935e3afb1ull, 2612},
    {"meshes/cow.off endpoints", 0x3122b7455ff3dc56ull, 0x6b8cb4c6a51a72dbull, 2612},
    {"meshes/cow.off endpoints memory-based", 0xeb40039ae500c97dull, 0x5ede4f0a88f498fbull, 2612},
    {"meshes/cow.off locked borders", 0x61f90fb4d1723a8cull, 0x97258b0935e3afb1ull, 2612},
    {"meshes/fandisk.off default", 0x3f051cd2804be14full, 0x99dbda9869e11c56ull, 5826},
    {"meshes/fandisk.off memory-based", 0xb679a6cca6816a78ull, 0xb76c0fa40c285ac8ull, 5826},
    {"meshes/fandisk.off no volume", 0x6efda771e29531faull, 0x03c96c19ca524e64ull, 5826},
    {"meshes/fandisk.off gh97", 0x3f051cd2804be14full, 0x99dbda9869e11c56ull, 5826},
    {"meshes/fandisk.off endpoints", 0x9ca0ebc5fd13808cull, 0x9c3864037ff206ccull, 5826},
    {"meshes/fandisk.off endpoints memory-based", 0x4a38033267e1e0d0ull, 0x82d454b4a749effdull, 5826},
    {"meshes/fandisk.off locked borders", 0x3f051cd2804be14full, 0x99dbda9869e11c56ull, 5826},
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
  CHECK(result.collapses == golden->collapses);
  CHECK(trace.value == golden->trace);
  CHECK(output.value == golden->output);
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
