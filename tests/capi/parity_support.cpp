#include "parity_support.h"

#include <meshoptimizer.h>

#include <chrono>
#include <cmath>

#include "lodkit.h"
#include "lodkit/asset.h"
#include "lodkit/measure.h"

namespace lodkit::test {

bool loadCallerMesh(const std::string& path, CallerMesh* mesh, std::string* error) {
  Asset asset;
  Status status = readAssetFile(path, &asset);
  if (!status.ok()) {
    *error = status.message;
    return false;
  }
  for (const Mesh& candidate : asset.meshes) {
    for (const Primitive& primitive : candidate.primitives) {
      if (primitive.kind != PrimitiveKind::Triangles || primitive.indices.empty()) continue;
      mesh->name = path.substr(path.find_last_of('/') + 1);
      mesh->positions = primitive.positions;
      mesh->indices.assign(primitive.indices.begin(), primitive.indices.end());
      // Area-weighted vertex normals: the cross product of two edges is twice the area times the normal.
      mesh->normals.assign(mesh->positions.size(), 0.0f);
      for (size_t f = 0; f + 2 < mesh->indices.size(); f += 3) {
        const float* a = &mesh->positions[3 * mesh->indices[f]];
        const float* b = &mesh->positions[3 * mesh->indices[f + 1]];
        const float* c = &mesh->positions[3 * mesh->indices[f + 2]];
        float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        for (int corner = 0; corner < 3; ++corner) {
          for (int axis = 0; axis < 3; ++axis) mesh->normals[3 * mesh->indices[f + corner] + axis] += n[axis];
        }
      }
      for (size_t v = 0; v < mesh->vertexCount(); ++v) {
        float* n = &mesh->normals[3 * v];
        float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int axis = 0; axis < 3; ++axis) n[axis] = length > 0.0f ? n[axis] / length : 0.0f;
      }
      return true;
    }
  }
  *error = path + ": no triangle primitive";
  return false;
}

const char* simplifierName(Simplifier simplifier) {
  auto start = std::chrono::steady_clock::now();
  switch (simplifier) {
    case Simplifier::MeshoptSimplify:
      return "meshopt_simplify 0.18";
    case Simplifier::LodkitSimplify:
      return "lodkit_simplify";
    case Simplifier::LodkitSimplifyWithAttributes:
      return "lodkit_simplifyWithAttributes(none)";
    case Simplifier::LodkitSimplifyWithNormals:
      return "lodkit_simplifyWithAttributes(normals)";
  }
  return "?";
}

ParityRun runParity(const CallerMesh& mesh, Simplifier simplifier, size_t targetIndexCount, float targetError,
                    float normalWeight, size_t samples) {
  ParityRun run;
  run.indices.resize(mesh.indices.size());
  size_t count = 0;
  const float weights[3] = {normalWeight, normalWeight, normalWeight};
  auto start = std::chrono::steady_clock::now();
  switch (simplifier) {
    case Simplifier::MeshoptSimplify:
      count = meshopt_simplify(run.indices.data(), mesh.indices.data(), mesh.indices.size(),
                               mesh.positions.data(), mesh.vertexCount(), 12, targetIndexCount, targetError,
                               0, &run.resultError);
      break;
    case Simplifier::LodkitSimplify:
      count =
          lodkit_simplify(run.indices.data(), mesh.indices.data(), mesh.indices.size(), mesh.positions.data(),
                          mesh.vertexCount(), 12, targetIndexCount, targetError, 0, &run.resultError);
      break;
    case Simplifier::LodkitSimplifyWithAttributes:
      count =
          lodkit_simplifyWithAttributes(run.indices.data(), mesh.indices.data(), mesh.indices.size(),
                                        mesh.positions.data(), mesh.vertexCount(), 12, nullptr, 0, nullptr, 0,
                                        nullptr, targetIndexCount, targetError, 0, &run.resultError);
      break;
    case Simplifier::LodkitSimplifyWithNormals:
      count = lodkit_simplifyWithAttributes(run.indices.data(), mesh.indices.data(), mesh.indices.size(),
                                            mesh.positions.data(), mesh.vertexCount(), 12,
                                            mesh.normals.data(), 12, weights, 3, nullptr, targetIndexCount,
                                            targetError, 0, &run.resultError);
      break;
  }
  run.simplifyMilliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  run.indices.resize(count);
  run.valid = count % 3 == 0;
  for (size_t f = 0; run.valid && f < count; f += 3) {
    const unsigned int* t = &run.indices[f];
    run.valid = t[0] < mesh.vertexCount() && t[1] < mesh.vertexCount() && t[2] < mesh.vertexCount() &&
                t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
  }
  if (!run.valid || count == 0) return run;

  IndexedMesh original;
  original.positions = mesh.positions;
  original.indices.assign(mesh.indices.begin(), mesh.indices.end());
  IndexedMesh simplified;
  simplified.positions = mesh.positions;
  simplified.indices.assign(run.indices.begin(), run.indices.end());
  MeasureOptions options;
  options.samples = samples;
  MeasureResult measured = measureDeviation(original, simplified, options);
  if (measured.status.ok()) {
    run.rmsDistance = measured.relativeRmsDistance;
    run.maxDistance = measured.relativeMaxDistance;
  } else {
    run.valid = false;
  }
  return run;
}

}  // namespace lodkit::test
