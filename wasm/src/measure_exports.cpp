// lodkitWasmMeasure (wasm_api.h): two typed-array meshes in, core's measureDeviation, a JSON report out.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>

#include "lodkit/measure.h"
#include "options_json.h"
#include "wasm_api.h"
#include "wasm_result.h"

namespace lodkit::wasm {
namespace {

using nlohmann::json;

// Copies a caller's arrays into the IndexedMesh the measure takes. Sizes are taken as given, so a
// mismatch is reported by measureDeviation with its own message.
Status copyMesh(const char* name, const uint32_t* indices, uint32_t indexCount, const float* positions,
                uint32_t positionCount, const float* attributes, uint32_t attributeCount,
                const AttributeSchema& schema, IndexedMesh* mesh) {
  if ((indexCount > 0 && indices == nullptr) || (positionCount > 0 && positions == nullptr) ||
      (attributeCount > 0 && attributes == nullptr)) {
    return Status::failure(StatusCode::InvalidArgument,
                           std::string(name) + ": indices, positions or attributes is null");
  }
  mesh->schema = schema;
  mesh->indices.assign(indices, indices + indexCount);
  mesh->positions.assign(positions, positions + positionCount);
  mesh->attributes.assign(attributes, attributes + attributeCount);
  return Status::success();
}

json oneSidedToJson(const OneSidedDistance& distance) {
  return {{"samples", distance.samples}, {"rms", distance.rms}, {"max", distance.max}};
}

json measureToJson(const MeasureResult& measured) {
  json attributes = json::array();
  for (const AttributeDeviation& deviation : measured.attributes) {
    json entry = {{"kind", attributeKindName(deviation.kind)},
                  {"width", deviation.width},
                  {"rms", deviation.rms},
                  {"max", deviation.max}};
    if (deviation.kind == AttributeKind::Normal || deviation.kind == AttributeKind::Tangent) {
      entry["meanAngleDeg"] = deviation.meanAngleDegrees;
      entry["maxAngleDeg"] = deviation.maxAngleDegrees;
    }
    attributes.push_back(std::move(entry));
  }
  return {{"geometricRms", measured.rmsDistance},
          {"geometricMax", measured.maxDistance},
          {"relativeRms", measured.relativeRmsDistance},
          {"relativeMax", measured.relativeMaxDistance},
          {"hausdorff", measured.hausdorffDistance},
          {"diagonal", measured.diagonal},
          {"originalToSimplified", oneSidedToJson(measured.originalToSimplified)},
          {"simplifiedToOriginal", oneSidedToJson(measured.simplifiedToOriginal)},
          {"attributes", std::move(attributes)}};
}

}  // namespace
}  // namespace lodkit::wasm

extern "C" LodkitWasmResult* lodkitWasmMeasure(const uint32_t* originalIndices, uint32_t originalIndexCount,
                                               const float* originalPositions, uint32_t originalPositionCount,
                                               const float* originalAttributes, uint32_t originalAttributeCount,
                                               const uint32_t* simplifiedIndices, uint32_t simplifiedIndexCount,
                                               const float* simplifiedPositions, uint32_t simplifiedPositionCount,
                                               const float* simplifiedAttributes, uint32_t simplifiedAttributeCount,
                                               const char* optionsJson) {
  using namespace lodkit;
  using namespace lodkit::wasm;
  LodkitWasmResult* result = newResult();
  nlohmann::json object;
  Status status = parseOptionsObject(optionsJson, &object);
  AttributeSchema originalSchema, simplifiedSchema;
  MeasureOptions options;
  if (status.ok()) status = readAttributeLayout(object, "originalLayout", "options.", &originalSchema);
  if (status.ok()) status = readAttributeLayout(object, "simplifiedLayout", "options.", &simplifiedSchema);
  // kMeasureKeys (options_json.h), which index.mjs hands over.
  if (status.ok()) status = readCount(object, kMeasureKeys[0], 1, &options.samples);
  if (status.ok()) status = readSeed(object, kMeasureKeys[1], &options.seed);
  IndexedMesh original, simplified;
  if (status.ok()) {
    status = copyMesh("original", originalIndices, originalIndexCount, originalPositions, originalPositionCount,
                      originalAttributes, originalAttributeCount, originalSchema, &original);
  }
  if (status.ok()) {
    status = copyMesh("simplified", simplifiedIndices, simplifiedIndexCount, simplifiedPositions,
                      simplifiedPositionCount, simplifiedAttributes, simplifiedAttributeCount, simplifiedSchema,
                      &simplified);
  }
  if (!status.ok()) {
    fail(result, std::move(status));
    return result;
  }
  MeasureResult measured = measureDeviation(original, simplified, options);
  if (!measured.status.ok()) {
    fail(result, std::move(measured.status));
    return result;
  }
  result->error = measured.rmsDistance;
  result->report = measureToJson(measured).dump();
  return result;
}
