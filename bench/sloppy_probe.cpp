// sloppy_probe MESH.off RATIO TARGET_ERROR OUT.obj — one meshopt_simplifySloppy call (meshoptimizer
// 0.18's signature) to RATIO of the faces, written as OBJ for `lodkit measure`; prints the triangle
// count, result_error and the median time of 5 calls. Built twice (bench/CMakeLists.txt): against
// Debian's meshoptimizer and against lodkit_meshopt_0_18; bench/sloppy_probe.sh compares the two.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "mesh_files.h"

extern "C" size_t meshopt_simplifySloppy(unsigned int* destination, const unsigned int* indices,
                                         size_t index_count, const float* vertex_positions,
                                         size_t vertex_count, size_t vertex_positions_stride,
                                         size_t target_index_count, float target_error, float* result_error);

int main(int argc, char** argv) {
  lodkit::IndexedMesh mesh;
  if (argc != 5 || !lodkit::test::readOffFile(argv[1], &mesh)) {
    std::fprintf(stderr, "usage: sloppy_probe MESH.off RATIO TARGET_ERROR OUT.obj\n");
    return 2;
  }
  const size_t target = size_t(double(mesh.indices.size() / 3) * std::atof(argv[2])) * 3;
  std::vector<unsigned int> output(mesh.indices.size());
  size_t count = 0;
  float error = 0.0f;
  std::vector<double> seconds;
  for (int run = 0; run < 5; ++run) {
    const auto start = std::chrono::steady_clock::now();
    count =
        meshopt_simplifySloppy(output.data(), mesh.indices.data(), mesh.indices.size(), mesh.positions.data(),
                               mesh.vertexCount(), 12, target, float(std::atof(argv[3])), &error);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  FILE* out = std::fopen(argv[4], "w");
  if (out == nullptr) return 1;
  for (size_t v = 0; v < mesh.vertexCount(); ++v)
    std::fprintf(out, "v %.9g %.9g %.9g\n", mesh.positions[3 * v], mesh.positions[3 * v + 1],
                 mesh.positions[3 * v + 2]);
  for (size_t i = 0; i < count; i += 3)
    std::fprintf(out, "f %u %u %u\n", output[i] + 1, output[i + 1] + 1, output[i + 2] + 1);
  std::fclose(out);
  std::printf("%zu %g %.6f\n", count / 3, double(error), seconds[2]);
  return 0;
}
