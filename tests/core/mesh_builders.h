// Small meshes built in code for the core tests.
#pragma once

#include <cmath>
#include <vector>

#include "lodkit/wedge_mesh.h"

namespace lodkit::test {

// An indexed mesh owning its arrays, viewable as an IndexedMeshView.
struct OwnedMesh {
  std::vector<float> positions, attributes;
  std::vector<uint32_t> indices, materials;
  std::vector<uint8_t> locked;
  AttributeSchema schema;

  IndexedMeshView view() const {
    IndexedMeshView v;
    v.positions = positions.data();
    v.attributes = attributes.empty() ? nullptr : attributes.data();
    v.vertexCount = positions.size() / 3;
    v.indices = indices.data();
    v.indexCount = indices.size();
    v.faceMaterials = materials.empty() ? nullptr : materials.data();
    v.vertexLocked = locked.empty() ? nullptr : locked.data();
    v.schema = schema;
    return v;
  }
};

// An n × n grid of quads (2n² triangles) on [0,1]² in the z = 0 plane, with attribute(x, y) per vertex.
template <class Field>
OwnedMesh makeGrid(int n, uint32_t width, Field field) {
  OwnedMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = float(i) / float(n), y = float(j) / float(n);
      mesh.positions.insert(mesh.positions.end(), {x, y, 0.0f});
      std::vector<float> values(width);
      field(x, y, values.data());
      mesh.attributes.insert(mesh.attributes.end(), values.begin(), values.end());
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  return mesh;
}

// A UV sphere of radius r (closed, manifold) with outward normals as attributes when withNormals.
//        3
//       /|\          a closed tetrahedron: 4 vertices, 4 faces, outward orientation
//      / | \
//     0--|--2
//      \ | /
//        1
inline OwnedMesh makeTetrahedron() {
  OwnedMesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  mesh.indices = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
  return mesh;
}

inline OwnedMesh makeSphere(int stacks, int slices, float r, bool withNormals) {
  OwnedMesh mesh;
  const double pi = 3.14159265358979323846;
  auto add = [&](double x, double y, double z) {
    mesh.positions.insert(mesh.positions.end(), {float(r * x), float(r * y), float(r * z)});
    if (withNormals) mesh.attributes.insert(mesh.attributes.end(), {float(x), float(y), float(z)});
  };
  add(0, 0, 1);
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double theta = pi * i / stacks, phi = 2 * pi * j / slices;
      add(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  add(0, 0, -1);
  const uint32_t south = uint32_t(1 + (stacks - 1) * slices);
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) mesh.indices.insert(mesh.indices.end(), {0u, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  for (int j = 0; j < slices; ++j)
    mesh.indices.insert(mesh.indices.end(), {ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  if (withNormals) mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Normal, 3));
  return mesh;
}

// A fan of `faces` triangles around vertex 0 (a TRIANGLE_FAN, or an n-gon triangulated from one corner):
// its rim vertices 1 … faces + 1 on 0.9 of the unit circle, rippled in z; closed, the rim goes all the way
// round (faces rim vertices) and vertex 0 is interior.
inline OwnedMesh makeFan(uint32_t faces, bool closed) {
  OwnedMesh mesh;
  const double pi = 3.14159265358979323846;
  const uint32_t rim = closed ? faces : faces + 1;
  mesh.positions.insert(mesh.positions.end(), {0.0f, 0.0f, 0.0f});
  for (uint32_t i = 0; i < rim; ++i) {
    const double a = closed ? 2 * pi * i / rim : 1.8 * pi * i / (rim - 1);
    mesh.positions.insert(mesh.positions.end(),
                          {float(std::cos(a)), float(std::sin(a)), float(0.05 * std::sin(9 * a))});
  }
  for (uint32_t i = 0; i < faces; ++i) mesh.indices.insert(mesh.indices.end(), {0u, 1 + i, 1 + (i + 1) % rim});
  return mesh;
}

}  // namespace lodkit::test
