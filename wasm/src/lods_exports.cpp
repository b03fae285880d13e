// lodkitWasmGenerateLods (wasm_api.h): a glTF/GLB in bytes (side files from memory), the pipeline's LOD
// chains (lodkit/pipeline.h), a GLB out in bytes — what `lodkit lods` does, without a filesystem.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "host.h"
#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/report_json.h"
#include "lodkit/resources.h"
#include "lodkit/writers.h"
#include "options_json.h"
#include "wasm_api.h"
#include "wasm_result.h"

namespace lodkit::wasm {
namespace {

using nlohmann::json;

Status invalid(std::string message) { return Status::failure(StatusCode::InvalidArgument, std::move(message)); }

json lodsToJson(const Asset& asset, const std::vector<MeshLods>& lods) {
  json meshes = json::array();
  for (const MeshLods& chain : lods) {
    json levels = json::array();
    for (size_t level = 0; level < chain.reports.size(); ++level) levels.push_back(levelReportJson(chain.reports[level], level));
    const std::string name = chain.mesh >= 0 && size_t(chain.mesh) < asset.meshes.size() ? asset.meshes[chain.mesh].name : "";
    meshes.push_back({{"mesh", chain.mesh},
                      {"name", name},
                      {"boundingRadius", chain.boundingRadius},
                      {"diagonal", chain.diagonal},
                      {"levels", std::move(levels)}});
  }
  std::vector<std::string> warnings = asset.warnings;
  for (std::string& warning : levelWarnings(asset, lods)) warnings.push_back(std::move(warning));
  return {{"meshes", std::move(meshes)}, {"warnings", std::move(warnings)}};
}

// The pipeline reports (mesh, mesh count, fraction of that mesh); the host wants one fraction.
bool reportPipelineProgress(size_t mesh, size_t meshCount, double fraction, void*) {
  const double overall = (double(mesh) + std::min(std::max(fraction, 0.0), 1.0)) / double(std::max<size_t>(meshCount, 1));
  return hostReportProgress(overall);
}

void runGenerateLods(const uint8_t* bytes, uint32_t byteCount, const uint8_t* const* resourceData,
                     const uint32_t* resourceSizes, uint32_t resourceCount, const char* optionsJson,
                     LodkitWasmResult* result) {
  json object;
  Status status = parseOptionsObject(optionsJson, &object);
  LodOptions options;
  std::string name = "input.glb";
  if (status.ok()) status = readLodOptions(object, &options, &name);
  if (!status.ok()) return fail(result, std::move(status));
  bool reportProgress = false;
  status = readBoolean(object, "reportProgress", &reportProgress);
  if (!status.ok()) return fail(result, std::move(status));

  std::map<std::string, std::vector<uint8_t>> files;
  auto names = object.find("resourceNames");
  const size_t nameCount = names != object.end() && names->is_array() ? names->size() : 0;
  if (nameCount != resourceCount) {
    return fail(result, invalid("options.resourceNames has " + std::to_string(nameCount) + " names for " +
                                std::to_string(resourceCount) + " resources"));
  }
  for (uint32_t i = 0; i < resourceCount; ++i) {
    const json& resourceName = (*names)[i];
    if (!resourceName.is_string()) return fail(result, invalid("options.resourceNames[" + std::to_string(i) + "] is not a string"));
    if (resourceSizes[i] > 0 && resourceData[i] == nullptr) return fail(result, invalid("resource data is null"));
    files[resourceName.get<std::string>()].assign(resourceData[i], resourceData[i] + resourceSizes[i]);
  }
  std::unique_ptr<ResourceProvider> resources = makeMemoryResources(std::move(files));

  if (byteCount > 0 && bytes == nullptr) return fail(result, invalid("bytes is null"));
  Asset asset;
  status = readAsset(name, std::vector<uint8_t>(bytes, bytes + byteCount), resources.get(), &asset);
  if (!status.ok()) return fail(result, std::move(status));
  std::vector<MeshLods> lods;
  status = buildLods(asset, options, &lods, reportProgress ? reportPipelineProgress : nullptr, nullptr);
  if (!status.ok()) return fail(result, std::move(status));
  status = writeAsset(asset, lods, options.layout, OutputFormat::Glb, &result->bytes);
  if (!status.ok()) return fail(result, std::move(status));
  result->report = lodsToJson(asset, lods).dump();
}

}  // namespace
}  // namespace lodkit::wasm

extern "C" LodkitWasmResult* lodkitWasmGenerateLods(const uint8_t* bytes, uint32_t byteCount,
                                                    const uint8_t* const* resourceData, const uint32_t* resourceSizes,
                                                    uint32_t resourceCount, const char* optionsJson) {
  LodkitWasmResult* result = lodkit::wasm::newResult();
  lodkit::wasm::runGenerateLods(bytes, byteCount, resourceData, resourceSizes, resourceCount, optionsJson, result);
  return result;
}
