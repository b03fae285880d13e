// measure_timing — how long measureDeviation takes on million-face meshes (a program, not a test).
//
// Usage: measure_timing [OFF file, default ../shared/data/meshes/bunny00.off] [subdivisions, default 2]
//                       [samples, default 1000000] [runs, default 3]
// Subdivides the mesh 1 → 4 per level (bunny00: 75,408 → 1,206,528 faces at 2 levels), then times, for
// each of `runs` runs, two measurements and prints each run (wall-clock and process CPU seconds) and
// the medians:
//   fine vs 1 % LOD:   the subdivided mesh against meshoptimizer's simplification of it to 1 % of its
//                      faces (the shape of a real original-vs-LOD comparison);
//   fine vs displaced: the subdivided mesh against a copy moved by 0.01 % of the diagonal along its
//                      vertex normals (two million-face meshes, every query a true search).
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <utility>
#include <vector>

#include "lodkit/measure.h"
#include "mesh_files.h"
#include "test_meshes.h"

namespace {

// Midpoint subdivision: every triangle becomes four; edge midpoints are shared between neighbours.
lodkit::IndexedMesh subdivide(const lodkit::IndexedMesh& mesh) {
  lodkit::IndexedMesh fine;
  fine.positions = mesh.positions;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    const uint32_t index = static_cast<uint32_t>(fine.positions.size() / 3);
    for (int axis = 0; axis < 3; ++axis)
      fine.positions.push_back(0.5f * (mesh.positions[3 * a + axis] + mesh.positions[3 * b + axis]));
    midpoints.emplace(key, index);
    return index;
  };
  for (size_t face = 0; face < mesh.indices.size() / 3; ++face) {
    const uint32_t a = mesh.indices[3 * face], b = mesh.indices[3 * face + 1], c = mesh.indices[3 * face + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    fine.indices.insert(fine.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  return fine;
}

lodkit::IndexedMesh simplifyWithMeshoptimizer(const lodkit::IndexedMesh& mesh, double ratio) {
  lodkit::IndexedMesh lod = mesh;
  const size_t target = static_cast<size_t>(ratio * mesh.indices.size()) / 3 * 3;
  lod.indices.resize(meshopt_simplify(lod.indices.data(), mesh.indices.data(), mesh.indices.size(),
                                      mesh.positions.data(), mesh.vertexCount(), 3 * sizeof(float), target,
                                      1.0f));
  return lod;
}

lodkit::IndexedMesh displaceAlongNormals(const lodkit::IndexedMesh& mesh, double distance) {
  const std::vector<double> normals = lodkit::test::vertexNormals(mesh);
  lodkit::IndexedMesh displaced = mesh;
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    displaced.positions[i] += static_cast<float>(distance * normals[i]);
  return displaced;
}

struct Timing {
  double wallSeconds;
  double cpuSeconds;
};

Timing timeMeasure(const lodkit::IndexedMesh& a, const lodkit::IndexedMesh& b, size_t samples,
                   lodkit::MeasureResult* result) {
  lodkit::MeasureOptions options;
  options.samples = samples;
  const std::clock_t cpuStart = std::clock();
  const auto wallStart = std::chrono::steady_clock::now();
  *result = lodkit::measureDeviation(a, b, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return {wall, static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(LODKIT_SHARED_DATA) + "/meshes/bunny00.off";
  const int levels = argc > 2 ? std::atoi(argv[2]) : 2;
  const size_t samples = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1000000;
  const int runs = argc > 4 ? std::atoi(argv[4]) : 3;
  lodkit::IndexedMesh coarse;
  if (!lodkit::test::readOffFile(path, &coarse)) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  lodkit::IndexedMesh fine = coarse;
  for (int level = 0; level < levels; ++level) fine = subdivide(fine);
  lodkit::MeasureResult result;
  timeMeasure(fine, fine, 1, &result);
  const lodkit::IndexedMesh lod = simplifyWithMeshoptimizer(fine, 0.01);
  const lodkit::IndexedMesh displaced = displaceAlongNormals(fine, 1e-4 * result.diagonal);
  std::printf(
      "%s: %zu faces, subdivided %d times: %zu faces; 1 %% LOD %zu faces; %zu samples per direction\n",
      path.c_str(), coarse.indices.size() / 3, levels, fine.indices.size() / 3, lod.indices.size() / 3,
      samples);

  const std::pair<const char*, const lodkit::IndexedMesh*> cases[] = {{"fine vs 1 % LOD", &lod},
                                                                      {"fine vs displaced", &displaced}};
  for (const auto& [name, other] : cases) {
    std::vector<double> wall, cpu;
    for (int run = 0; run < runs; ++run) {
      const Timing timing = timeMeasure(fine, *other, samples, &result);
      if (!result.status.ok()) {
        std::fprintf(stderr, "%s\n", result.status.message.c_str());
        return 1;
      }
      wall.push_back(timing.wallSeconds);
      cpu.push_back(timing.cpuSeconds);
      std::printf("  %-17s run %d: %.3f s wall, %.3f s cpu  (rms %.6g, max %.6g, relative rms %.6g)\n", name,
                  run + 1, timing.wallSeconds, timing.cpuSeconds, result.rmsDistance, result.maxDistance,
                  result.relativeRmsDistance);
    }
    std::printf("  %-17s median of %d: %.3f s wall, %.3f s cpu\n", name, runs, median(wall), median(cpu));
  }
  return 0;
}
