// lodkit_wasm_reference REQUEST RESPONSE — runs one call of the C layer (wasm/src/wasm_api.h) natively,
// so the node tests can compare the WebAssembly module's output with native output byte for byte.
//
// Both files have the same framing (written and read by wasm/test/reference.mjs):
//   "LKW1", uint32 header length (little-endian), a JSON header, then the arrays the header lists in
//   header.arrays = [{name, bytes}], back to back.
// Request header: {command: "simplify", options: {...}}, arrays indices (uint32),
//   positions (float32), optional attributes (float32) and vertexLocked (uint8); or
//   {command: "measure", options}, arrays originalIndices,
//   originalPositions, originalAttributes, simplifiedIndices, simplifiedPositions, simplifiedAttributes;
//   or {command: "generateLods", options (with resourceNames)}, arrays bytes, resource0, resource1, ...
// Response header: {status, message, error, report, seconds (wall time of the call, for wasm/bench)},
//   arrays indices, positions, attributes, sourceVertex, bytes.
// Exit status: 0 when the response was written (whatever the call's status), 1 on a malformed request.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "wasm_api.h"

namespace {

using nlohmann::json;

struct Message {
  json header;
  std::map<std::string, std::vector<uint8_t>> arrays;
};

bool readMessage(const char* path, Message* message) {
  std::ifstream file(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  uint32_t headerLength = 0;
  if (bytes.size() < 8 || std::memcmp(bytes.data(), "LKW1", 4) != 0) return false;
  std::memcpy(&headerLength, bytes.data() + 4, 4);
  if (headerLength > bytes.size() - 8) return false;
  message->header = json::parse(bytes.begin() + 8, bytes.begin() + 8 + headerLength, nullptr, false);
  if (!message->header.is_object() || !message->header["arrays"].is_array()) return false;
  size_t offset = 8 + size_t(headerLength);
  for (const json& entry : message->header["arrays"]) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() || !entry.contains("bytes") ||
        !entry["bytes"].is_number_unsigned()) {
      return false;
    }
    const size_t length = entry["bytes"].get<size_t>();
    if (length > bytes.size() - offset) return false;
    message->arrays[entry["name"].get<std::string>()].assign(bytes.begin() + offset, bytes.begin() + offset + length);
    offset += length;
  }
  return true;
}

bool writeMessage(const char* path, json header, const std::vector<std::pair<std::string, std::vector<uint8_t>>>& arrays) {
  header["arrays"] = json::array();
  for (const auto& [name, data] : arrays) header["arrays"].push_back({{"name", name}, {"bytes", data.size()}});
  const std::string text = header.dump();
  const uint32_t headerLength = uint32_t(text.size());
  std::ofstream file(path, std::ios::binary);
  file.write("LKW1", 4);
  file.write(reinterpret_cast<const char*>(&headerLength), 4);
  file.write(text.data(), std::streamsize(text.size()));
  for (const auto& entry : arrays) file.write(reinterpret_cast<const char*>(entry.second.data()), std::streamsize(entry.second.size()));
  return bool(file);
}

template <typename T>
const T* arrayOrNull(const Message& message, const char* name) {
  auto found = message.arrays.find(name);
  return found == message.arrays.end() ? nullptr : reinterpret_cast<const T*>(found->second.data());
}

size_t arrayBytes(const Message& message, const char* name) {
  auto found = message.arrays.find(name);
  return found == message.arrays.end() ? 0 : found->second.size();
}

std::vector<uint8_t> bytesOf(const void* data, size_t size) {
  if (size == 0) return {};
  const uint8_t* begin = static_cast<const uint8_t*>(data);
  return std::vector<uint8_t>(begin, begin + size);
}

}  // namespace

int main(int argc, char** argv) {
  Message request;
  if (argc != 3 || !readMessage(argv[1], &request)) {
    std::fprintf(stderr, "usage: lodkit_wasm_reference REQUEST RESPONSE (see reference_main.cpp for the format)\n");
    return 1;
  }
  lodkitWasmInit();
  const json& commandValue = request.header["command"];
  const std::string command = commandValue.is_string() ? commandValue.get<std::string>() : std::string();
  const std::string options = request.header.contains("options") ? request.header["options"].dump() : "{}";
  LodkitWasmResult* result = nullptr;
  const auto started = std::chrono::steady_clock::now();
  if (command == "simplify") {
    result = lodkitWasmSimplify(arrayOrNull<uint32_t>(request, "indices"),
                                uint32_t(arrayBytes(request, "indices") / 4), arrayOrNull<float>(request, "positions"),
                                uint32_t(arrayBytes(request, "positions") / 4), arrayOrNull<float>(request, "attributes"),
                                uint32_t(arrayBytes(request, "attributes") / 4),
                                arrayOrNull<uint8_t>(request, "vertexLocked"), options.c_str());
  } else if (command == "measure") {
    auto floats = [&](const char* name) { return uint32_t(arrayBytes(request, name) / 4); };
    result = lodkitWasmMeasure(
        arrayOrNull<uint32_t>(request, "originalIndices"), floats("originalIndices"),
        arrayOrNull<float>(request, "originalPositions"), floats("originalPositions"),
        arrayOrNull<float>(request, "originalAttributes"), floats("originalAttributes"),
        arrayOrNull<uint32_t>(request, "simplifiedIndices"), floats("simplifiedIndices"),
        arrayOrNull<float>(request, "simplifiedPositions"), floats("simplifiedPositions"),
        arrayOrNull<float>(request, "simplifiedAttributes"), floats("simplifiedAttributes"), options.c_str());
  } else if (command == "generateLods") {
    // Side files travel as arrays "resource0", "resource1", ... in options.resourceNames order.
    const json& names = request.header["options"]["resourceNames"];
    std::vector<const uint8_t*> data;
    std::vector<uint32_t> sizes;
    for (size_t i = 0; names.is_array() && i < names.size(); ++i) {
      const std::string key = "resource" + std::to_string(i);
      data.push_back(arrayOrNull<uint8_t>(request, key.c_str()));
      sizes.push_back(uint32_t(arrayBytes(request, key.c_str())));
    }
    result = lodkitWasmGenerateLods(arrayOrNull<uint8_t>(request, "bytes"), uint32_t(arrayBytes(request, "bytes")),
                                    data.data(), sizes.data(), uint32_t(data.size()), options.c_str());
  } else {
    std::fprintf(stderr, "lodkit_wasm_reference: unknown command '%s'\n", command.c_str());
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  json header = {{"status", lodkitWasmResultStatus(result)},
                 {"seconds", seconds},
                 {"message", lodkitWasmResultMessage(result)},
                 {"error", lodkitWasmResultError(result)},
                 {"report", json::parse(lodkitWasmResultReport(result), nullptr, false)}};
  const bool written = writeMessage(
      argv[2], header,
      {{"indices", bytesOf(lodkitWasmResultIndices(result), lodkitWasmResultIndexCount(result) * 4)},
       {"positions", bytesOf(lodkitWasmResultPositions(result), lodkitWasmResultPositionCount(result) * 4)},
       {"attributes", bytesOf(lodkitWasmResultAttributes(result), lodkitWasmResultAttributeCount(result) * 4)},
       {"sourceVertex", bytesOf(lodkitWasmResultSourceVertex(result), lodkitWasmResultSourceVertexCount(result) * 4)},
       {"bytes", bytesOf(lodkitWasmResultBytes(result), lodkitWasmResultByteCount(result))}});
  lodkitWasmResultFree(result);
  return written ? 0 : 1;
}
