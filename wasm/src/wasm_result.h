// wasm/src/wasm_result.h — what a LodkitWasmResult holds (the C layer's only output object).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lodkit/status.h"

struct LodkitWasmResult {
  lodkit::Status status;
  std::string report = "{}";  // JSON object
  double error = 0.0;
  std::vector<uint32_t> indices;
  std::vector<float> positions;
  std::vector<float> attributes;
  std::vector<uint32_t> sourceVertex;
  std::vector<uint8_t> bytes;
};

namespace lodkit::wasm {

// A fresh result; the C layer hands its ownership to the caller.
LodkitWasmResult* newResult();

// Sets a failure status and clears every output array, so a failed call never returns partial data.
void fail(LodkitWasmResult* result, Status status);

}  // namespace lodkit::wasm
