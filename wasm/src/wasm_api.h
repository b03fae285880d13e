// wasm/src/wasm_api.h — the plain C layer the WebAssembly module exports (called from wasm/js/ through
// cwrap and HEAP views). The same functions are compiled natively into wasm/test/native's reference
// helper, so "WASM equals native" compares one code path built twice.
//
// Conventions, for every function below:
// - Input arrays are borrowed for the duration of the call (the JS side malloc's them, fills them through
//   HEAP views and frees them after the call); nothing is kept.
// - Options travel as a JSON object (UTF-8, NUL-terminated): the JS API's option object, stringified.
//   Unknown keys are ignored; a known key with a wrong type or out of range is an InvalidArgument naming
//   the key.
// - Every call returns a LodkitWasmResult the caller must release with lodkitWasmResultFree (never null
//   natively; under WASM null only when even the result could not be allocated, which JS reports as out
//   of memory). A failed call has status != 0 and a message; its arrays are empty.
// - Running out of memory inside a call aborts the WASM instance (no exceptions): before aborting, the
//   new-handler sets the word at lodkitWasmAbortReasonAddress() to 1 so JS can say "out of memory".
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" {

struct LodkitWasmResult;

// Installs the out-of-memory handler. Returns the address of a 32-bit word: 0 while all is well, 1 once
// an allocation has failed (the instance aborts right after setting it). Call once after instantiation.
uint32_t* lodkitWasmInit();

// Simplifies an indexed triangle list (core: buildWedgeMesh → simplify → toIndexedMesh).
// indices: indexCount (a multiple of 3); positions: positionCount floats, 3 per vertex; attributes:
// attributeCount floats, m per vertex, where m is the sum of the widths in options.attributeLayout (null
// and 0 when m = 0). Counts that disagree are a SizeMismatch naming the arrays.
// Options (all optional): ratio, targetFaces, maxError (relative to the largest bounding-box extent),
// metric ("hoppe99" | "gh98" | "gh97"), memoryless, preserveVolume, lockBorder, placement ("optimal" |
// "endpoints"), attributeLayout [{kind, width}], weights {kind: α} or [α per group], weldEpsilon,
// boundaryWeight, sharpEdgeWeight, maxNormalRotationDeg, allowComponentRemoval, keepInputVertices
// (corners of different input vertices stay different wedges: the meshoptimizer-shaped API's
// "indices refer to the input vertices" needs it), reportProgress.
// vertexLocked: optional, vertexCount flags.
// Output: indices, positions, attributes, sourceVertex (input vertex each output vertex came from),
// error (largest collapse error, relative) and a JSON report.
LodkitWasmResult* lodkitWasmSimplify(const uint32_t* indices, uint32_t indexCount, const float* positions,
                                     uint32_t positionCount, const float* attributes, uint32_t attributeCount,
                                     const uint8_t* vertexLocked, const char* optionsJson);

// Measures how far `simplified` deviates from `original` (core: measureDeviation, see measure.h for the
// preconditions and their messages). Each mesh: indexCount indices, positionCount floats (3 per
// vertex) and attributeCount floats (m per vertex, m from options.originalLayout /
// options.simplifiedLayout, arrays of {kind, width} like attributeLayout; null and 0 when m = 0). Options: samples (default 1,000,000), seed.
// Output: the report JSON only: {geometricRms, geometricMax, relativeRms, relativeMax, hausdorff,
// diagonal, originalToSimplified {samples, rms, max}, simplifiedToOriginal, attributes [{kind, width,
// rms, max, meanAngleDeg, maxAngleDeg}]} (angles for normal and tangent groups only).
LodkitWasmResult* lodkitWasmMeasure(const uint32_t* originalIndices, uint32_t originalIndexCount,
                                    const float* originalPositions, uint32_t originalPositionCount,
                                    const float* originalAttributes, uint32_t originalAttributeCount,
                                    const uint32_t* simplifiedIndices, uint32_t simplifiedIndexCount,
                                    const float* simplifiedPositions, uint32_t simplifiedPositionCount,
                                    const float* simplifiedAttributes, uint32_t simplifiedAttributeCount,
                                    const char* optionsJson);

// Runs the glTF pipeline on an asset in memory: bytes is a .glb or .gltf (byteCount bytes); its side
// files (buffers, images) are resourceCount arrays resourceData[i] of resourceSizes[i] bytes, named by
// options.resourceNames[i] (URIs as the glTF writes them). Options: name (for messages and format
// detection, default "input.glb"), reportProgress and the option table's generateLods rows
// (lodkit/option_table.h: levels, errors, layout, metric, …, screenHeightPixels).
// Output: the .glb in the result's bytes; the report JSON {meshes: [{mesh, name, boundingRadius,
// diagonal, levels: [{level, triangles, vertices, targetRatio, errorBound, simplifierError, rmsError,
// maxError, relativeRmsError, acmrBefore, acmrAfter, seconds, screenCoverage}]}], warnings}.
LodkitWasmResult* lodkitWasmGenerateLods(const uint8_t* bytes, uint32_t byteCount, const uint8_t* const* resourceData,
                                         const uint32_t* resourceSizes, uint32_t resourceCount,
                                         const char* optionsJson);

// The option keys the calls read, as JSON text that lives as long as the module: {simplify: [keys],
// lods: [keys], measure: [keys], table: [{key, cli, kind, uses, expected, default, doc}]} (options_json.h, optionKeysJson).
// index.mjs filters an options object to these keys; the typings test checks index.d.ts against table.
const char* lodkitWasmOptionTable();

// Result accessors. Pointers stay valid until lodkitWasmResultFree; counts are in elements.
int32_t lodkitWasmResultStatus(const LodkitWasmResult* result);  // lodkit::StatusCode as an integer
const char* lodkitWasmResultMessage(const LodkitWasmResult* result);
const char* lodkitWasmResultReport(const LodkitWasmResult* result);  // JSON object, "{}" when none
double lodkitWasmResultError(const LodkitWasmResult* result);
const uint32_t* lodkitWasmResultIndices(const LodkitWasmResult* result);
uint32_t lodkitWasmResultIndexCount(const LodkitWasmResult* result);
const float* lodkitWasmResultPositions(const LodkitWasmResult* result);
uint32_t lodkitWasmResultPositionCount(const LodkitWasmResult* result);  // floats (3 per vertex)
const float* lodkitWasmResultAttributes(const LodkitWasmResult* result);
uint32_t lodkitWasmResultAttributeCount(const LodkitWasmResult* result);  // floats
const uint32_t* lodkitWasmResultSourceVertex(const LodkitWasmResult* result);
uint32_t lodkitWasmResultSourceVertexCount(const LodkitWasmResult* result);
const uint8_t* lodkitWasmResultBytes(const LodkitWasmResult* result);  // generateLods' .glb
uint32_t lodkitWasmResultByteCount(const LodkitWasmResult* result);
void lodkitWasmResultFree(LodkitWasmResult* result);

}  // extern "C"
