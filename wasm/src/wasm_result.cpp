// The result object, its accessors and the out-of-memory hook of the C layer (wasm_api.h).
#include <cstdlib>
#include <new>
#include <utility>

#include "wasm_api.h"
#include "wasm_result.h"

namespace {

// 1 once an allocation failed. Under WASM the instance aborts right after (no exceptions to unwind
// with), and the JS side reads this word to tell "out of memory" from any other abort.
uint32_t abortReason = 0;

void onOutOfMemory() {
  abortReason = 1;
  std::abort();
}

}  // namespace

namespace lodkit::wasm {

LodkitWasmResult* newResult() { return new LodkitWasmResult(); }

void fail(LodkitWasmResult* result, Status status) {
  result->status = std::move(status);
  result->report = "{}";
  result->error = 0.0;
  result->indices = {};
  result->positions = {};
  result->attributes = {};
  result->sourceVertex = {};
  result->bytes = {};
}

}  // namespace lodkit::wasm

extern "C" {

uint32_t* lodkitWasmInit() {
  std::set_new_handler(onOutOfMemory);
  return &abortReason;
}

int32_t lodkitWasmResultStatus(const LodkitWasmResult* result) { return int32_t(result->status.code); }
const char* lodkitWasmResultMessage(const LodkitWasmResult* result) { return result->status.message.c_str(); }
const char* lodkitWasmResultReport(const LodkitWasmResult* result) { return result->report.c_str(); }
double lodkitWasmResultError(const LodkitWasmResult* result) { return result->error; }
const uint32_t* lodkitWasmResultIndices(const LodkitWasmResult* result) { return result->indices.data(); }
uint32_t lodkitWasmResultIndexCount(const LodkitWasmResult* result) { return uint32_t(result->indices.size()); }
const float* lodkitWasmResultPositions(const LodkitWasmResult* result) { return result->positions.data(); }
uint32_t lodkitWasmResultPositionCount(const LodkitWasmResult* result) {
  return uint32_t(result->positions.size());
}
const float* lodkitWasmResultAttributes(const LodkitWasmResult* result) { return result->attributes.data(); }
uint32_t lodkitWasmResultAttributeCount(const LodkitWasmResult* result) {
  return uint32_t(result->attributes.size());
}
const uint32_t* lodkitWasmResultSourceVertex(const LodkitWasmResult* result) {
  return result->sourceVertex.data();
}
uint32_t lodkitWasmResultSourceVertexCount(const LodkitWasmResult* result) {
  return uint32_t(result->sourceVertex.size());
}
const uint8_t* lodkitWasmResultBytes(const LodkitWasmResult* result) { return result->bytes.data(); }
uint32_t lodkitWasmResultByteCount(const LodkitWasmResult* result) { return uint32_t(result->bytes.size()); }
void lodkitWasmResultFree(LodkitWasmResult* result) { delete result; }

}  // extern "C"
