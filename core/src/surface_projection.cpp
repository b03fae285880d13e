#include "surface_projection.h"

#include <cmath>
#include <string>

#include "morton.h"

namespace lodkit::detail {

namespace {

// affordableSamples' pilot: its size, the tests per query it allows, and its stream's key (the seed XORed
// with it, so the pilot never reuses the samples it stands for).
constexpr size_t kPilotSamples = 64;
constexpr double kMaxTestsPerSample = 128.0;
constexpr uint64_t kPilotStreamKey = 0x9E3779B97F4A7C15ull;

std::string describeGroup(const AttributeGroup& group) {
  return std::string(attributeKindName(group.kind)) + "×" + std::to_string(group.width);
}

}  // namespace

Status validateMesh(const IndexedMesh& mesh, const char* name) {
  const std::string prefix = std::string(name) + " mesh: ";
  if (mesh.positions.size() % 3 != 0)
    return Status::failure(
        StatusCode::SizeMismatch,
        prefix + "positions has " + std::to_string(mesh.positions.size()) + " floats, not a multiple of 3");
  const size_t vertexCount = mesh.vertexCount();
  const size_t width = mesh.schema.totalWidth();
  if (mesh.attributes.size() != vertexCount * width)
    return Status::failure(StatusCode::SizeMismatch,
                           prefix + "attributes has " + std::to_string(mesh.attributes.size()) +
                               " floats but " + std::to_string(vertexCount) + " vertices × " +
                               std::to_string(width) + " attribute floats need " +
                               std::to_string(vertexCount * width));
  if (mesh.indices.size() % 3 != 0)
    return Status::failure(
        StatusCode::SizeMismatch,
        prefix + "indices has " + std::to_string(mesh.indices.size()) + " entries, not a multiple of 3");
  if (mesh.indices.empty()) return Status::failure(StatusCode::EmptyMesh, prefix + "has no faces");
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= vertexCount)
      return Status::failure(StatusCode::IndexOutOfRange, prefix + "indices[" + std::to_string(i) +
                                                              "] = " + std::to_string(mesh.indices[i]) +
                                                              " but there are " +
                                                              std::to_string(vertexCount) + " vertices");
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i]))
      return Status::failure(StatusCode::NonFinite, prefix + "positions[" + std::to_string(i) + "] (vertex " +
                                                        std::to_string(i / 3) + ") is not finite");
  }
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    if (!std::isfinite(mesh.attributes[i]))
      return Status::failure(StatusCode::NonFinite, prefix + "attributes[" + std::to_string(i) +
                                                        "] (vertex " + std::to_string(i / width) +
                                                        ") is not finite");
  }
  return Status::success();
}

Status validateSchemas(const AttributeSchema& original, const AttributeSchema& simplified) {
  if (original.groups.size() != simplified.groups.size())
    return Status::failure(StatusCode::InvalidArgument, "schema mismatch: the original mesh has " +
                                                            std::to_string(original.groups.size()) +
                                                            " attribute groups but the simplified mesh has " +
                                                            std::to_string(simplified.groups.size()));
  for (size_t group = 0; group < original.groups.size(); ++group) {
    const AttributeGroup& a = original.groups[group];
    const AttributeGroup& b = simplified.groups[group];
    if (a.kind != b.kind || a.width != b.width)
      return Status::failure(StatusCode::InvalidArgument,
                             "schema mismatch: attribute group " + std::to_string(group) + " is " +
                                 describeGroup(a) + " in the original mesh but " + describeGroup(b) +
                                 " in the simplified mesh");
  }
  return Status::success();
}

Status noArea(const char* name) {
  return Status::failure(
      StatusCode::EmptyMesh,
      std::string(name) + " mesh: every face has zero area, so there is no surface to sample");
}

void prepareMesh(const IndexedMesh& mesh, MeasuredMesh* prepared) {
  prepared->mesh = &mesh;
  const size_t faceCount = mesh.indices.size() / 3;
  detail::buildCumulativeArea(mesh.positions.data(), mesh.indices.data(), faceCount,
                              &prepared->cumulativeArea);
  detail::buildTriangleBvh(mesh.positions.data(), mesh.indices.data(), faceCount, &prepared->bvh);
  // The root box bounds exactly the vertices that faces use.
  for (int axis = 0; axis < 3; ++axis) {
    prepared->boundsMin[axis] = prepared->bvh.nodes[0].boundsMin[axis];
    prepared->boundsMax[axis] = prepared->bvh.nodes[0].boundsMax[axis];
  }
}

bool hasArea(const MeasuredMesh& mesh) {
  return mesh.cumulativeArea.back() > 0.0;
}

uint64_t mortonCode(const double point[3], const MeasuredMesh& bounds) {
  uint64_t code = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = bounds.boundsMax[axis] - bounds.boundsMin[axis];
    double unit = extent > 0.0 ? (point[axis] - bounds.boundsMin[axis]) / extent : 0.0;
    unit = std::min(std::max(unit, 0.0), 1.0);
    code |= spreadBits(static_cast<uint64_t>(unit * 2097151.0)) << axis;
  }
  return code;
}

void interpolateAttributes(const IndexedMesh& mesh, uint32_t face, const double barycentric[3],
                           uint32_t width, double* out) {
  for (uint32_t i = 0; i < width; ++i) out[i] = 0.0;
  for (int corner = 0; corner < 3; ++corner) {
    const float* values =
        &mesh.attributes[static_cast<size_t>(mesh.indices[3 * static_cast<size_t>(face) + corner]) * width];
    for (uint32_t i = 0; i < width; ++i) out[i] += barycentric[corner] * values[i];
  }
}

void reserveProjection(size_t samples, ProjectionBuffers* buffers) {
  const size_t blockSize = std::max(std::min(kBlockSamples, samples), kPilotSamples);
  buffers->samples.resize(blockSize);
  buffers->pending.reserve(blockSize);
  buffers->order.resize(blockSize);
}

size_t affordableSamples(const MeasuredMesh& from, const MeasuredMesh& to, size_t requested, uint64_t seed,
                         ProjectionBuffers* buffers) {
  if (requested <= kPilotSamples) return requested;
  SplitMix64 pilot{seed ^ kPilotStreamKey};
  detail::drawSurfaceSamples(from.mesh->positions.data(), from.mesh->indices.data(), from.cumulativeArea,
                             &pilot, kPilotSamples, buffers->samples.data(), &buffers->pending);
  uint64_t tests = 0;
  uint32_t hintSlot = 0;
  for (size_t i = 0; i < kPilotSamples; ++i) {
    const ClosestPoint closest = detail::findClosestPoint(to.bvh, buffers->samples[i].point, hintSlot);
    hintSlot = closest.slot;
    tests += closest.tests;
  }
  const double perQuery = static_cast<double>(tests) / static_cast<double>(kPilotSamples);
  if (perQuery <= kMaxTestsPerSample) return requested;
  const double affordable = static_cast<double>(requested) * kMaxTestsPerSample / perQuery;
  return std::max(kPilotSamples, static_cast<size_t>(affordable));
}

size_t drawOrderedBlock(const MeasuredMesh& from, size_t count, SplitMix64* rng, ProjectionBuffers* buffers) {
  const size_t blockSize = std::min(kBlockSamples, count);
  drawSurfaceSamples(from.mesh->positions.data(), from.mesh->indices.data(), from.cumulativeArea, rng,
                     blockSize, buffers->samples.data(), &buffers->pending);
  for (size_t i = 0; i < blockSize; ++i)
    buffers->order[i] = {mortonCode(buffers->samples[i].point, from), static_cast<uint32_t>(i)};
  std::sort(buffers->order.begin(), buffers->order.begin() + static_cast<std::ptrdiff_t>(blockSize));
  return blockSize;
}

}  // namespace lodkit::detail
