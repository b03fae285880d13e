// drop_in_figures.cpp — prints the drop-in parity figures (not a test): for each shared mesh and target
// ratio, triangles reached, reported result_error, measured rms and max distance (relative to the bbox
// diagonal) and the simplifier call's time, for Debian's meshopt_simplify 0.18, lodkit_simplify and
// lodkit_simplifyWithAttributes given normals.
//   usage: capi_drop_in_figures <mesh file>... [--samples N] [--normal-weight W]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "parity_support.h"

int main(int argc, char** argv) {
  using lodkit::test::Simplifier;
  size_t samples = 200000;
  float normalWeight = 1.0f;  // as drop_in_attributes.test.mjs and Godot
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
      samples = std::strtoul(argv[++i], nullptr, 10);
    } else if (std::strcmp(argv[i], "--normal-weight") == 0 && i + 1 < argc) {
      normalWeight = std::strtof(argv[++i], nullptr);
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s <mesh file>... [--samples N] [--normal-weight W]\n", argv[0]);
    return 2;
  }
  std::printf("%-22s %5s  %-40s %8s %10s %10s %10s %8s\n", "mesh", "ratio", "simplifier", "tris",
              "result_err", "rms/diag", "max/diag", "ms");
  for (const std::string& file : files) {
    lodkit::test::CallerMesh mesh;
    std::string error;
    if (!lodkit::test::loadCallerMesh(file, &mesh, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    for (double ratio : {0.5, 0.1, 0.02}) {
      size_t target = size_t(double(mesh.indices.size() / 3) * ratio) * 3;
      for (Simplifier simplifier :
           {Simplifier::MeshoptSimplify, Simplifier::LodkitSimplify, Simplifier::LodkitSimplifyWithAttributes,
            Simplifier::LodkitSimplifyWithNormals}) {
        lodkit::test::ParityRun run = runParity(mesh, simplifier, target, 1.0f, normalWeight, samples);
        double ms = run.simplifyMilliseconds;
        std::printf("%-22s %5.2f  %-40s %8zu %10.5f %10.6f %10.6f %8.0f%s\n", mesh.name.c_str(), ratio,
                    simplifierName(simplifier), run.triangles(), double(run.resultError), run.rmsDistance,
                    run.maxDistance, ms, run.valid ? "" : "  INVALID");
      }
    }
  }
  return 0;
}
