// measure_timing — how long measureDeviation takes on million-face meshes (a program, not a test).
//
// Usage: measure_timing [OFF file, default ../shared/data/meshes/bunny00.off] [subdivisions, default 2]
//                       [samples, default 1000000] [runs, default 3]
// Subdivides the mesh 1 → 4 per level (bunny00: 75,408 → 1,206,528 faces at 2 levels), then times, for
// each of `runs` runs, two measurements and prints each and the median:
//   fine vs coarse: the subdivided mesh against the original (the usual original-vs-LOD shape);
//   fine vs fine:   the subdivided mesh against a copy displaced by 0.1 % of the diagonal along z.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

#include "lodkit/measure.h"
#include "off_reader.h"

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

double timeMeasure(const lodkit::IndexedMesh& a, const lodkit::IndexedMesh& b, size_t samples,
                   lodkit::MeasureResult* result) {
  lodkit::MeasureOptions options;
  options.samples = samples;
  const auto start = std::chrono::steady_clock::now();
  *result = lodkit::measureDeviation(a, b, options);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(LODKIT_SHARED_DATA) + "/meshes/bunny00.off";
  const int levels = argc > 2 ? std::atoi(argv[2]) : 2;
  const size_t samples = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1000000;
  const int runs = argc > 4 ? std::atoi(argv[4]) : 3;
  lodkit::IndexedMesh coarse;
  if (!lodkit::test::readOff(path, &coarse)) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  lodkit::IndexedMesh fine = coarse;
  for (int level = 0; level < levels; ++level) fine = subdivide(fine);
  lodkit::IndexedMesh displaced = fine;
  lodkit::MeasureResult result;
  timeMeasure(fine, fine, 1, &result);
  for (size_t vertex = 0; vertex < displaced.vertexCount(); ++vertex)
    displaced.positions[3 * vertex + 2] += static_cast<float>(1e-3 * result.diagonal);
  std::printf("%s: %zu faces, subdivided %d times: %zu faces; %zu samples per direction\n", path.c_str(),
              coarse.indices.size() / 3, levels, fine.indices.size() / 3, samples);

  const std::pair<const char*, const lodkit::IndexedMesh*> cases[] = {{"fine vs coarse", &coarse},
                                                                      {"fine vs fine", &displaced}};
  for (const auto& [name, other] : cases) {
    std::vector<double> seconds;
    for (int run = 0; run < runs; ++run) {
      seconds.push_back(timeMeasure(fine, *other, samples, &result));
      if (!result.status.ok()) {
        std::fprintf(stderr, "%s\n", result.status.message.c_str());
        return 1;
      }
      std::printf("  %-15s run %d: %.3f s  (rms %.6g, max %.6g, relative rms %.6g)\n", name, run + 1,
                  seconds.back(), result.rmsDistance, result.maxDistance, result.relativeRmsDistance);
    }
    std::sort(seconds.begin(), seconds.end());
    std::printf("  %-15s median of %d: %.3f s\n", name, runs, seconds[seconds.size() / 2]);
  }
  return 0;
}
