// Inputs for the benchmark programs: generated meshes (so they run on a fresh clone) and real ones read
// through the test readers. Shared by simplify_bench and core_work.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lodkit/wedge_mesh.h"
#include "mesh_files.h"

namespace lodkit::bench {

struct Mesh {
  std::string name;
  std::vector<float> positions, attributes;
  std::vector<uint32_t> indices;
  AttributeSchema schema;
  size_t faces() const { return indices.size() / 3; }
};

inline Mesh colourGrid(int n) {  // n × n vertices
  Mesh mesh;
  mesh.name = "colour grid " + std::to_string(n) + "x" + std::to_string(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = float(i) / float(n - 1), y = float(j) / float(n - 1);
      mesh.positions.insert(mesh.positions.end(), {x, y, 0.0f});
      mesh.attributes.insert(mesh.attributes.end(), {0.5f + 0.5f * std::sin(9.0f * x) * std::cos(7.0f * y),
                                                     0.5f + 0.5f * std::sin(13.0f * x * y), x * y});
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 3));
  return mesh;
}

// A TRIANGLE_FAN of `faces` triangles (an n-gon triangulated from one corner): vertex 0 has valence
// `faces`, the rim lies on 0.9 of the unit circle, rippled in z.
inline Mesh fan(int faces) {
  Mesh mesh;
  mesh.name = "fan of " + std::to_string(faces);
  const double pi = 3.14159265358979323846;
  mesh.positions = {0.0f, 0.0f, 0.0f};
  for (int i = 0; i <= faces; ++i) {
    const double a = 1.8 * pi * i / faces;
    mesh.positions.insert(mesh.positions.end(),
                          {float(std::cos(a)), float(std::sin(a)), float(0.05 * std::sin(9 * a))});
  }
  for (int i = 0; i < faces; ++i) mesh.indices.insert(mesh.indices.end(), {0u, uint32_t(1 + i), uint32_t(2 + i)});
  return mesh;
}

inline Mesh bumpySphere(int stacks, int slices) {
  Mesh mesh;
  mesh.name = "closed bumpy sphere";
  const double pi = 3.14159265358979323846;
  auto radius = [](double theta, double phi) { return 1.0 + 0.05 * std::sin(8 * theta) * std::cos(6 * phi); };
  auto add = [&](double theta, double phi) {
    const double r = radius(theta, phi);
    const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi),
                 z = std::cos(theta);
    mesh.positions.insert(mesh.positions.end(), {float(r * x), float(r * y), float(r * z)});
    mesh.attributes.insert(mesh.attributes.end(), {float(x), float(y), float(z)});
  };
  add(0, 0);
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) add(pi * i / stacks, 2 * pi * j / slices);
  add(pi, 0);
  const uint32_t south = uint32_t(1 + (stacks - 1) * slices);
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) mesh.indices.insert(mesh.indices.end(), {0u, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j)
      mesh.indices.insert(mesh.indices.end(), {ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j),
                                               ring(i + 1, j + 1), ring(i, j + 1)});
  for (int j = 0; j < slices; ++j)
    mesh.indices.insert(mesh.indices.end(), {ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  mesh.schema.groups.push_back(makeAttributeGroup(AttributeKind::Normal, 3));
  return mesh;
}

// A real mesh through the test readers (OFF, or OBJ with its colours / UVs / normals).
inline bool readMeshFile(const std::string& path, Mesh* mesh) {
  IndexedMesh read;
  const bool obj = path.size() > 4 && path.compare(path.size() - 4, 4, ".obj") == 0;
  if (!(obj ? test::readObjFile(path, &read) : test::readOffFile(path, &read))) return false;
  mesh->name = path.substr(path.find_last_of('/') + 1);
  mesh->positions = std::move(read.positions);
  mesh->attributes = std::move(read.attributes);
  mesh->indices = std::move(read.indices);
  mesh->schema = read.schema;
  return true;
}

// Smooth area-weighted vertex normals as the mesh's only attribute group (one wedge per vertex), for
// "mesh + normals" figures on meshes that have none.
inline void addSmoothNormals(Mesh* mesh) {
  const size_t n = mesh->positions.size() / 3;
  std::vector<double> normals(3 * n, 0.0);
  for (size_t f = 0; f + 2 < mesh->indices.size(); f += 3) {
    const uint32_t* t = &mesh->indices[f];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = double(mesh->positions[3 * t[1] + k]) - mesh->positions[3 * t[0] + k];
      e2[k] = double(mesh->positions[3 * t[2] + k]) - mesh->positions[3 * t[0] + k];
    }
    const double cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                             e1[0] * e2[1] - e1[1] * e2[0]};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) normals[3 * t[c] + k] += cross[k];
  }
  mesh->attributes.assign(3 * n, 0.0f);
  for (size_t v = 0; v < n; ++v) {
    const double length =
        std::sqrt(normals[3 * v] * normals[3 * v] + normals[3 * v + 1] * normals[3 * v + 1] +
                  normals[3 * v + 2] * normals[3 * v + 2]);
    for (int k = 0; k < 3; ++k)
      mesh->attributes[3 * v + k] = length > 0.0 ? float(normals[3 * v + k] / length) : 0.0f;
  }
  mesh->schema.groups = {makeAttributeGroup(AttributeKind::Normal, 3)};
  mesh->name += " + normals";
}

// The borrowed view buildWedgeMesh takes.
inline IndexedMeshView viewOf(const Mesh& mesh) {
  IndexedMeshView view;
  view.positions = mesh.positions.data();
  view.attributes = mesh.attributes.empty() ? nullptr : mesh.attributes.data();
  view.vertexCount = mesh.positions.size() / 3;
  view.indices = mesh.indices.data();
  view.indexCount = mesh.indices.size();
  view.schema = mesh.schema;
  return view;
}

}  // namespace lodkit::bench
