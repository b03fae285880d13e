// The error measure of Hoppe 1999, section 7 (after Metro, Cignoni et al. 1998): see lodkit/measure.h.
//
// Stages, each a named function: validate both meshes → build each one's area table and BVH → sample
// the original and project on the simplified mesh → sample the simplified mesh and project on the
// original (both in surface_projection.h's Morton-ordered blocks) → combine.
#include "lodkit/measure.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lodkit/parallel.h"
#include "surface_projection.h"

namespace lodkit {

namespace {

using detail::ClosestPoint;
using detail::hasArea;
using detail::MeasuredMesh;
using detail::noArea;
using detail::prepareMesh;
using detail::SplitMix64;
using detail::SurfaceSample;
using detail::validateMesh;
using detail::validateSchemas;

// The simplified-to-original direction draws from its own stream: the seed XORed with this constant
// (any value with well-mixed bits would do; it only has to make the two starting states differ) and
// passed through one splitmix64 draw, so nearby seeds do not give overlapping streams.
constexpr uint64_t kReverseStreamKey = 0xD1B54A32D192ED03ull;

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

// Samples `count` points on `from`, projects each on `to`, and adds distances and deviations to *sums.
// fromValues, toValues: one attribute vector each, reused.
void measureDirection(const MeasuredMesh& from, const MeasuredMesh& to, size_t count, SplitMix64* rng,
                      detail::ProjectionBuffers* buffers, std::vector<double>* fromValues,
                      std::vector<double>* toValues, DirectionSums* sums) {
  const IndexedMesh& fromMesh = *from.mesh;
  const IndexedMesh& toMesh = *to.mesh;
  const AttributeSchema& schema = fromMesh.schema;
  const uint32_t width = schema.totalWidth();
  detail::projectSamples(
      from, to, count, rng, buffers, [&](const SurfaceSample& sample, const ClosestPoint& closest) {
        const double distance = std::sqrt(closest.squaredDistance);
        sums->squaredDistance += closest.squaredDistance;
        sums->fourthPowerDistance += closest.squaredDistance * closest.squaredDistance;
        sums->maxDistance = std::max(sums->maxDistance, distance);
        if (width == 0) return;
        detail::interpolateAttributes(fromMesh, sample.face, sample.barycentric, width, fromValues->data());
        detail::interpolateAttributes(toMesh, closest.face, closest.barycentric, width, toValues->data());
        for (size_t group = 0; group < schema.groups.size(); ++group) {
          const uint32_t offset = schema.offsetOf(group);
          accumulateGroup(schema.groups[group], fromValues->data() + offset, toValues->data() + offset,
                          &sums->groups[group]);
        }
      });
  sums->samples += count;
}

// The one-sided Hausdorff distance as far as `from`'s vertices see it (MeasureOptions::probeVertices):
// at most `limit` of the vertices of faces with area (the surface the samples are drawn from: a vertex
// of zero-area faces only is no surface), evenly strided, in index order (neighbours are mostly near,
// so the previous hit is the next query's hint).
double vertexMaxDistance(const MeasuredMesh& from, const MeasuredMesh& to, size_t limit) {
  const IndexedMesh& mesh = *from.mesh;
  std::vector<uint8_t> used(mesh.vertexCount(), 0);
  for (size_t f = 0; f < from.cumulativeArea.size(); ++f) {
    const double area = from.cumulativeArea[f] - (f > 0 ? from.cumulativeArea[f - 1] : 0.0);
    if (!(area > 0.0)) continue;
    for (int k = 0; k < 3; ++k) used[mesh.indices[3 * f + k]] = 1;
  }
  const size_t usedCount = size_t(std::count(used.begin(), used.end(), uint8_t(1)));
  const size_t stride = limit == 0 ? usedCount + 1 : (usedCount + limit - 1) / limit;
  double worst = 0.0;
  uint32_t hintSlot = 0;
  size_t seen = 0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    if (!used[v] || seen++ % stride != 0) continue;
    const double point[3] = {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    const detail::ClosestPoint closest = detail::findClosestPoint(to.bvh, point, hintSlot);
    hintSlot = closest.slot;
    worst = std::max(worst, closest.squaredDistance);
  }
  return std::sqrt(worst);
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

MeasureResult measureAgainst(const MeasuredMesh& measuredOriginal, const IndexedMesh& simplified,
                             const MeasureOptions& options);

}  // namespace

size_t defaultMeasureSamples(size_t originalFaces) {
  return std::max<size_t>(4'000, std::min<size_t>(25'000, originalFaces / 8));
}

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
    detail::ProjectionBuffers buffers;
    detail::reserveProjection(options.samples, &buffers);
    std::vector<double> fromValues(schema.totalWidth()), toValues(schema.totalWidth());
    const uint64_t seed = direction == 0 ? options.seed : backwardSeed;
    const MeasuredMesh& from = direction == 0 ? measuredOriginal : measuredSimplified;
    const MeasuredMesh& to = direction == 0 ? measuredSimplified : measuredOriginal;
    const size_t samples = detail::affordableSamples(from, to, options.samples, seed, &buffers);
    SplitMix64 stream{seed};
    DirectionSums& sums = direction == 0 ? forward : backward;
    measureDirection(from, to, samples, &stream, &buffers, &fromValues, &toValues, &sums);
    if (options.probeVertices)
      sums.maxDistance = std::max(sums.maxDistance, vertexMaxDistance(from, to, options.samples));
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
