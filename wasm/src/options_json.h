// wasm/src/options_json.h — the JS API's option objects (as JSON text) turned into core structs.
//
// JSON is the carrier because one parser then serves the WASM module and the native reference helper,
// so a bad option is refused with the same message in both. Every function returns InvalidArgument
// naming the key (for example "options.ratio = 1.5 is not in [0, 1]") and leaves its outputs
// unspecified on failure.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "lodkit/simplify.h"
#include "lodkit/status.h"
#include "lodkit/wedge_mesh.h"

namespace lodkit::wasm {

// Reads a JSON object from text; "" and "null" give an empty object.
Status parseOptionsObject(const char* text, nlohmann::json* object);

// A finite number in [lowest, highest] under key; absent (or null): *out unchanged.
Status readNumber(const nlohmann::json& object, const char* key, double lowest, double highest, double* out);

// true or false under key; absent (or null): *out unchanged.
Status readBoolean(const nlohmann::json& object, const char* key, bool* out);

// attributeLayout: [{kind: "normal"|"color"|"texcoord"|"tangent"|"weight"|"generic", width: 1..16}],
// under the given key of object (absent: no attributes). prefix names the object in messages.
Status readAttributeLayout(const nlohmann::json& object, const char* key, const std::string& prefix,
                           AttributeSchema* schema);

// A whole number >= lowest (and below 2^53, the largest JS integer) under key; absent: unchanged.
Status readCount(const nlohmann::json& object, const char* key, size_t lowest, size_t* out);

// A seed: a whole number in [0, 2^53); absent: unchanged.
Status readSeed(const nlohmann::json& object, const char* key, uint64_t* out);

// Everything simplify takes besides the mesh.
struct SimplifyRequest {
  SimplifyOptions options;  // progress left empty: the caller installs it when reportProgress is set
  AttributeSchema schema;
  WeldOptions weld;
  bool keepInputVertices = false;  // corners of different input vertices never share a wedge
  bool reportProgress = false;     // call hostReportProgress (and so allow cancellation)
  bool attributeFit = false;       // refit attributes against the input afterwards (lodkit/attribute_fit.h)
};

// Reads ratio, targetFaces, maxError, metric, memoryless, preserveVolume, lockBorder, placement,
// attributeLayout, weights, weldEpsilon, boundaryWeight, sharpEdgeWeight, maxNormalRotationDeg,
// allowComponentRemoval, keepInputVertices, attributeFit and reportProgress; absent keys keep the core's
// defaults.
Status readSimplifyRequest(const nlohmann::json& object, SimplifyRequest* request);

// Parses "hoppe99" | "gh98" | "gh97".
Status readMetric(const nlohmann::json& object, const char* key, Metric* metric);

// Reads weights ({kind: α} applied to every group of that kind, or [α per group]) into one α per group
// of schema; absent kinds get defaultAttributeWeight.
Status readAttributeWeights(const nlohmann::json& object, const char* key, const AttributeSchema& schema,
                            std::vector<float>* weights);

}  // namespace lodkit::wasm
