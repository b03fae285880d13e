// quality — the section-7 measure of simplify()'s output on a fixed set of inputs and ratios, one line per
// case, so that two builds can be compared line by line (a change that alters output must not make these
// worse). A program, not a test.
//
//   build/native/bench/quality [--samples N] [--ratios R1,R2,...] [--memory-based] [--endpoints]
//   [FILE.off|.obj]...
//
// Default inputs: the generated colour grid (101 × 101) and bumpy sphere with normals, and, when present,
// tests/data or ../shared/data meshes: bunny00 (+ smooth normals), cow, fandisk, pirate (UVs + normals),
// mesh_with_border. Ratios 0.25, 0.1, 0.02. Figures: geometric rms relative to the bounding-box diagonal,
// then each attribute group's rms.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_meshes.h"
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

}  // namespace

int main(int argc, char** argv) {
  size_t samples = 200000;
  std::vector<double> ratios = {0.25, 0.1, 0.02};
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
  if (files.empty()) {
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
  std::printf("| input | ratio | faces | geometric rms | attribute rms |\n|---|---|---|---|---|\n");
  for (const bench::Mesh& mesh : meshes) {
    const IndexedMesh original = indexedOf(mesh);
    for (double ratio : ratios) {
      WedgeMesh wedges;
      if (!buildWedgeMesh(bench::viewOf(mesh), {}, &wedges, nullptr).ok()) return 1;
      SimplifyOptions options = base;
      options.targetRatio = ratio;
      const SimplifyResult result = simplify(&wedges, options);
      IndexedMesh simplified;
      toIndexedMesh(wedges, &simplified);
      const MeasureResult m = measureDeviation(original, simplified, measure);
      std::printf("| %s | %.2f | %zu | %.4e |", mesh.name.c_str(), ratio, result.finalFaces,
                  m.relativeRmsDistance);
      for (const AttributeDeviation& a : m.attributes)
        std::printf(" %s %.4e", attributeKindName(a.kind), a.rms);
      std::printf(" |\n");
    }
  }
  return 0;
}
