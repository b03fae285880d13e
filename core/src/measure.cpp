// The error measure of Hoppe 1999, section 7 (after Metro, Cignoni et al. 1998): see lodkit/measure.h.
//
// Stages, each a named function: validate both meshes → build each one's area table and BVH → sample
// the original and project on the simplified mesh → sample the simplified mesh and project on the
// original → combine. Samples are drawn and projected in blocks; a block is reordered along a Morton
// curve before projection so consecutive queries fall near each other, which lets each query start
// from the previous one's triangle (a tight first bound) and keeps the BVH path in cache. The order
// depends only on the samples, so results stay deterministic.
#include "lodkit/measure.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "bvh.h"
#include "lodkit/parallel.h"
#include "sampling.h"

namespace lodkit {

namespace {

using detail::ClosestPoint;
using detail::SplitMix64;
using detail::SurfaceSample;
using detail::TriangleBvh;

// Samples drawn, sorted and projected together: large enough that neighbours along the Morton curve
// are a few triangles apart on million-face meshes, small enough (≈ 4.7 MB) to stay out of the way.
constexpr size_t kBlockSamples = size_t{1} << 16;
// The simplified-to-original direction draws from its own stream: the seed XORed with this constant
// (any value with well-mixed bits would do; it only has to make the two starting states differ) and
// passed through one splitmix64 draw, so nearby seeds do not give overlapping streams.
constexpr uint64_t kReverseStreamKey = 0xD1B54A32D192ED03ull;
// Closest-point queries cost a few tens of triangle tests on ordinary meshes, but the AABB tree cannot
// separate slivers that share a vertex: on a 100,000-face TRIANGLE_FAN a query near the centre's
// diagonal tests about a quarter of the fan, and the measure went quadratic. A direction whose pilot
// queries (kPilotSamples, drawn from their own stream, in random order so dearer than the measure's
// Morton-ordered ones) average more than kMaxTestsPerSample tests each is measured with proportionally
// fewer samples — its time then stays at about kMaxTestsPerSample tests per asked-for sample — and says
// so in its sample count and the rms uncertainty. Pilot averages measured on every level of the default
// chains (lodkit lods): bunny00 5.4, armadillo at most 6.5, fandisk 11.6, pirate 11.3, 2CylinderEngine's
// meshes 18.4; a 20,000-face fan 1,564 against the fan and 166 against its 10 % level, a 100,000-face
// one 7,512 and 793.
constexpr size_t kPilotSamples = 64;
constexpr double kMaxTestsPerSample = 128.0;
constexpr uint64_t kPilotStreamKey = 0x9E3779B97F4A7C15ull;

std::string describeGroup(const AttributeGroup& group) {
  return std::string(attributeKindName(group.kind)) + "×" + std::to_string(group.width);
}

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

// What a mesh needs in order to be sampled and projected onto.
struct MeasuredMesh {
  const IndexedMesh* mesh = nullptr;
  std::vector<double> cumulativeArea;
  TriangleBvh bvh;
  double boundsMin[3] = {0.0, 0.0, 0.0};
  double boundsMax[3] = {0.0, 0.0, 0.0};
};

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

// Running sums of one or both directions.
struct GroupSums {
  double squaredDeviation = 0.0;
  double maxDeviation = 0.0;
  double angleDegrees = 0.0;
  double maxAngleDegrees = 0.0;
};

struct DirectionSums {
  size_t samples = 0;
  double squaredDistance = 0.0;
  double fourthPowerDistance = 0.0;  // Σ d⁴, for the rms estimate's standard error
  double maxDistance = 0.0;
  std::vector<GroupSums> groups;
};

// Attribute vector of a mesh at a point of one face: Σ barycentric[k] × value of corner k's vertex.
void interpolateAttributes(const IndexedMesh& mesh, uint32_t face, const double barycentric[3],
                           uint32_t width, double* out) {
  for (uint32_t i = 0; i < width; ++i) out[i] = 0.0;
  for (int corner = 0; corner < 3; ++corner) {
    const float* values =
        &mesh.attributes[static_cast<size_t>(mesh.indices[3 * static_cast<size_t>(face) + corner]) * width];
    for (uint32_t i = 0; i < width; ++i) out[i] += barycentric[corner] * values[i];
  }
}

double euclideanDistance(const double* a, const double* b, uint32_t count) {
  double sum = 0.0;
  for (uint32_t i = 0; i < count; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

// Scales v (count floats) to unit length in place; returns false, leaving it zero, when it has none.
bool normalizeInPlace(double* v, uint32_t count) {
  double length2 = 0.0;
  for (uint32_t i = 0; i < count; ++i) length2 += v[i] * v[i];
  if (!(length2 > 0.0)) {
    for (uint32_t i = 0; i < count; ++i) v[i] = 0.0;
    return false;
  }
  const double inverse = 1.0 / std::sqrt(length2);
  for (uint32_t i = 0; i < count; ++i) v[i] *= inverse;
  return true;
}

constexpr double kDegreesPerRadian = 57.295779513082320876798154814105;

// Deviation of one group between values a and b (both modified: directions are renormalized).
// For unit u, v the angle is 2·atan2(|u − v|, |u + v|): the half-angle of an isosceles triangle,
// accurate near 0° and 180° alike, where acos(u·v) loses half its digits.
void accumulateGroup(const AttributeGroup& group, double* a, double* b, GroupSums* sums) {
  double deviation = 0.0;
  if (group.kind == AttributeKind::Normal || group.kind == AttributeKind::Tangent) {
    const uint32_t count =
        group.kind == AttributeKind::Tangent ? std::min<uint32_t>(group.width, 3) : group.width;
    const bool aHasDirection = normalizeInPlace(a, count);
    const bool bHasDirection = normalizeInPlace(b, count);
    deviation = euclideanDistance(a, b, count);
    double angle = 90.0;
    if (aHasDirection && bHasDirection) {
      double sum2 = 0.0;
      for (uint32_t i = 0; i < count; ++i) sum2 += (a[i] + b[i]) * (a[i] + b[i]);
      angle = 2.0 * std::atan2(deviation, std::sqrt(sum2)) * kDegreesPerRadian;
    }
    sums->angleDegrees += angle;
    sums->maxAngleDegrees = std::max(sums->maxAngleDegrees, angle);
  } else {
    deviation = euclideanDistance(a, b, group.width);
  }
  sums->squaredDeviation += deviation * deviation;
  sums->maxDeviation = std::max(sums->maxDeviation, deviation);
}

// 21 bits of each coordinate interleaved (x lowest): nearby points get nearby codes, mostly.
uint64_t spreadBits(uint64_t value) {
  value &= 0x1FFFFF;
  value = (value | value << 32) & 0x1F00000000FFFFull;
  value = (value | value << 16) & 0x1F0000FF0000FFull;
  value = (value | value << 8) & 0x100F00F00F00F00Full;
  value = (value | value << 4) & 0x10C30C30C30C30C3ull;
  value = (value | value << 2) & 0x1249249249249249ull;
  return value;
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

struct OrderedSample {
  uint64_t code;
  uint32_t index;  // within the block: makes every key distinct, so the sorted order is unique
  bool operator<(const OrderedSample& other) const {
    return code != other.code ? code < other.code : index < other.index;
  }
};

// Working memory of one direction, allocated once per call.
struct BlockBuffers {
  std::vector<SurfaceSample> samples;
  std::vector<detail::PendingSample> pending;
  std::vector<OrderedSample> order;
  std::vector<double> fromValues, toValues;  // one attribute vector each
};

// Samples `count` points on `from`, projects each on `to`, and adds distances and deviations to *sums.
void measureDirection(const MeasuredMesh& from, const MeasuredMesh& to, size_t count, SplitMix64* rng,
                      BlockBuffers* buffers, DirectionSums* sums) {
  const IndexedMesh& fromMesh = *from.mesh;
  const IndexedMesh& toMesh = *to.mesh;
  const AttributeSchema& schema = fromMesh.schema;
  const uint32_t width = schema.totalWidth();
  uint32_t hintSlot = 0;
  for (size_t done = 0; done < count;) {
    const size_t blockSize = std::min(kBlockSamples, count - done);
    detail::drawSurfaceSamples(fromMesh.positions.data(), fromMesh.indices.data(), from.cumulativeArea, rng,
                               blockSize, buffers->samples.data(), &buffers->pending);
    for (size_t i = 0; i < blockSize; ++i)
      buffers->order[i] = {mortonCode(buffers->samples[i].point, from), static_cast<uint32_t>(i)};
    std::sort(buffers->order.begin(), buffers->order.begin() + static_cast<std::ptrdiff_t>(blockSize));

    for (size_t rank = 0; rank < blockSize; ++rank) {
      const SurfaceSample& sample = buffers->samples[buffers->order[rank].index];
      const ClosestPoint closest = detail::findClosestPoint(to.bvh, sample.point, hintSlot);
      hintSlot = closest.slot;
      const double distance = std::sqrt(closest.squaredDistance);
      sums->squaredDistance += closest.squaredDistance;
      sums->fourthPowerDistance += closest.squaredDistance * closest.squaredDistance;
      sums->maxDistance = std::max(sums->maxDistance, distance);
      if (width == 0) continue;
      interpolateAttributes(fromMesh, sample.face, sample.barycentric, width, buffers->fromValues.data());
      interpolateAttributes(toMesh, closest.face, closest.barycentric, width, buffers->toValues.data());
      for (size_t group = 0; group < schema.groups.size(); ++group) {
        const uint32_t offset = schema.offsetOf(group);
        accumulateGroup(schema.groups[group], buffers->fromValues.data() + offset,
                        buffers->toValues.data() + offset, &sums->groups[group]);
      }
    }
    done += blockSize;
  }
  sums->samples += count;
}

// The samples a direction from `from` to `to` can afford out of `requested` (see kMaxTestsPerSample).
size_t affordableSamples(const MeasuredMesh& from, const MeasuredMesh& to, size_t requested, uint64_t seed,
                         BlockBuffers* buffers) {
  if (requested <= kPilotSamples) return requested;
  SplitMix64 pilot{seed ^ kPilotStreamKey};
  detail::drawSurfaceSamples(from.mesh->positions.data(), from.mesh->indices.data(), from.cumulativeArea, &pilot,
                             kPilotSamples, buffers->samples.data(), &buffers->pending);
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

// Multiplies a direction's sums (not its maxima) by `scale`.
void scaleSums(double scale, DirectionSums* sums) {
  sums->squaredDistance *= scale;
  sums->fourthPowerDistance *= scale;
  for (GroupSums& group : sums->groups) {
    group.squaredDeviation *= scale;
    group.angleDegrees *= scale;
  }
}

bool hasArea(const MeasuredMesh& mesh) {
  return mesh.cumulativeArea.back() > 0.0;
}

}  // namespace

namespace {

Status noArea(const char* name) {
  return Status::failure(
      StatusCode::EmptyMesh,
      std::string(name) + " mesh: every face has zero area, so there is no surface to sample");
}

MeasureResult measureAgainst(const MeasuredMesh& measuredOriginal, const IndexedMesh& simplified,
                             const MeasureOptions& options);

}  // namespace

struct MeasureReference {
  MeasuredMesh measured;
};

Status prepareMeasureReference(const IndexedMesh& original, std::shared_ptr<const MeasureReference>* out) {
  out->reset();
  Status status = validateMesh(original, "original");
  if (!status.ok()) return status;
  auto reference = std::make_shared<MeasureReference>();
  prepareMesh(original, &reference->measured);
  if (!hasArea(reference->measured)) return noArea("original");
  *out = std::move(reference);
  return Status::success();
}

MeasureResult measureDeviation(const MeasureReference& original, const IndexedMesh& simplified,
                               const MeasureOptions& options) {
  return measureAgainst(original.measured, simplified, options);
}

MeasureResult measureDeviation(const IndexedMesh& original, const IndexedMesh& simplified,
                               const MeasureOptions& options) {
  std::shared_ptr<const MeasureReference> reference;
  MeasureResult result;
  if (options.samples == 0) {  // checked first, as measureAgainst would, before any work on the original
    result.status =
        Status::failure(StatusCode::InvalidArgument, "MeasureOptions::samples is 0; at least 1 is needed");
    return result;
  }
  Status status = validateMesh(original, "original");
  if (status.ok()) status = validateMesh(simplified, "simplified");
  if (status.ok()) status = validateSchemas(original.schema, simplified.schema);
  if (status.ok()) status = prepareMeasureReference(original, &reference);
  if (!status.ok()) {
    result.status = status;
    return result;
  }
  return measureDeviation(*reference, simplified, options);
}

namespace {

MeasureResult measureAgainst(const MeasuredMesh& measuredOriginal, const IndexedMesh& simplified,
                             const MeasureOptions& options) {
  MeasureResult result;
  const IndexedMesh& original = *measuredOriginal.mesh;
  if (options.samples == 0) {
    result.status =
        Status::failure(StatusCode::InvalidArgument, "MeasureOptions::samples is 0; at least 1 is needed");
    return result;
  }
  Status status = validateMesh(simplified, "simplified");
  if (status.ok()) status = validateSchemas(original.schema, simplified.schema);
  if (!status.ok()) {
    result.status = status;
    return result;
  }
  MeasuredMesh measuredSimplified;
  prepareMesh(simplified, &measuredSimplified);
  if (!hasArea(measuredSimplified)) {
    result.status = noArea("simplified");
    return result;
  }

  const AttributeSchema& schema = original.schema;
  DirectionSums forward, backward;
  forward.groups.resize(schema.groups.size());
  backward.groups.resize(schema.groups.size());
  SplitMix64 seedMixer{options.seed ^ kReverseStreamKey};
  const uint64_t backwardSeed = seedMixer.next();
  // The two directions are independent (each its own stream and buffers): one thread each when there
  // are two, with the same sums either way.
  parallelFor(2, options.threads, [&](size_t direction) {
    BlockBuffers buffers;
    const size_t blockSize = std::min(kBlockSamples, options.samples);
    buffers.samples.resize(blockSize);
    buffers.pending.reserve(blockSize);
    buffers.order.resize(blockSize);
    buffers.fromValues.resize(schema.totalWidth());
    buffers.toValues.resize(schema.totalWidth());
    const uint64_t seed = direction == 0 ? options.seed : backwardSeed;
    const MeasuredMesh& from = direction == 0 ? measuredOriginal : measuredSimplified;
    const MeasuredMesh& to = direction == 0 ? measuredSimplified : measuredOriginal;
    buffers.samples.resize(std::max(blockSize, kPilotSamples));
    const size_t samples = affordableSamples(from, to, options.samples, seed, &buffers);
    SplitMix64 stream{seed};
    measureDirection(from, to, samples, &stream, &buffers, direction == 0 ? &forward : &backward);
  });

  result.originalToSimplified = {forward.samples, std::sqrt(forward.squaredDistance / forward.samples),
                                 forward.maxDistance};
  result.simplifiedToOriginal = {backward.samples, std::sqrt(backward.squaredDistance / backward.samples),
                                 backward.maxDistance};
  // Both directions combined, each weighing half whatever its sample count (one may afford fewer:
  // affordableSamples); with equal counts the scales are exactly 1. The standard error then counts
  // twice the smaller direction's samples (conservative).
  const bool equal = forward.samples == backward.samples;
  const double total = equal ? static_cast<double>(forward.samples + backward.samples)
                             : 2.0 * static_cast<double>(std::min(forward.samples, backward.samples));
  if (!equal) {
    scaleSums(total / (2.0 * static_cast<double>(forward.samples)), &forward);
    scaleSums(total / (2.0 * static_cast<double>(backward.samples)), &backward);
  }
  result.rmsDistance = std::sqrt((forward.squaredDistance + backward.squaredDistance) / total);
  // rms = √m with m the mean of d²; its standard error is about se(m) / (2m), se(m)² = (mean d⁴ − m²) / n.
  const double meanSquare = (forward.squaredDistance + backward.squaredDistance) / total;
  const double meanFourth = (forward.fourthPowerDistance + backward.fourthPowerDistance) / total;
  result.rmsRelativeStandardError =
      meanSquare > 0.0
          ? std::sqrt(std::max(0.0, meanFourth - meanSquare * meanSquare) / total) / (2.0 * meanSquare)
          : 0.0;
  result.maxDistance = std::max(forward.maxDistance, backward.maxDistance);
  result.hausdorffDistance = result.maxDistance;
  double diagonal2 = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = measuredOriginal.boundsMax[axis] - measuredOriginal.boundsMin[axis];
    diagonal2 += extent * extent;
  }
  result.diagonal = std::sqrt(diagonal2);
  // A mesh with area has a box with at least two non-zero extents, so the diagonal is positive.
  result.relativeRmsDistance = result.rmsDistance / result.diagonal;
  result.relativeMaxDistance = result.maxDistance / result.diagonal;

  result.attributes.resize(schema.groups.size());
  for (size_t group = 0; group < schema.groups.size(); ++group) {
    const GroupSums& a = forward.groups[group];
    const GroupSums& b = backward.groups[group];
    AttributeDeviation& deviation = result.attributes[group];
    deviation.kind = schema.groups[group].kind;
    deviation.width = schema.groups[group].width;
    deviation.rms = std::sqrt((a.squaredDeviation + b.squaredDeviation) / total);
    deviation.max = std::max(a.maxDeviation, b.maxDeviation);
    deviation.meanAngleDegrees = (a.angleDegrees + b.angleDegrees) / total;
    deviation.maxAngleDegrees = std::max(a.maxAngleDegrees, b.maxAngleDegrees);
  }
  return result;
}

}  // namespace

}  // namespace lodkit
