// chain.cpp — lodkit_generate_chain and the level getters: an engine's mesh → wedge mesh → one
// simplification per target, each level continuing from the previous one, stored in caller-allocated
// arrays and read back in the caller's own vertex formats.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>

#include "capi_internal.h"
#include "chain_options.h"
#include "lodkit/attribute_fit.h"
#include "lodkit/measure.h"
#include "lodkit/pipeline.h"
#include "lodkit/simplify.h"
#include "mesh_input.h"
#include "stream_format.h"

namespace lodkit::capi {

namespace {

constexpr uint32_t kMaxTargets = 32;
// lodkit_chain_options as first published (version 0.1.0, before keep_straight_borders).
constexpr size_t kChainOptionsFirstSize = offsetof(lodkit_chain_options, keep_straight_borders);
// lodkit_level_info as first published (before 0.1.4's stop reason).
constexpr size_t kLevelInfoFirstSize = offsetof(lodkit_level_info, target_triangle_count);
struct ChainLevel {
  size_t vertexCount = 0;
  AllocatedArray<float> positions;        // vertexCount × 3
  AllocatedArray<float> attributes;       // vertexCount × attribute width
  AllocatedArray<uint32_t> indices;       // grouped by submesh, in input submesh order
  AllocatedArray<uint32_t> sourceVertex;  // vertexCount
  AllocatedArray<lodkit_submesh> submeshes;
  double errorAbsolute = 0.0;
  double errorRelative = 0.0;
  double screenSize = 1.0;
  size_t targetTriangles = 0;
  StopReason stopReason = StopReason::TargetReached;
  RejectionCounts rejected;
  bool clustered = false;
};

}  // namespace

}  // namespace lodkit::capi

struct lodkit_chain {
  lodkit_context* context = nullptr;
  uint32_t levelCount = 0;
  lodkit::capi::ChainLevel levels[lodkit::capi::kMaxTargets + 1];
  lodkit::capi::AllocatedArray<lodkit::capi::StreamLayout> streams;
  lodkit::capi::AllocatedArray<float> carried;  // input vertex count × carriedWidth
  uint32_t carriedWidth = 0;
  uint32_t attributeWidth = 0;
};

namespace lodkit::capi {

namespace {

struct Bounds {
  double largestExtent = 0.0;  // meshopt_simplifyScale's measure: the largest bounding-box side
  double radius = 0.0;         // half the bounding-box diagonal: a sphere around the box's centre
};

Bounds boundsOf(const std::vector<float>& positions) {
  double low[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  double high[3] = {-low[0], -low[1], -low[2]};
  for (size_t i = 0; i + 2 < positions.size(); i += 3) {
    for (int axis = 0; axis < 3; ++axis) {
      low[axis] = std::min(low[axis], double(positions[i + axis]));
      high[axis] = std::max(high[axis], double(positions[i + axis]));
    }
  }
  Bounds bounds;
  if (positions.empty()) return bounds;
  double squaredDiagonal = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    double side = high[axis] - low[axis];
    bounds.largestExtent = std::max(bounds.largestExtent, side);
    squaredDiagonal += side * side;
  }
  bounds.radius = 0.5 * std::sqrt(squaredDiagonal);
  return bounds;
}

// Stores one level, ordering triangles by submesh (a stable counting sort, so the simplifier's order
// is kept inside each submesh) and recording each submesh's range.
bool storeLevel(const Allocator& allocator, const IndexedMesh& mesh,
                const std::vector<uint32_t>& submeshMaterial, ChainLevel* level) {
  size_t submeshCount = submeshMaterial.size();
  size_t faceCount = mesh.indices.size() / 3;
  std::vector<size_t> firstFace(submeshCount + 1, 0);
  for (size_t f = 0; f < faceCount; ++f) ++firstFace[mesh.faceMaterials[f] + 1];
  for (size_t s = 0; s < submeshCount; ++s) firstFace[s + 1] += firstFace[s];
  std::vector<lodkit_submesh> ranges(submeshCount);
  for (size_t s = 0; s < submeshCount; ++s) {
    ranges[s].index_offset = 3 * firstFace[s];
    ranges[s].index_count = 3 * (firstFace[s + 1] - firstFace[s]);
    ranges[s].material_id = submeshMaterial[s];
  }
  std::vector<uint32_t> ordered(mesh.indices.size());
  std::vector<size_t> nextFace(firstFace.begin(), firstFace.end() - 1);
  for (size_t f = 0; f < faceCount; ++f) {
    size_t slot = nextFace[mesh.faceMaterials[f]]++;
    for (int corner = 0; corner < 3; ++corner) ordered[3 * slot + corner] = mesh.indices[3 * f + corner];
  }
  level->vertexCount = mesh.vertexCount();
  return level->positions.assign(allocator, mesh.positions.data(), mesh.positions.size()) &&
         level->attributes.assign(allocator, mesh.attributes.data(), mesh.attributes.size()) &&
         level->indices.assign(allocator, ordered.data(), ordered.size()) &&
         level->sourceVertex.assign(allocator, mesh.sourceVertex.data(), mesh.sourceVertex.size()) &&
         level->submeshes.assign(allocator, ranges.data(), ranges.size());
}

// More samples per side than this only measure the same rms to more digits than a level's error needs,
// at seconds per million (UINT32_MAX ran for minutes).
constexpr uint32_t kMaxMeasureSamples = 10'000'000;

}  // namespace

const double kDefaultRatios[4] = {0.5, 0.25, 0.125, 0.0625};

lodkit_result readOptions(lodkit_context* context, const lodkit_chain_options* given,
                          lodkit_chain_options* options) {
  lodkit_chain_options_init(options);
  if (given == nullptr) return LODKIT_OK;
  if (given->struct_size < kChainOptionsFirstSize) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "options->struct_size = %zu, expected at least %zu (call lodkit_chain_options_init)",
                given->struct_size, kChainOptionsFirstSize);
  }
  readVersionedStruct(*given, options);
  int targetKind = rawValue(options->target_kind);
  if (targetKind != LODKIT_TARGET_RATIO && targetKind != LODKIT_TARGET_TRIANGLES &&
      targetKind != LODKIT_TARGET_ERROR) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "options->target_kind = %d is not a lodkit_target_kind", targetKind);
  }
  if (options->target_count > kMaxTargets) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->target_count = %u, at most %u",
                options->target_count, kMaxTargets);
  }
  if (options->target_count > 0 && options->targets == nullptr) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->targets is NULL but target_count is %u",
                options->target_count);
  }
  for (uint32_t k = 0; k < options->target_count; ++k) {
    double target = options->targets[k];
    bool valid = std::isfinite(target) && target >= 0.0 &&
                 (options->target_kind != LODKIT_TARGET_RATIO || target <= 1.0);
    if (!valid) {
      return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->targets[%u] = %g is out of range%s", k,
                  target,
                  options->target_kind == LODKIT_TARGET_RATIO ? " [0, 1]" : " (must be finite and >= 0)");
    }
  }
  if (!(options->max_error >= 0.0)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->max_error = %g, expected >= 0",
                options->max_error);
  }
  int metric = rawValue(options->metric);
  if (metric != LODKIT_METRIC_HOPPE99 && metric != LODKIT_METRIC_GH97 && metric != LODKIT_METRIC_GH98) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->metric = %d is not a lodkit_metric",
                metric);
  }
  int placement = rawValue(options->placement);
  if (placement != LODKIT_PLACEMENT_OPTIMAL && placement != LODKIT_PLACEMENT_ENDPOINTS) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->placement = %d is not a lodkit_placement",
                placement);
  }
  if (!(options->weld_epsilon >= 0.0) || !std::isfinite(options->weld_epsilon)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "options->weld_epsilon = %g, expected finite and >= 0", options->weld_epsilon);
  }
  if (!(options->max_normal_rotation_degrees > 0.0 && options->max_normal_rotation_degrees <= 180.0)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "options->max_normal_rotation_degrees = %g, expected (0, 180]",
                options->max_normal_rotation_degrees);
  }
  if (options->measure_error && options->measure_samples > kMaxMeasureSamples) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "options->measure_samples = %u, at most %u",
                options->measure_samples, kMaxMeasureSamples);
  }
  if (!(options->pixel_error > 0.0) || !std::isfinite(options->pixel_error) ||
      !(options->screen_height_pixels > 0.0) || !std::isfinite(options->screen_height_pixels)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "options->pixel_error = %g and screen_height_pixels = %g must be finite and > 0",
                options->pixel_error, options->screen_height_pixels);
  }
  return LODKIT_OK;
}

SimplifyOptions coreOptions(const lodkit_chain_options& options) {
  SimplifyOptions core;
  core.metric = options.metric == LODKIT_METRIC_GH97   ? Metric::GH97
                : options.metric == LODKIT_METRIC_GH98 ? Metric::GH98
                                                       : Metric::Hoppe99;
  core.memoryless = options.memoryless != 0;
  core.preserveVolume = options.preserve_volume != 0;
  core.placement =
      options.placement == LODKIT_PLACEMENT_ENDPOINTS ? Placement::Endpoints : Placement::Optimal;
  core.lockBorders = options.lock_borders != 0;
  core.keepStraightBorders = options.keep_straight_borders != 0;
  core.refineEndpoints = options.refine_endpoints != 0;
  core.threads = options.threads;
  core.allowSloppy = options.allow_sloppy != 0;
  core.maxNormalRotationDeg = options.max_normal_rotation_degrees;
  return core;
}

namespace {

// Sets the targets of level k (counted from 1) on the core's options.
void applyTarget(const lodkit_chain_options& options, double target, size_t inputFaces,
                 SimplifyOptions* core) {
  core->targetFaces = 0;
  core->targetRatio = 0.0;
  core->maxError = options.max_error;
  switch (options.target_kind) {
    case LODKIT_TARGET_RATIO:
      // A positive ratio keeps at least one triangle; 0 means "as far as the error bound allows".
      core->targetFaces =
          target > 0.0 ? std::max<size_t>(1, size_t(std::llround(target * double(inputFaces)))) : 0;
      break;
    case LODKIT_TARGET_TRIANGLES:
      // Compared as a double first: size_t(1e300) is undefined (it gave a one-triangle level).
      core->targetFaces = target >= double(inputFaces) ? inputFaces : size_t(target);
      break;
    case LODKIT_TARGET_ERROR:
      core->maxError = std::min(options.max_error, target);
      break;
  }
}

void destroyChain(lodkit_chain* chain) {
  Allocator allocator = chain->context->allocator;
  chain->~lodkit_chain();
  allocator.release(chain);
}

lodkit_result generate(lodkit_context* context, const lodkit_mesh_desc* mesh,
                       const lodkit_chain_options* givenOptions, lodkit_chain* chain) {
  lodkit_chain_options options;
  lodkit_result result = readOptions(context, givenOptions, &options);
  if (result != LODKIT_OK) return result;
  MeshInput input;
  result = readMeshDesc(context, mesh, &input);
  if (result != LODKIT_OK) return result;

  WeldOptions weld;
  weld.epsilon = options.weld_epsilon;
  WedgeMesh wedges;
  BuildReport report;
  Status status = buildWedgeMesh(input.view(), weld, &wedges, &report);
  if (!status.ok())
    return fail(context, toResult(status.code), "reading the mesh: %s", status.message.c_str());
  if (wedges.faceCount() == 0) {
    return fail(context, LODKIT_ERROR_EMPTY_MESH, "all %zu triangles have zero area", report.degenerateFaces);
  }

  const Allocator& allocator = context->allocator;
  chain->attributeWidth = input.schema.totalWidth();
  chain->carriedWidth = input.carriedWidth;
  if (!chain->streams.assign(allocator, input.streams.data(), input.streams.size()) ||
      !chain->carried.assign(allocator, input.carried.data(), input.carried.size())) {
    return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating the chain's vertex streams failed");
  }

  IndexedMesh original;
  toIndexedMesh(wedges, &original);
  Bounds bounds = boundsOf(original.positions);
  if (!storeLevel(allocator, original, input.submeshMaterial, &chain->levels[0])) {
    return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating level 0 failed");
  }
  chain->levelCount = 1;

  const double* targets = options.target_count > 0 ? options.targets : kDefaultRatios;
  uint32_t targetCount = options.target_count > 0 ? options.target_count : 4;
  if (options.target_count == 0) options.target_kind = LODKIT_TARGET_RATIO;
  SimplifyOptions core = coreOptions(options);
  core.attributeWeights = input.attributeWeights;
  size_t inputFaces = wedges.faceCount();
  // The input prepared once for every level's measurement and attribute fit (its BVH and area table).
  const bool fit =
      options.attribute_fit != 0 && core.placement == Placement::Optimal && input.schema.totalWidth() > 0;
  std::shared_ptr<const MeasureReference> reference;
  if (options.measure_error || fit) {
    Status prepared = prepareMeasureReference(original, &reference);
    if (!prepared.ok())
      return fail(context, toResult(prepared.code), "preparing the input for measuring: %s",
                  prepared.message.c_str());
  }
  AttributeFitOptions fitOptions;
  fitOptions.threads = options.threads;
  for (const AttributeGroup& group : input.schema.groups)  // skin weights stay the collapses' (as joints)
    fitOptions.fitGroups.push_back(group.kind != AttributeKind::Weight);
  double summedBound = 0.0;
  IndexedMesh simplified;
  for (uint32_t k = 0; k < targetCount; ++k) {
    applyTarget(options, targets[k], inputFaces, &core);
    if (options.progress != nullptr) {
      core.progress = [&options, k, targetCount](double fraction) {
        return options.progress(options.progress_user_data, (double(k) + fraction) / double(targetCount)) !=
               0;
      };
    }
    SimplifyResult simplification = simplify(&wedges, core);
    if (simplification.status.code == StatusCode::Cancelled) {
      return fail(context, LODKIT_ERROR_CANCELLED, "cancelled by the progress callback during level %u",
                  k + 1);
    }
    if (!simplification.status.ok()) {
      return fail(context, toResult(simplification.status.code), "simplifying level %u: %s", k + 1,
                  simplification.status.message.c_str());
    }
    toIndexedMesh(wedges, &simplified);
    if (fit && !simplified.indices.empty()) {
      AttributeFitResult fitted = fitAttributes(*reference, &simplified, fitOptions);
      if (!fitted.status.ok()) {
        return fail(context, toResult(fitted.status.code), "fitting the attributes of level %u: %s", k + 1,
                    fitted.status.message.c_str());
      }
    }
    ChainLevel& level = chain->levels[k + 1];
    level.targetTriangles = simplification.targetFaces;
    level.stopReason = simplification.stopReason;
    level.rejected = simplification.rejected;
    level.clustered = simplification.clustered;
    summedBound += simplification.maxError * simplification.scale;
    if (simplified.indices.empty()) {
      // Nothing is left to measure against: every point of the input is gone, as far as its diagonal.
      level.errorAbsolute = 2.0 * bounds.radius;
    } else if (options.measure_error) {
      MeasureOptions measure;
      measure.samples = options.measure_samples ? options.measure_samples : defaultMeasureSamples(inputFaces);
      measure.threads = options.threads;
      MeasureResult measured = measureDeviation(*reference, simplified, measure);
      if (!measured.status.ok()) {
        return fail(context, toResult(measured.status.code), "measuring level %u: %s", k + 1,
                    measured.status.message.c_str());
      }
      level.errorAbsolute = measured.maxDistance;
    } else {
      level.errorAbsolute = summedBound;
    }
    level.errorRelative = bounds.largestExtent > 0.0 ? level.errorAbsolute / bounds.largestExtent : 0.0;
    level.screenSize = std::min(chain->levels[k].screenSize,
                                screenFractionWithin(level.errorAbsolute, bounds.radius, options.pixel_error,
                                                     options.screen_height_pixels));
    if (!storeLevel(allocator, simplified, input.submeshMaterial, &level)) {
      return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating level %u failed", k + 1);
    }
    chain->levelCount = k + 2;
  }
  if (options.progress != nullptr && options.progress(options.progress_user_data, 1.0) == 0) {
    return fail(context, LODKIT_ERROR_CANCELLED, "cancelled by the progress callback after the last level");
  }
  return succeed(context);
}

// The level a getter names, or NULL after recording why not.
const ChainLevel* levelOf(const lodkit_chain* chain, uint32_t level, const char* function) {
  if (level >= chain->levelCount) {
    fail(chain->context, LODKIT_ERROR_INDEX_OUT_OF_RANGE, "%s: level %u but the chain has %u levels",
         function, level, chain->levelCount);
    return nullptr;
  }
  return &chain->levels[level];
}

}  // namespace

}  // namespace lodkit::capi

using lodkit::capi::ChainLevel;
using lodkit::capi::fail;
using lodkit::capi::levelOf;
using lodkit::capi::succeed;

extern "C" {

lodkit_result lodkit_generate_chain(lodkit_context* context, const lodkit_mesh_desc* mesh,
                                    const lodkit_chain_options* options, lodkit_chain** out_chain) {
  if (context == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (out_chain == nullptr) return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "out_chain is NULL");
  *out_chain = nullptr;
  void* storage = context->allocator.allocate(sizeof(lodkit_chain));
  if (storage == nullptr) return fail(context, LODKIT_ERROR_OUT_OF_MEMORY, "allocating the chain failed");
  lodkit_chain* chain = new (storage) lodkit_chain;
  chain->context = context;
  lodkit_result result = lodkit::capi::generate(context, mesh, options, chain);
  if (result != LODKIT_OK) {
    lodkit::capi::destroyChain(chain);
    return result;
  }
  *out_chain = chain;
  return LODKIT_OK;
}

void lodkit_chain_destroy(lodkit_chain* chain) {
  if (chain != nullptr) lodkit::capi::destroyChain(chain);
}

uint32_t lodkit_chain_level_count(const lodkit_chain* chain) {
  return chain == nullptr ? 0 : chain->levelCount;
}

lodkit_result lodkit_chain_level_info(const lodkit_chain* chain, uint32_t level, lodkit_level_info* info) {
  if (chain == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  if (info == nullptr)
    return fail(chain->context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_chain_level_info: info is NULL");
  if (info->struct_size < lodkit::capi::kLevelInfoFirstSize) {
    return fail(chain->context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_level_info: info->struct_size = %zu, expected at least %zu", info->struct_size,
                lodkit::capi::kLevelInfoFirstSize);
  }
  const ChainLevel* stored = levelOf(chain, level, "lodkit_chain_level_info");
  if (stored == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  lodkit_level_info filled;
  filled.struct_size = info->struct_size;
  filled.vertex_count = stored->vertexCount;
  filled.index_count = stored->indices.size();
  filled.triangle_count = stored->indices.size() / 3;
  filled.submesh_count = stored->submeshes.size();
  filled.error_absolute = stored->errorAbsolute;
  filled.error_relative = stored->errorRelative;
  filled.screen_size = stored->screenSize;
  filled.target_triangle_count = stored->targetTriangles;
  using lodkit::StopReason;
  filled.stop_reason = stored->stopReason == StopReason::ErrorBound        ? LODKIT_STOP_ERROR_BOUND
                       : stored->stopReason == StopReason::NoValidCollapse ? LODKIT_STOP_NO_VALID_COLLAPSE
                       : stored->stopReason == StopReason::TopologyLimit   ? LODKIT_STOP_TOPOLOGY_LIMIT
                                                                           : LODKIT_STOP_TARGET_REACHED;
  const lodkit::RejectionCounts& r = stored->rejected;
  filled.rejected = {r.linkCondition, r.foldOver,    r.degenerateFace, r.tetrahedron, r.componentRemoval,
                     r.locked,        r.nonManifold, r.seam,           r.highValence, r.nonFinite};
  filled.clustered = stored->clustered ? 1 : 0;
  std::memcpy(static_cast<void*>(info), &filled, std::min(info->struct_size, sizeof(filled)));
  return succeed(chain->context);
}

lodkit_result lodkit_chain_copy_indices(const lodkit_chain* chain, uint32_t level,
                                        lodkit_index_type index_type, void* destination, size_t capacity) {
  if (chain == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  const ChainLevel* stored = levelOf(chain, level, "lodkit_chain_copy_indices");
  if (stored == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  size_t count = stored->indices.size();
  if (destination == nullptr && count > 0) {
    return fail(chain->context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_copy_indices: destination is NULL");
  }
  if (capacity < count) {
    return fail(chain->context, LODKIT_ERROR_SIZE_MISMATCH,
                "lodkit_chain_copy_indices: capacity %zu < level %u's %zu indices", capacity, level, count);
  }
  int indexType = lodkit::capi::rawValue(index_type);
  if (indexType == LODKIT_INDEX_UINT32) {
    if (count > 0) std::memcpy(destination, stored->indices.data(), count * sizeof(uint32_t));
  } else if (indexType == LODKIT_INDEX_UINT16) {
    if (stored->vertexCount > 65535) {
      return fail(chain->context, LODKIT_ERROR_UNSUPPORTED,
                  "lodkit_chain_copy_indices: level %u has %zu vertices, too many for 16-bit indices", level,
                  stored->vertexCount);
    }
    uint16_t* narrow = static_cast<uint16_t*>(destination);
    for (size_t i = 0; i < count; ++i) narrow[i] = uint16_t(stored->indices[i]);
  } else {
    return fail(chain->context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_copy_indices: index_type = %d is not a lodkit_index_type", indexType);
  }
  return succeed(chain->context);
}

lodkit_result lodkit_chain_copy_submeshes(const lodkit_chain* chain, uint32_t level,
                                          lodkit_submesh* destination, size_t capacity) {
  if (chain == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  const ChainLevel* stored = levelOf(chain, level, "lodkit_chain_copy_submeshes");
  if (stored == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  size_t count = stored->submeshes.size();
  if (destination == nullptr || capacity < count) {
    return fail(chain->context,
                destination == nullptr ? LODKIT_ERROR_INVALID_ARGUMENT : LODKIT_ERROR_SIZE_MISMATCH,
                "lodkit_chain_copy_submeshes: destination %s, capacity %zu, level %u has %zu submeshes",
                destination == nullptr ? "is NULL" : "is set", capacity, level, count);
  }
  std::memcpy(destination, stored->submeshes.data(), count * sizeof(lodkit_submesh));
  return succeed(chain->context);
}

lodkit_result lodkit_chain_copy_source_vertices(const lodkit_chain* chain, uint32_t level,
                                                uint32_t* destination, size_t capacity) {
  if (chain == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  const ChainLevel* stored = levelOf(chain, level, "lodkit_chain_copy_source_vertices");
  if (stored == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  if (destination == nullptr || capacity < stored->vertexCount) {
    return fail(chain->context,
                destination == nullptr ? LODKIT_ERROR_INVALID_ARGUMENT : LODKIT_ERROR_SIZE_MISMATCH,
                "lodkit_chain_copy_source_vertices: destination %s, capacity %zu, level %u has %zu vertices",
                destination == nullptr ? "is NULL" : "is set", capacity, level, stored->vertexCount);
  }
  std::memcpy(destination, stored->sourceVertex.data(), stored->vertexCount * sizeof(uint32_t));
  return succeed(chain->context);
}

lodkit_result lodkit_chain_copy_stream(const lodkit_chain* chain, uint32_t level,
                                       const lodkit_output_stream* destination) {
  using lodkit::capi::StreamLayout;
  if (chain == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  lodkit_context* context = chain->context;
  if (destination == nullptr)
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_chain_copy_stream: destination is NULL");
  const ChainLevel* stored = levelOf(chain, level, "lodkit_chain_copy_stream");
  if (stored == nullptr) return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
  const char* name = lodkit::capi::semanticName(lodkit::capi::rawValue(destination->semantic));
  size_t size = lodkit::capi::componentSize(lodkit::capi::rawValue(destination->component_type));
  if (size == 0) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_copy_stream: component_type = %d is not a lodkit_component_type",
                lodkit::capi::rawValue(destination->component_type));
  }
  if (std::strcmp(name, "unknown") == 0) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_copy_stream: semantic = %d is not a lodkit_semantic",
                lodkit::capi::rawValue(destination->semantic));
  }
  uint32_t available = 0;
  const StreamLayout* layout = nullptr;
  if (destination->semantic == LODKIT_SEMANTIC_POSITION && destination->set_index == 0) {
    available = 3;
  } else {
    for (size_t s = 0; s < chain->streams.size(); ++s) {
      if (chain->streams[s].semantic == destination->semantic &&
          chain->streams[s].setIndex == destination->set_index) {
        layout = &chain->streams[s];
        available = layout->componentCount;
      }
    }
    if (layout == nullptr) {
      return fail(context, LODKIT_ERROR_INDEX_OUT_OF_RANGE,
                  "lodkit_chain_copy_stream: the input has no %s_%u stream", name, destination->set_index);
    }
  }
  uint32_t count = destination->component_count;
  if (count == 0 || count > available) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_chain_copy_stream: component_count = %u, %s_%u has %u components", count, name,
                destination->set_index, available);
  }
  if (destination->data == nullptr && stored->vertexCount > 0) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_chain_copy_stream: data is NULL");
  }
  if (destination->stride < size * count) {
    return fail(context, LODKIT_ERROR_SIZE_MISMATCH,
                "lodkit_chain_copy_stream: stride = %zu bytes is smaller than one vertex's %u × %zu bytes",
                destination->stride, count, size);
  }
  unsigned char* out = static_cast<unsigned char*>(destination->data);
  for (size_t v = 0; v < stored->vertexCount; ++v) {
    const float* values;
    if (layout == nullptr) {
      values = &stored->positions[3 * v];
    } else if (layout->carriedOffset >= 0) {
      values = &chain->carried[size_t(stored->sourceVertex[v]) * chain->carriedWidth +
                               size_t(layout->carriedOffset)];
    } else {
      values = &stored->attributes[v * chain->attributeWidth + size_t(layout->attributeOffset)];
    }
    lodkit::capi::writeComponents(values, count, destination->component_type, out + v * destination->stride);
  }
  return succeed(context);
}

}  // extern "C"
