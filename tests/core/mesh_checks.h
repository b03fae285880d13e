// Whole-mesh checks shared by the core's property tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::test {

struct Topology {
  size_t boundaryEdges = 0;
  size_t nonManifoldEdges = 0;
  size_t foldedPairs = 0;  // adjacent faces whose normals are opposed (dot < −0.9): a fold
};

// Topology of a wedge mesh with positions welded (wedges of a vertex count as one): a seam that opened
// would show up as new boundary edges.
inline Topology topologyOf(const WedgeMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edges;
  for (uint32_t f = 0; f < mesh.faceCount(); ++f)
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = mesh.cornerVertex(3 * f + k), b = mesh.cornerVertex(3 * f + (k + 1) % 3);
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  auto normal = [&](uint32_t f, double* n) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh.positions[3 * size_t(mesh.cornerVertex(3 * f + k))];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    n[0] = u[1] * v[2] - u[2] * v[1], n[1] = u[2] * v[0] - u[0] * v[2], n[2] = u[0] * v[1] - u[1] * v[0];
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) n[k] /= length;
  };
  Topology topology;
  for (const auto& [edge, faces] : edges) {
    if (faces.size() == 1) ++topology.boundaryEdges;
    if (faces.size() > 2) ++topology.nonManifoldEdges;
    if (faces.size() == 2) {
      double n0[3], n1[3];
      normal(faces[0], n0);
      normal(faces[1], n1);
      if (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < -0.9) ++topology.foldedPairs;
    }
  }
  return topology;
}

}  // namespace lodkit::test
