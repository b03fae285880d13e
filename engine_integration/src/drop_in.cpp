// drop_in.cpp — lodkit_simplify / lodkit_simplifyWithAttributes: meshoptimizer's signatures over
// LODkit's simplifier.
//
// meshoptimizer's model, kept here: every caller vertex is its own vertex, vertices sharing a position
// form a seam (meshoptimizer's "wedges"), and output indices name caller vertices. LODkit's wedge mesh
// would merge two caller vertices with equal positions and equal (given) attributes into one wedge, and
// the output would then name only the lower of the two — wrong for an engine whose vertices also differ
// in data it did not pass (UVs when only normals are given, as Godot does). So each vertex carries its
// own index as a hidden attribute group of weight 0: it keeps wedges apart without entering the metric.
// Placement::Endpoints keeps every output vertex equal to an input vertex, so the hidden index read back
// through sourceVertex is the caller's index.
//
// Units (meshoptimizer's meshopt_simplifyScale): errors are relative to the largest side of the bounding
// box of all vertex_count vertices, or of the vertices the indices use with Sparse; absolute with
// ErrorAbsolute. The core's errors are relative to its own mesh's largest side (the used vertices), and
// are converted both ways through absolute units.
#include "drop_in.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <vector>

#include "capi_internal.h"
#include "lodkit/simplify.h"

namespace lodkit::capi {

namespace {

thread_local char dropInError[kMessageCapacity] = {0};

constexpr unsigned kLockBorder = lodkit_SimplifyLockBorder;
constexpr unsigned kSparse = lodkit_SimplifySparse;
constexpr unsigned kErrorAbsolute = lodkit_SimplifyErrorAbsolute;
constexpr unsigned kPrune = lodkit_SimplifyPrune;
constexpr size_t kMaxAttributes = 32;  // meshoptimizer's limit

const float* positionOf(const float* positions, size_t stride, size_t vertex) {
  return reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(positions) + vertex * stride);
}

// meshoptimizer asserts on these; we report them instead.
bool checkCall(const DropInCall& call) {
  if (call.destination == nullptr) return failDropIn(call.resultError, "destination is NULL"), false;
  if (call.indices == nullptr) return failDropIn(call.resultError, "indices is NULL"), false;
  if (call.indexCount % 3 != 0) {
    return failDropIn(call.resultError, "index_count = %zu is not a multiple of 3", call.indexCount), false;
  }
  if (call.positions == nullptr) return failDropIn(call.resultError, "vertex_positions is NULL"), false;
  if (call.vertexCount > UINT32_MAX) {
    return failDropIn(call.resultError, "vertex_count = %zu exceeds 2^32 - 1", call.vertexCount), false;
  }
  if (call.positionStride < 12 || call.positionStride % sizeof(float) != 0) {
    return failDropIn(call.resultError,
                      "vertex_positions_stride = %zu, expected a multiple of 4 that is >= 12",
                      call.positionStride),
           false;
  }
  if (call.attributeCount > kMaxAttributes) {
    return failDropIn(call.resultError, "attribute_count = %zu, at most %zu", call.attributeCount,
                      kMaxAttributes),
           false;
  }
  if (call.attributeCount > 0) {
    if (call.attributes == nullptr) return failDropIn(call.resultError, "vertex_attributes is NULL"), false;
    if (call.attributeWeights == nullptr)
      return failDropIn(call.resultError, "attribute_weights is NULL"), false;
    if (call.attributeStride < call.attributeCount * sizeof(float) ||
        call.attributeStride % sizeof(float) != 0) {
      return failDropIn(call.resultError,
                        "vertex_attributes_stride = %zu, expected a multiple of 4 that is >= attribute_count "
                        "× 4 = %zu",
                        call.attributeStride, call.attributeCount * sizeof(float)),
             false;
    }
    for (size_t a = 0; a < call.attributeCount; ++a) {
      if (!(call.attributeWeights[a] >= 0.0f) || !std::isfinite(call.attributeWeights[a])) {
        return failDropIn(call.resultError, "attribute_weights[%zu] = %g, expected finite and >= 0", a,
                          double(call.attributeWeights[a])),
               false;
      }
    }
  }
  if (!(call.targetError >= 0.0f)) {
    return failDropIn(call.resultError, "target_error = %g, expected >= 0", double(call.targetError)), false;
  }
  for (size_t i = 0; i < call.indexCount; ++i) {
    if (call.indices[i] >= call.vertexCount) {
      return failDropIn(call.resultError, "indices[%zu] = %u but vertex_count is %zu", i, call.indices[i],
                        call.vertexCount),
             false;
    }
  }
  return true;
}

// The caller vertices the indices use, ascending. Sparse sorts the indices (O(k log k), no work per
// unused vertex, as meshoptimizer's Sparse promises); otherwise one flag per vertex.
std::vector<uint32_t> usedVertices(const DropInCall& call) {
  std::vector<uint32_t> used;
  if (call.options & kSparse) {
    used.assign(call.indices, call.indices + call.indexCount);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    return used;
  }
  std::vector<uint8_t> isUsed(call.vertexCount, 0);
  for (size_t i = 0; i < call.indexCount; ++i) isUsed[call.indices[i]] = 1;
  for (size_t v = 0; v < call.vertexCount; ++v) {
    if (isUsed[v]) used.push_back(uint32_t(v));
  }
  return used;
}

uint32_t localIndex(const std::vector<uint32_t>& used, uint32_t vertex) {
  return uint32_t(std::lower_bound(used.begin(), used.end(), vertex) - used.begin());
}

}  // namespace

size_t failDropIn(float* resultError, const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(dropInError, sizeof(dropInError), format, arguments);
  va_end(arguments);
  if (resultError != nullptr) *resultError = 0.0f;
  return 0;
}

void clearDropInError() {
  dropInError[0] = '\0';
}

double largestExtent(const float* positions, size_t stride, const unsigned int* vertices, size_t count) {
  double low[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  double high[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (size_t i = 0; i < count; ++i) {
    float xyz[3];
    std::memcpy(xyz, positionOf(positions, stride, vertices == nullptr ? i : vertices[i]), sizeof(xyz));
    for (int axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(xyz[axis])) continue;  // unused vertices may hold anything
      low[axis] = std::min(low[axis], double(xyz[axis]));
      high[axis] = std::max(high[axis], double(xyz[axis]));
    }
  }
  double extent = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (high[axis] >= low[axis]) extent = std::max(extent, high[axis] - low[axis]);
  }
  return extent;
}

namespace {

// The caller's used vertices as the core's input: positions, the given attributes, and each vertex's
// own index as a hidden group of weight 0 (see the top of this file), in `storage`.
struct CallerMesh {
  std::vector<uint32_t> used;  // local vertex → caller vertex, ascending
  std::vector<float> positions;
  std::vector<float> attributes;
  std::vector<uint8_t> locked;
  std::vector<uint32_t> indices;
  IndexedMeshView view;
  std::vector<float> weights;
};

constexpr uint32_t kIdentityWidth = 2;  // vertex index as (high 16 bits, low 16 bits): exact in float

bool gatherCallerMesh(const DropInCall& call, CallerMesh* out) {
  out->used = usedVertices(call);
  const size_t usedCount = out->used.size();
  const size_t width = call.attributeCount + kIdentityWidth;
  out->positions.resize(usedCount * 3);
  out->attributes.resize(usedCount * width);
  if (call.vertexLock != nullptr) out->locked.resize(usedCount);
  for (size_t local = 0; local < usedCount; ++local) {
    const uint32_t vertex = out->used[local];
    float* position = &out->positions[3 * local];
    std::memcpy(position, positionOf(call.positions, call.positionStride, vertex), 3 * sizeof(float));
    if (!std::isfinite(position[0]) || !std::isfinite(position[1]) || !std::isfinite(position[2])) {
      return failDropIn(call.resultError, "vertex %u: position = (%g, %g, %g) is not finite", vertex,
                        double(position[0]), double(position[1]), double(position[2])),
             false;
    }
    float* row = &out->attributes[local * width];
    if (call.attributeCount > 0) {
      std::memcpy(row, positionOf(call.attributes, call.attributeStride, vertex),
                  call.attributeCount * sizeof(float));
      for (size_t a = 0; a < call.attributeCount; ++a) {
        if (!std::isfinite(row[a])) {
          return failDropIn(call.resultError, "vertex %u: attribute %zu = %g is not finite", vertex, a,
                            double(row[a])),
                 false;
        }
      }
    }
    row[call.attributeCount] = float(vertex >> 16);
    row[call.attributeCount + 1] = float(vertex & 0xFFFFu);
    if (call.vertexLock != nullptr)
      out->locked[local] = (call.vertexLock[vertex] & lodkit_SimplifyVertex_Lock) ? 1 : 0;
  }
  out->indices.resize(call.indexCount);
  for (size_t i = 0; i < call.indexCount; ++i) out->indices[i] = localIndex(out->used, call.indices[i]);
  return true;
}

void describeCallerMesh(const DropInCall& call, CallerMesh* mesh) {
  for (size_t a = 0; a < call.attributeCount; ++a) {
    mesh->view.schema.groups.push_back(makeAttributeGroup(AttributeKind::Generic, 1));
    mesh->weights.push_back(call.attributeWeights[a]);
  }
  mesh->view.schema.groups.push_back(makeAttributeGroup(AttributeKind::Generic, kIdentityWidth));
  mesh->weights.push_back(0.0f);
  mesh->view.positions = mesh->positions.data();
  mesh->view.attributes = mesh->attributes.data();
  mesh->view.vertexCount = mesh->used.size();
  mesh->view.indices = mesh->indices.data();
  mesh->view.indexCount = mesh->indices.size();
  mesh->view.vertexLocked = mesh->locked.empty() ? nullptr : mesh->locked.data();
}

// Error units (see the top of this file): the caller's extent and the core's.
struct ErrorScale {
  double caller = 0.0;
  double core = 0.0;
};

ErrorScale errorScale(const DropInCall& call, const std::vector<uint32_t>& used) {
  ErrorScale scale;
  scale.core = largestExtent(call.positions, call.positionStride, used.data(), used.size());
  scale.caller = (call.options & kSparse)
                     ? scale.core
                     : largestExtent(call.positions, call.positionStride, nullptr, call.vertexCount);
  return scale;
}

SimplifyOptions coreOptions(const DropInCall& call, const CallerMesh& mesh, const ErrorScale& scale,
                            Placement placement) {
  const double targetAbsolute =
      (call.options & kErrorAbsolute) ? double(call.targetError) : double(call.targetError) * scale.caller;
  SimplifyOptions options;
  options.attributeWeights = mesh.weights;
  options.placement = placement;
  options.targetFaces = call.targetIndexCount / 3;
  options.meshoptWeights = true;  // the caller's weights mean what they mean to meshoptimizer
  options.maxError = scale.core > 0.0 ? targetAbsolute / scale.core : 0.0;
  options.lockBorders = (call.options & kLockBorder) != 0;
  options.allowComponentRemoval = (call.options & kPrune) != 0;
  options.permissive = (call.options & lodkit_SimplifyPermissive) != 0;
  return options;
}

// One simplification of the caller's mesh; false (message recorded) when the core refuses it.
bool simplifyCallerMesh(const DropInCall& call, const CallerMesh& mesh, const SimplifyOptions& options,
                        IndexedMesh* simplified, SimplifyResult* result) {
  WedgeMesh wedges;
  Status status = buildWedgeMesh(mesh.view, WeldOptions{}, &wedges, nullptr);
  if (!status.ok()) return failDropIn(call.resultError, "%s", status.message.c_str()), false;
  if (wedges.faceCount() == 0) return true;  // every triangle had zero area: meshoptimizer drops those too
  *result = simplify(&wedges, options);
  if (!result->status.ok()) return failDropIn(call.resultError, "%s", result->status.message.c_str()), false;
  toIndexedMesh(wedges, simplified);
  return true;
}

// meshopt_simplifyWithUpdate writes each output vertex into the caller vertex it came from, so no two
// output vertices may come from one caller vertex. Splitting a non-manifold vertex into fans
// (core/src/manifold_split.h) copies its source to every fan; under optimal placement the fans may move
// apart, which the caller's buffer cannot hold.
bool sourcesDistinct(const IndexedMesh& simplified) {
  std::vector<uint32_t> sources = simplified.sourceVertex;
  std::sort(sources.begin(), sources.end());
  return std::adjacent_find(sources.begin(), sources.end()) == sources.end();
}

void writeBack(const DropInCall& call, const CallerMesh& mesh, const IndexedMesh& simplified) {
  const size_t width = call.attributeCount + kIdentityWidth;
  for (size_t v = 0; v < simplified.vertexCount(); ++v) {
    const uint32_t vertex = mesh.used[simplified.sourceVertex[v]];
    float* position = reinterpret_cast<float*>(reinterpret_cast<unsigned char*>(call.updatedPositions) +
                                               vertex * call.positionStride);
    std::memcpy(position, &simplified.positions[3 * v], 3 * sizeof(float));
    if (call.attributeCount == 0) continue;
    float* row = reinterpret_cast<float*>(reinterpret_cast<unsigned char*>(call.updatedAttributes) +
                                          vertex * call.attributeStride);
    std::memcpy(row, &simplified.attributes[v * width], call.attributeCount * sizeof(float));
  }
}

}  // namespace

// Stages: check → gather the caller's mesh → simplify (with update: optimal placement, falling back to
// endpoints when two output vertices would share a caller vertex) → write indices, data, error.
size_t simplifyDropIn(const DropInCall& call) {
  if (!checkCall(call)) return 0;
  clearDropInError();
  if (call.resultError != nullptr) *call.resultError = 0.0f;
  if (call.indexCount == 0) return 0;
  CallerMesh mesh;
  if (!gatherCallerMesh(call, &mesh)) return 0;
  describeCallerMesh(call, &mesh);
  const ErrorScale scale = errorScale(call, mesh.used);

  const bool update = call.updatedPositions != nullptr;
  IndexedMesh simplified;
  SimplifyResult result;
  Placement placement = update ? Placement::Optimal : Placement::Endpoints;
  if (!simplifyCallerMesh(call, mesh, coreOptions(call, mesh, scale, placement), &simplified, &result))
    return 0;
  if (update && !sourcesDistinct(simplified)) {
    placement = Placement::Endpoints;
    if (!simplifyCallerMesh(call, mesh, coreOptions(call, mesh, scale, placement), &simplified, &result))
      return 0;
  }
  for (size_t i = 0; i < simplified.indices.size(); ++i) {
    call.destination[i] = mesh.used[simplified.sourceVertex[simplified.indices[i]]];
  }
  if (update) writeBack(call, mesh, simplified);
  if (call.resultError != nullptr) {
    // The largest collapse error, the quantity target_error bounds (so result_error ≤ target_error, as
    // with meshoptimizer). With weights on meshoptimizer's balance (meshoptWeights) its attribute term
    // is on meshoptimizer's scale too: 0.3–2.3× its result_error on the calls of
    // tests/capi/drop_in_attributes.test.mjs (it was 20–120× with α = weight).
    const double absolute = result.maxError * result.scale;
    const double reported =
        (call.options & kErrorAbsolute) ? absolute : (scale.caller > 0.0 ? absolute / scale.caller : 0.0);
    *call.resultError = float(reported);
  }
  return simplified.indices.size();
}

}  // namespace lodkit::capi

extern "C" {

size_t lodkit_simplify(unsigned int* destination, const unsigned int* indices, size_t index_count,
                       const float* vertex_positions, size_t vertex_count, size_t vertex_positions_stride,
                       size_t target_index_count, float target_error, unsigned int options,
                       float* result_error) {
  lodkit::capi::DropInCall call = {destination,  indices,
                                   index_count,  vertex_positions,
                                   vertex_count, vertex_positions_stride,
                                   nullptr,      0,
                                   nullptr,      0,
                                   nullptr,      target_index_count,
                                   target_error, options,
                                   result_error};
  return lodkit::capi::simplifyDropIn(call);
}

size_t lodkit_simplifyWithAttributes(unsigned int* destination, const unsigned int* indices,
                                     size_t index_count, const float* vertex_positions, size_t vertex_count,
                                     size_t vertex_positions_stride, const float* vertex_attributes,
                                     size_t vertex_attributes_stride, const float* attribute_weights,
                                     size_t attribute_count, const unsigned char* vertex_lock,
                                     size_t target_index_count, float target_error, unsigned int options,
                                     float* result_error) {
  lodkit::capi::DropInCall call = {destination,       indices,
                                   index_count,       vertex_positions,
                                   vertex_count,      vertex_positions_stride,
                                   vertex_attributes, vertex_attributes_stride,
                                   attribute_weights, attribute_count,
                                   vertex_lock,       target_index_count,
                                   target_error,      options,
                                   result_error};
  return lodkit::capi::simplifyDropIn(call);
}

const char* lodkit_simplify_last_error(void) {
  return lodkit::capi::dropInError;
}

}  // extern "C"
