#include "mesh_repair.h"

#include <cmath>

namespace lodkit {
namespace {

// Below this squared length a normal carries no direction worth keeping.
constexpr double kZeroLengthSquared = 1e-20;
// glTF validators accept unit vectors to about 4e-4 (ACCESSOR_NON_UNIT); renormalizing anything further
// off than 1e-5 keeps outputs well inside that.
constexpr double kUnitTolerance = 1e-5;
// Quantized (8/16-bit, octahedral) or 6-digit text normals are off by up to about 1 %: renormalized
// silently. Beyond that the data itself is wrong, and the warning says so.
constexpr double kQuantizationTolerance = 1e-2;

void faceNormals(const Primitive& primitive, std::vector<double>* sums) {
  sums->assign(primitive.vertexCount() * 3, 0.0);
  const std::vector<float>& p = primitive.positions;
  for (size_t t = 0; t < primitive.triangleCount(); ++t) {
    uint32_t a = primitive.indices[3 * t], b = primitive.indices[3 * t + 1], c = primitive.indices[3 * t + 2];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = double(p[3 * b + k]) - p[3 * a + k];
      e2[k] = double(p[3 * c + k]) - p[3 * a + k];
    }
    // The cross product's length is twice the area: an area-weighted sum.
    double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                   e1[0] * e2[1] - e1[1] * e2[0]};
    for (uint32_t v : {a, b, c})
      for (int k = 0; k < 3; ++k) (*sums)[3 * v + k] += n[k];
  }
}

bool normalize3(float* v) {
  double length2 = double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2];
  if (length2 < kZeroLengthSquared) return false;
  double length = std::sqrt(length2);
  for (int k = 0; k < 3; ++k) v[k] = float(v[k] / length);
  return true;
}

void note(const std::string& context, const std::string& what, size_t count,
          std::vector<std::string>* warnings) {
  if (count) warnings->push_back(context + ": " + what + " (" + std::to_string(count) + " vertices)");
}

}  // namespace

void repairPrimitive(const std::string& context, Primitive* primitive, std::vector<std::string>* warnings) {
  size_t vertexCount = primitive->vertexCount();
  for (VertexStream& stream : primitive->streams) {
    if (stream.semantic == "NORMAL") {
      std::vector<double> sums;
      size_t zero = 0, nonUnit = 0;
      for (size_t v = 0; v < vertexCount; ++v) {
        float* n = &stream.values[3 * v];
        double length2 = double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2];
        if (std::fabs(std::sqrt(length2) - 1.0) <= kUnitTolerance) continue;
        if (normalize3(n)) {
          nonUnit += std::fabs(std::sqrt(length2) - 1.0) > kQuantizationTolerance;
          continue;
        }
        if (sums.empty()) faceNormals(*primitive, &sums);
        for (int k = 0; k < 3; ++k) n[k] = float(sums[3 * v + k]);
        if (!normalize3(n)) {
          n[0] = 0.0f, n[1] = 0.0f, n[2] = 1.0f;
        }
        ++zero;
      }
      note(context + "/attributes/NORMAL", "zero-length normals replaced by face normals", zero, warnings);
      note(context + "/attributes/NORMAL", "non-unit normals renormalized", nonUnit, warnings);
    } else if (stream.semantic == "TANGENT") {
      size_t repaired = 0;
      for (size_t v = 0; v < vertexCount; ++v) {
        float* t = &stream.values[4 * v];
        double length2 = double(t[0]) * t[0] + double(t[1]) * t[1] + double(t[2]) * t[2];
        bool bad = std::fabs(std::sqrt(length2) - 1.0) > kUnitTolerance || (t[3] != 1.0f && t[3] != -1.0f);
        if (!bad) continue;
        ++repaired;
        if (!normalize3(t)) t[0] = 1.0f, t[1] = 0.0f, t[2] = 0.0f;
        t[3] = t[3] < 0.0f ? -1.0f : 1.0f;
      }
      note(context + "/attributes/TANGENT", "tangents renormalized (xyz unit, w = ±1)", repaired, warnings);
    } else if (stream.semantic.compare(0, 8, "WEIGHTS_") == 0) {
      size_t repaired = 0;
      for (size_t v = 0; v < vertexCount; ++v) {
        float* w = &stream.values[4 * v];
        double sum = 0.0;
        for (int k = 0; k < 4; ++k) sum += std::max(w[k], 0.0f);
        if (std::fabs(sum - 1.0) <= kUnitTolerance && w[0] >= 0 && w[1] >= 0 && w[2] >= 0 && w[3] >= 0)
          continue;
        ++repaired;
        if (sum <= 0.0) {
          w[0] = 1.0f, w[1] = w[2] = w[3] = 0.0f;
          continue;
        }
        for (int k = 0; k < 4; ++k) w[k] = float(std::max(w[k], 0.0f) / sum);
      }
      note(context + "/attributes/" + stream.semantic, "weights renormalized to sum 1", repaired, warnings);
    }
  }
}

}  // namespace lodkit
