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

// A list of finite numbers under key (absent: *out unchanged).
Status readNumberList(const json& object, const char* key, double lowest, double highest, std::vector<double>* out) {
  auto found = object.find(key);
  if (found == object.end() || found->is_null()) return Status::success();
  const std::string name = "options." + std::string(key);
  if (!found->is_array() || found->empty()) return invalid(name + " must be a non-empty array of numbers");
  out->clear();
  for (size_t i = 0; i < found->size(); ++i) {
    const json& value = (*found)[i];
    if (!value.is_number() || value.get<double>() < lowest || value.get<double>() > highest) {
      return invalid(name + "[" + std::to_string(i) + "] = " + value.dump() + " is not a number in [" +
                     json(lowest).dump() + ", " + json(highest).dump() + "]");
    }
    out->push_back(value.get<double>());
  }
  return Status::success();
}

// weights: {normal, color, texcoord, tangent, weight, morph} → AttributeWeights (absent: the defaults).
Status readLodWeights(const json& object, AttributeWeights* weights) {
  auto found = object.find("weights");
  if (found == object.end() || found->is_null()) return Status::success();
  if (!found->is_object()) return invalid("options.weights must be an object {kind: weight}");
  const std::pair<const char*, float*> kinds[] = {{"normal", &weights->normal},   {"color", &weights->color},
                                                  {"texcoord", &weights->texcoord}, {"tangent", &weights->tangent},
                                                  {"weight", &weights->weight},   {"morph", &weights->morph}};
  for (auto entry = found->begin(); entry != found->end(); ++entry) {
    auto kind = std::find_if(std::begin(kinds), std::end(kinds),
                             [&](const std::pair<const char*, float*>& k) { return entry.key() == k.first; });
    if (kind == std::end(kinds)) {
      return invalid("options.weights." + entry.key() + " is not one of normal, color, texcoord, tangent, weight, morph");
    }
    if (!entry->is_number() || entry->get<double>() < 0) {
      return invalid("options.weights." + entry.key() + " = " + entry->dump() + " is not a number >= 0");
    }
    *kind->second = entry->get<float>();
  }
  return Status::success();
}

Status readLodOptions(const json& object, LodOptions* options, std::string* name) {
  Status status;
  if (!(status = readNumberList(object, "levels", 0.0, 1.0, &options->ratios)).ok()) return status;
  if (!(status = readNumberList(object, "errors", 0.0, 1e300, &options->errors)).ok()) return status;
  if (!(status = readMetric(object, "metric", &options->simplify.metric)).ok()) return status;
  if (!(status = readLodWeights(object, &options->weights)).ok()) return status;
  if (!(status = readCount(object, "measureSamples", 0, &options->measureSamples)).ok()) return status;
  if (!(status = readBoolean(object, "memoryless", &options->simplify.memoryless)).ok()) return status;
  if (!(status = readBoolean(object, "preserveVolume", &options->simplify.preserveVolume)).ok()) return status;
  if (!(status = readBoolean(object, "keepStraightBorders", &options->simplify.keepStraightBorders)).ok()) return status;
  if (!(status = readBoolean(object, "refineEndpoints", &options->simplify.refineEndpoints)).ok()) return status;
  if (!(status = readBoolean(object, "allowSloppy", &options->simplify.allowSloppy)).ok()) return status;
  if (!(status = readBoolean(object, "attributeFit", &options->attributeFit)).ok()) return status;
  if (!(status = readBoolean(object, "optimizeOverdraw", &options->optimizeOverdraw)).ok()) return status;
  if (!(status = readNumber(object, "pixelTolerance", 0.0, 1e9, &options->pixelTolerance)).ok()) return status;
  if (!(status = readNumber(object, "screenHeightPixels", 1.0, 1e9, &options->screenHeightPixels)).ok()) return status;
  auto layout = object.find("layout");
  bool placementGiven = object.contains("placement") && !object["placement"].is_null();
  if (layout != object.end() && !layout->is_null()) {
    const std::string value = layout->is_string() ? layout->get<std::string>() : std::string();
    if (value == "msft_lod") {
      options->layout = LodLayout::MsftLod;
    } else if (value == "nodes") {
      options->layout = LodLayout::Nodes;
    } else if (value == "shared-vertices") {
      // Index-only levels over one vertex buffer need output vertices that are input vertices (as the
      // CLI does when --placement is not given).
      options->layout = LodLayout::SharedVertices;
      if (!placementGiven) options->simplify.placement = Placement::Endpoints;
    } else {
      return invalid("options.layout = " + layout->dump() + " is not one of msft_lod, nodes, shared-vertices");
    }
  }
  if (placementGiven) {
    const json& placement = object["placement"];
    const std::string value = placement.is_string() ? placement.get<std::string>() : std::string();
    if (value == "optimal") {
      options->simplify.placement = Placement::Optimal;
    } else if (value == "endpoints") {
      options->simplify.placement = Placement::Endpoints;
    } else {
      return invalid("options.placement = " + placement.dump() + " is not one of optimal, endpoints");
    }
  }
  auto nameValue = object.find("name");
  if (nameValue != object.end() && !nameValue->is_null()) {
    if (!nameValue->is_string() || nameValue->get_ref<const std::string&>().empty()) {
      return invalid("options.name must be a non-empty string");
    }
    *name = nameValue->get<std::string>();
  }
  return Status::success();
}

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
