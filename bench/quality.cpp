// quality — the section-7 measure of simplify()'s output on a fixed set of inputs and ratios, one line per
// case, so that two builds can be compared line by line (a change that alters output must not make these
// worse). A program, not a test.
//
//   build/native/bench/quality [--samples N] [--ratios R1,R2,...] [--jitter K] [--memory-based] [--endpoints]
//                              [--large] [FILE.off|.obj]...
//
// --large measures simplify_bench's 2 M-face colour grid and 1.2 M-face bumpy sphere instead (the region
// path of region_simplify.h) — with files, as well as them.
//
// Simplification is chaotic where many collapses cost (nearly) the same — symmetric tessellations, planar
// CAD faces: a roundoff-level change reorders ties and moves a single run's rms by several per cent
// either way. --jitter K runs each case K times with the input positions moved by up to 1e-6 of the
// bounding box (seeds 1..K) and prints the mean rms and its spread (max/min − 1): two builds differ
// where their means differ by more than the spread.
//
// Default inputs: the generated colour grid (101 × 101) and bumpy sphere with normals, and, when present,
// tests/data or ../shared/data meshes: bunny00 (+ smooth normals), cow, fandisk, pirate (UVs + normals),
// mesh_with_border. Ratios 0.25, 0.1, 0.02. Figures: geometric rms relative to the bounding-box diagonal,
// then each attribute group's rms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "jitter.h"
#include "lodkit/measure.h"
#include "lodkit/simplify.h"

using namespace lodkit;

namespace {

bool findMesh(const std::string& name, bench::Mesh* mesh) {
  for (const char* root : {"tests/data/meshes/", "../shared/data/meshes/"})
    if (std::filesystem::exists(root + name)) return bench::readMeshFile(root + name, mesh);
  return false;
}

IndexedMesh indexedOf(const bench::Mesh& mesh) {
  IndexedMesh out;
  out.schema = mesh.schema;
  out.positions = mesh.positions;
  out.attributes = mesh.attributes;
  out.indices = mesh.indices;
  return out;
}

// The mesh with every position moved by up to 1e-6 of its largest extent (jitter.h).
bench::Mesh jittered(const bench::Mesh& mesh, uint64_t seed) {
  bench::Mesh out = mesh;
  test::jitterPositions(&out.positions, seed);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  size_t samples = 200000;
  std::vector<double> ratios = {0.25, 0.1, 0.02};
  int jitter = 0;
  SimplifyOptions base;
  std::vector<bench::Mesh> meshes;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--samples" && i + 1 < argc)
      samples = size_t(std::atol(argv[++i]));
    else if (arg == "--ratios" && i + 1 < argc) {
      ratios.clear();
      for (char* token = std::strtok(argv[++i], ","); token; token = std::strtok(nullptr, ","))
        ratios.push_back(std::atof(token));
    } else if (arg == "--jitter" && i + 1 < argc)
      jitter = std::max(0, std::atoi(argv[++i]));
    else if (arg == "--large") {
      meshes.push_back(bench::colourGrid(1001));
      meshes.push_back(bench::bumpySphere(700, 858));
    } else if (arg == "--memory-based")
      base.memoryless = false;
    else if (arg == "--endpoints")
      base.placement = Placement::Endpoints;
    else if (!arg.empty() && arg[0] != '-')
      files.push_back(arg);
    else {
      std::fprintf(stderr, "quality: unknown option %s\n", arg.c_str());
      return 1;
    }
  }
  if (files.empty() && meshes.empty()) {
    meshes.push_back(bench::colourGrid(101));
    meshes.push_back(bench::bumpySphere(60, 80));
    bench::Mesh mesh;
    if (findMesh("bunny00.off", &mesh)) {
      meshes.push_back(mesh);
      bench::addSmoothNormals(&mesh);
      meshes.push_back(mesh);
    }
    for (const char* name : {"cow.off", "fandisk.off", "pirate.obj", "mesh_with_border.off"})
      if (findMesh(name, &mesh)) meshes.push_back(mesh);
  }
  for (const std::string& file : files) {
    bench::Mesh mesh;
    if (!bench::readMeshFile(file, &mesh)) {
      std::fprintf(stderr, "quality: cannot read %s\n", file.c_str());
      return 1;
    }
    meshes.push_back(mesh);
  }
  MeasureOptions measure;
  measure.samples = samples;
  std::printf("| input | ratio | faces | geometric rms | attribute rms |%s\n|---|---|---|---|---|%s\n",
              jitter ? " spread |" : "", jitter ? "---|" : "");
  for (const bench::Mesh& mesh : meshes) {
    const IndexedMesh original = indexedOf(mesh);
    for (double ratio : ratios) {
      std::vector<double> sum, low, high;
      size_t faces = 0;
      const int runs = std::max(1, jitter);
      for (int run = 0; run < runs; ++run) {
        const bench::Mesh input = jitter ? jittered(mesh, uint64_t(run + 1)) : mesh;
        WedgeMesh wedges;
        if (!buildWedgeMesh(bench::viewOf(input), {}, &wedges, nullptr).ok()) return 1;
        SimplifyOptions options = base;
        options.targetRatio = ratio;
        faces = simplify(&wedges, options).finalFaces;
        IndexedMesh simplified;
        toIndexedMesh(wedges, &simplified);
        const MeasureResult m = measureDeviation(original, simplified, measure);
        std::vector<double> figures = {m.relativeRmsDistance};
        for (const AttributeDeviation& a : m.attributes) figures.push_back(a.rms);
        if (sum.empty()) sum.assign(figures.size(), 0.0), low = high = figures;
        for (size_t k = 0; k < figures.size(); ++k) {
          sum[k] += figures[k] / runs;
          low[k] = std::min(low[k], figures[k]);
          high[k] = std::max(high[k], figures[k]);
        }
      }
      std::printf("| %s | %.3f | %zu | %.4e |", mesh.name.c_str(), ratio, faces, sum[0]);
      const AttributeSchema& schema = mesh.schema;
      for (size_t g = 0; g < schema.groups.size(); ++g)
        std::printf(" %s %.4e", attributeKindName(schema.groups[g].kind), sum[g + 1]);
      std::printf(" |");
      if (jitter) {
        double spread = 0.0;
        for (size_t k = 0; k < sum.size(); ++k)
          if (low[k] > 0.0) spread = std::max(spread, high[k] / low[k] - 1.0);
        std::printf(" %.3f |", spread);
      }
      std::printf("\n");
    }
  }
  return 0;
}
