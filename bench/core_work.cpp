// core_work — one simplification, shaped for instruction counting (bench/instructions.sh runs it under
// callgrind and collects only inside runLodkit / runMeshopt). A program, not a test.
//
//   build/native/bench/core_work [--ratio R] [--normals] [--memory-based] [--meshopt] (--grid N |
//   --fan N | FILE.off|.obj)
//
// runLodkit is what a caller of the core pays: buildWedgeMesh + simplify + toIndexedMesh. --normals
// replaces the mesh's attributes by smooth vertex normals; --grid N is simplify_bench's colour grid of
// N × N vertices, --fan N a fan of N faces around one vertex (bench/valence_scaling.sh); --threads N is SimplifyOptions::threads (default 1: instruction counts are per core).
// Prints the faces reached and the counters the figures are divided by.
#include <meshoptimizer.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_meshes.h"
#include "lodkit/simplify.h"

using namespace lodkit;

namespace {

struct Outcome {
  size_t faces = 0, collapses = 0, evaluations = 0, lowerBounds = 0;
};

__attribute__((noinline)) Outcome runLodkit(const bench::Mesh& mesh, double ratio, bool memoryless,
                                            unsigned threads) {
  WedgeMesh wedges;
  if (!buildWedgeMesh(bench::viewOf(mesh), {}, &wedges, nullptr).ok()) std::abort();
  SimplifyOptions options;
  options.targetRatio = ratio;
  options.memoryless = memoryless;
  options.threads = threads;
  const SimplifyResult result = simplify(&wedges, options);
  IndexedMesh out;
  toIndexedMesh(wedges, &out);
  return {result.finalFaces, result.collapses, result.evaluations, result.lowerBounds};
}

__attribute__((noinline)) Outcome runMeshopt(const bench::Mesh& mesh, double ratio) {
  std::vector<uint32_t> out(mesh.indices.size());
  const size_t target = size_t(ratio * double(mesh.faces()) + 0.5);
  const size_t indices =
      meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(), mesh.positions.data(),
                       mesh.positions.size() / 3, 12, 3 * target, 1.0f, 0, nullptr);
  return {indices / 3, 0, 0};
}

}  // namespace

int main(int argc, char** argv) {
  double ratio = 0.1;
  bool normals = false, memoryless = true, meshopt = false;
  int grid = 0, fan = 0;
  unsigned threads = 1;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--ratio" && i + 1 < argc)
      ratio = std::atof(argv[++i]);
    else if (arg == "--grid" && i + 1 < argc)
      grid = std::atoi(argv[++i]);
    else if (arg == "--fan" && i + 1 < argc)
      fan = std::atoi(argv[++i]);
    else if (arg == "--normals")
      normals = true;
    else if (arg == "--threads" && i + 1 < argc)
      threads = unsigned(std::atoi(argv[++i]));
    else if (arg == "--memory-based")
      memoryless = false;
    else if (arg == "--meshopt")
      meshopt = true;
    else if (!arg.empty() && arg[0] != '-')
      path = arg;
    else {
      std::fprintf(stderr, "core_work: unknown option %s\n", arg.c_str());
      return 1;
    }
  }
  bench::Mesh mesh;
  if (grid >= 3)
    mesh = bench::colourGrid(grid);
  else if (fan >= 1)
    mesh = bench::fan(fan);
  else if (path.empty() || !bench::readMeshFile(path, &mesh)) {
    std::fprintf(stderr, "core_work: give --grid N (N >= 3), --fan N (N >= 1) or a readable mesh file\n");
    return 1;
  }
  if (normals) bench::addSmoothNormals(&mesh);
  const Outcome outcome = meshopt ? runMeshopt(mesh, ratio) : runLodkit(mesh, ratio, memoryless, threads);
  std::printf("input_faces %zu\nfaces %zu\ncollapses %zu\nevaluations %zu\nlower_bounds %zu\n", mesh.faces(),
              outcome.faces, outcome.collapses, outcome.evaluations, outcome.lowerBounds);
  return 0;
}
