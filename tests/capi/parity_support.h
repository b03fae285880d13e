// parity_support.h — runs the drop-in and Debian's meshoptimizer 0.18 on the same call and measures
// both results against the input (shared by the parity test and the figures program).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lodkit::test {

// A triangle mesh as a meshoptimizer caller holds one: packed xyz and 32-bit indices, plus area-weighted
// vertex normals (the attributes Godot passes to simplifyWithAttributes).
struct CallerMesh {
  std::string name;
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<unsigned int> indices;
  size_t vertexCount() const { return positions.size() / 3; }
};

// Reads the first mesh's first triangle primitive of a file (OFF, OBJ, glTF) and computes normals.
// False with *error set when the file cannot be read.
bool loadCallerMesh(const std::string& path, CallerMesh* mesh, std::string* error);

// LodkitSimplifyWithAttributes passes no attributes (the geometry comparison with meshopt_simplify);
// LodkitSimplifyWithNormals passes the normals (for the comparison with meshoptimizer 1.x's
// simplifyWithAttributes, which Debian's 0.18 lacks).
enum class Simplifier {
  MeshoptSimplify,
  LodkitSimplify,
  LodkitSimplifyWithAttributes,
  LodkitSimplifyWithNormals
};
const char* simplifierName(Simplifier simplifier);

struct ParityRun {
  std::vector<unsigned int> indices;  // into the caller's vertices
  float resultError = 0.0f;           // as the function reported it (relative to the mesh extent)
  bool valid = false;                 // every index < vertex count, no triangle repeats a vertex
  double rmsDistance = 0.0;           // measured, two-sided, relative to the input's bbox diagonal
  double maxDistance = 0.0;
  double simplifyMilliseconds = 0.0;  // the simplifier call alone (steady clock)
  size_t triangles() const { return indices.size() / 3; }
};

// One call with meshoptimizer's arguments (target index count, target error, options 0). Normals enter
// lodkit_simplifyWithAttributes with weight `normalWeight` each. `samples` points per side for the
// measure.
ParityRun runParity(const CallerMesh& mesh, Simplifier simplifier, size_t targetIndexCount, float targetError,
                    float normalWeight, size_t samples);

}  // namespace lodkit::test
