// test_meshes.h — small mesh helpers shared by the measure tests and the timing program.
#pragma once

#include <cmath>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::test {

// Area-weighted vertex normals (the sum of the face cross products at each vertex, normalized).
inline std::vector<double> vertexNormals(const IndexedMesh& mesh) {
  std::vector<double> normals(mesh.positions.size(), 0.0);
  for (size_t face = 0; face < mesh.indices.size() / 3; ++face) {
    const float* a = &mesh.positions[3 * mesh.indices[3 * face]];
    const float* b = &mesh.positions[3 * mesh.indices[3 * face + 1]];
    const float* c = &mesh.positions[3 * mesh.indices[3 * face + 2]];
    const double ab[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double ac[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    const double n[3] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
                         ab[0] * ac[1] - ab[1] * ac[0]};
    for (int corner = 0; corner < 3; ++corner)
      for (int axis = 0; axis < 3; ++axis) normals[3 * mesh.indices[3 * face + corner] + axis] += n[axis];
  }
  for (size_t vertex = 0; vertex < normals.size() / 3; ++vertex) {
    double* n = &normals[3 * vertex];
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (length > 0.0)
      for (int axis = 0; axis < 3; ++axis) n[axis] /= length;
  }
  return normals;
}

}  // namespace lodkit::test
