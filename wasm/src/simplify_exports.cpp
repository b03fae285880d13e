// lodkitWasmSimplify (wasm_api.h): typed arrays in, core's buildWedgeMesh → simplify → toIndexedMesh,
// typed arrays out.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "host.h"
#include "lodkit/attribute_fit.h"
#include "lodkit/simplify.h"
#include "lodkit/wedge_mesh.h"
#include "options_json.h"
#include "wasm_api.h"
#include "wasm_result.h"

namespace lodkit::wasm {
namespace {

using nlohmann::json;

// keepInputVertices: the core merges corners of bitwise-equal position and attributes into one wedge,
// which would let a meshoptimizer-style caller's index-split vertices (a UV seam it did not pass the
// UVs of) share a wedge, and then output indices could name the wrong side of the seam. A hidden
// generic group of width 1 holding each vertex's own index keeps every input vertex a wedge of its
// own; its weight 0 keeps it out of every quadric, and Endpoints placement copies it untouched.
// A float holds integers exactly up to 2^24, hence the limit.
constexpr uint32_t kMaxKeptVertices = 1u << 24;

json rejectionsToJson(const RejectionCounts& rejected) {
  json counts = json::object();
  for (const NamedCount& count : namedRejections(rejected)) counts[count.name] = count.count;
  return counts;
}

json reportToJson(const BuildReport& build, const SimplifyResult& simplified,
                  const std::vector<float>& weights, bool attributesFitted) {
  return {{"attributeWeights", weights},
          {"attributesFitted", attributesFitted},
          {"build",
           {{"inputVertices", build.inputVertices}, {"vertices", build.vertices}, {"wedges", build.wedges},
            {"faces", build.faces}, {"degenerateFaces", build.degenerateFaces}}},
          {"stopReason", stopReasonName(simplified.stopReason)},
          {"stopNote", describeStop(simplified)},
          {"initialFaces", simplified.initialFaces},
          {"targetFaces", simplified.targetFaces},
          {"finalFaces", simplified.finalFaces},
          {"collapses", simplified.collapses},
          {"finalError", simplified.finalError},
          {"maxError", simplified.maxError},
          {"scale", simplified.scale},
          {"refinedVertices", simplified.refinedVertices},
          {"splitVertices", simplified.splitVertices},
          {"clustered", simplified.clustered},
          {"rejected", rejectionsToJson(simplified.rejected)}};
}

// Appends the hidden per-vertex index group (see kMaxKeptVertices) to attributes.
std::vector<float> withVertexIdentity(const float* attributes, uint32_t vertexCount, uint32_t width) {
  std::vector<float> widened(size_t(vertexCount) * (width + 1));
  for (uint32_t vertex = 0; vertex < vertexCount; ++vertex) {
    for (uint32_t i = 0; i < width; ++i) widened[size_t(vertex) * (width + 1) + i] = attributes[size_t(vertex) * width + i];
    widened[size_t(vertex) * (width + 1) + width] = float(vertex);
  }
  return widened;
}

// Drops the hidden last float of every output vertex again.
std::vector<float> withoutVertexIdentity(const std::vector<float>& attributes, uint32_t width) {
  const size_t vertexCount = attributes.size() / (width + 1);
  std::vector<float> narrowed(vertexCount * width);
  for (size_t vertex = 0; vertex < vertexCount; ++vertex) {
    for (uint32_t i = 0; i < width; ++i) narrowed[vertex * width + i] = attributes[vertex * (width + 1) + i];
  }
  return narrowed;
}

void runSimplify(const uint32_t* indices, uint32_t indexCount, const float* positions, uint32_t positionCount,
                 const float* attributes, uint32_t attributeCount, const uint8_t* vertexLocked,
                 const char* optionsJson, LodkitWasmResult* result) {
  json object;
  Status status = parseOptionsObject(optionsJson, &object);
  SimplifyRequest request;
  if (status.ok()) status = readSimplifyRequest(object, &request);
  if (!status.ok()) return fail(result, std::move(status));

  const uint32_t width = request.schema.totalWidth();
  if (positionCount % 3 != 0) {
    return fail(result, Status::failure(StatusCode::SizeMismatch, "positions has " + std::to_string(positionCount) +
                                                                      " floats, not a multiple of 3"));
  }
  const uint32_t vertexCount = positionCount / 3;
  if (uint64_t(attributeCount) != uint64_t(vertexCount) * width) {
    return fail(result, Status::failure(StatusCode::SizeMismatch,
                                        "attributes has " + std::to_string(attributeCount) + " floats but " +
                                            std::to_string(vertexCount) + " vertices × " + std::to_string(width) +
                                            " floats (attributeLayout) need " +
                                            std::to_string(uint64_t(vertexCount) * width)));
  }
  IndexedMeshView view;
  view.positions = positions;
  view.attributes = attributes;
  view.vertexCount = vertexCount;
  view.indices = indices;
  view.indexCount = indexCount;
  view.vertexLocked = vertexLocked;
  view.schema = request.schema;

  // The α of each group, resolved here (as the core would) so the report can say which were used. The
  // defaults are α already: meshoptWeights applies to given weights only, as in the core.
  if (request.options.attributeWeights.empty()) {
    for (const AttributeGroup& group : request.schema.groups) {
      request.options.attributeWeights.push_back(defaultAttributeWeight(group.kind));
    }
    request.options.meshoptWeights = false;
  }
  std::vector<float> weightsUsed = request.options.attributeWeights;

  std::vector<float> widened;
  if (request.keepInputVertices) {
    if (vertexCount > kMaxKeptVertices) {
      return fail(result, Status::failure(StatusCode::InvalidArgument,
                                          std::to_string(vertexCount) +
                                              " vertices: output indices into the input are limited to 2^24 vertices"));
    }
    widened = withVertexIdentity(attributes, vertexCount, width);
    view.attributes = widened.data();
    view.schema.groups.push_back(makeAttributeGroup(AttributeKind::Generic, 1));
    request.options.attributeWeights.push_back(0.0f);
  }
  if (request.reportProgress) request.options.progress = hostReportProgress;

  WedgeMesh mesh;
  BuildReport build;
  status = buildWedgeMesh(view, request.weld, &mesh, &build);
  if (!status.ok()) return fail(result, std::move(status));
  SimplifyResult simplified = simplify(&mesh, request.options);
  if (!simplified.status.ok()) return fail(result, std::move(simplified.status));

  IndexedMesh out;
  toIndexedMesh(mesh, &out);
  const bool fit = request.attributeFit && request.options.placement == Placement::Optimal &&
                   !view.schema.groups.empty() && !out.indices.empty();
  if (fit) {
    IndexedMesh input;
    input.schema = view.schema;
    input.positions.assign(positions, positions + size_t(vertexCount) * 3);
    const size_t floats = size_t(vertexCount) * view.schema.totalWidth();
    input.attributes.assign(view.attributes, view.attributes + floats);
    input.indices.assign(indices, indices + indexCount);
    AttributeFitOptions fitOptions;
    for (size_t g = 0; g < view.schema.groups.size(); ++g)  // not skin weights, not the hidden vertex index
      fitOptions.fitGroups.push_back(view.schema.groups[g].kind != AttributeKind::Weight &&
                                     !(request.keepInputVertices && g + 1 == view.schema.groups.size()));
    AttributeFitResult fitted = fitAttributes(input, &out, fitOptions);
    if (!fitted.status.ok()) return fail(result, std::move(fitted.status));
  }
  result->indices = std::move(out.indices);
  result->positions = std::move(out.positions);
  result->attributes = request.keepInputVertices ? withoutVertexIdentity(out.attributes, width)
                                                 : std::move(out.attributes);
  result->sourceVertex = std::move(out.sourceVertex);
  result->error = simplified.maxError;
  for (float& weight : weightsUsed) weight = float(weight * simplified.attributeWeightScale);
  result->report = reportToJson(build, simplified, weightsUsed, fit).dump();
}

}  // namespace
}  // namespace lodkit::wasm

extern "C" LodkitWasmResult* lodkitWasmSimplify(const uint32_t* indices, uint32_t indexCount,
                                                const float* positions, uint32_t positionCount,
                                                const float* attributes, uint32_t attributeCount,
                                                const uint8_t* vertexLocked, const char* optionsJson) {
  LodkitWasmResult* result = lodkit::wasm::newResult();
  lodkit::wasm::runSimplify(indices, indexCount, positions, positionCount, attributes, attributeCount, vertexLocked,
                            optionsJson, result);
  return result;
}
