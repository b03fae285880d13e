// wasm/src/options_json.h — the JS API's option objects (as JSON text) turned into core structs.
//
// JSON is the carrier because one parser then serves the WASM module and the native reference helper,
// so a bad option is refused with the same message in both. Every function returns InvalidArgument
// naming the key (for example "options.ratio must be a number in [0, 1]") and leaves its outputs
// unspecified on failure.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "lodkit/option_table.h"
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

// The table's rows for the simplify call (lodkit/option_table.h: ratio, targetFaces, maxError, metric,
// memoryless, …, attributeFit), then the keys of kSimplifyMeshKeys and reportProgress; absent keys keep
// the core's defaults.
Status readSimplifyRequest(const nlohmann::json& object, SimplifyRequest* request);

// The table's rows for generateLods, then the keys of kLodsInputKeys.
Status readLodOptions(const nlohmann::json& object, LodOptions* options, std::string* name);

// The keys the simplify call reads besides the table's rows: not rows because they describe the mesh
// (how vertices become wedges, what the attribute floats are, their per-group weights), not LodOptions.
// `weights` here is one α per attribute group (readAttributeWeights), unlike generateLods' row of the
// same name (α per kind, AttributeWeights).
inline constexpr const char* kSimplifyMeshKeys[] = {"attributeLayout", "weights", "weldEpsilon", "keepInputVertices"};
// generateLods' keys besides its rows: the input's name (for messages and format detection).
inline constexpr const char* kLodsInputKeys[] = {"name"};
// The measure call's options (measure_exports.cpp; not rows: the error measure is no part of LodOptions).
// originalLayout and simplifiedLayout come from the meshes, which index.mjs passes itself.
inline constexpr const char* kMeasureKeys[] = {"samples", "seed"};

// {simplify: [keys], lods: [keys], measure: [keys], table: optionTableJson()}: what index.mjs passes to the module (its key
// filters) and what the typings test checks index.d.ts against. reportProgress and resourceNames, which
// index.mjs adds itself, are not listed.
nlohmann::json optionKeysJson();

// Reads weights ({kind: α} applied to every group of that kind, or [α per group]) into one α per group
// of schema; absent kinds get defaultAttributeWeight.
Status readAttributeWeights(const nlohmann::json& object, const char* key, const AttributeSchema& schema,
                            std::vector<float>* weights);

}  // namespace lodkit::wasm
