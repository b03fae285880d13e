// asset_write.cpp — lodkit_asset_write: a loaded asset's LOD chains written as glTF/GLB/OBJ by the
// pipeline, as `lodkit lods` writes them (lodkit/pipeline.h builds the chains, lodkit/writers.h the file).
#include <filesystem>
#include <string>
#include <vector>

#include "asset_source.h"
#include "capi_internal.h"
#include "chain_options.h"
#include "lodkit/pipeline.h"
#include "lodkit/resources.h"
#include "lodkit/writers.h"

namespace lodkit::capi {

namespace {

namespace fs = std::filesystem;

// The pipeline's options for checked chain options: levels 1 (the original), then the targets.
LodOptions lodOptions(const lodkit_chain_options& options) {
  LodOptions lod;
  lod.simplify = coreOptions(options);
  lod.simplify.maxError = options.max_error;
  const bool given = options.target_count > 0;
  if (given && options.target_kind == LODKIT_TARGET_ERROR) {
    lod.errors.assign(options.targets, options.targets + options.target_count);
  } else {
    lod.ratios = {1.0};
    if (given)
      lod.ratios.insert(lod.ratios.end(), options.targets, options.targets + options.target_count);
    else
      lod.ratios.insert(lod.ratios.end(), std::begin(kDefaultRatios), std::end(kDefaultRatios));
  }
  lod.attributeFit = options.attribute_fit != 0;
  lod.measureSamples = options.measure_samples;
  lod.pixelTolerance = options.pixel_error;
  lod.screenHeightPixels = options.screen_height_pixels;
  lod.threads = options.threads;
  return lod;
}

// The caller's progress callback over all meshes: the mean of the meshes' fractions (the pipeline calls
// from one thread at a time).
struct ProgressRelay {
  const lodkit_chain_options* options = nullptr;
  std::vector<double> fractions;

  static bool report(size_t mesh, size_t meshCount, double fraction, void* user) {
    ProgressRelay& relay = *static_cast<ProgressRelay*>(user);
    relay.fractions.resize(meshCount, 0.0);
    relay.fractions[mesh] = fraction;
    double sum = 0.0;
    for (double f : relay.fractions) sum += f;
    return relay.options->progress(relay.options->progress_user_data, sum / double(meshCount)) != 0;
  }
};

// The images a .gltf names by URI, beside it, then the file itself: each replaced atomically, the
// output last, so it never names an image that is not there.
lodkit_result writeFiles(lodkit_context* context, const std::string& path, const WrittenAsset& written) {
  const fs::path folder = fs::path(path).parent_path();
  std::error_code error;
  for (const SideFileOutput& file : written.sideFiles) {
    const fs::path target = folder / file.path;
    if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), error);
    Status status = writeFileAtomically(target.string(), file.bytes);
    if (!status.ok()) return fail(context, LODKIT_ERROR_IO, "lodkit_asset_write: %s", status.message.c_str());
  }
  Status status = writeFileAtomically(path, written.bytes);
  if (!status.ok()) return fail(context, LODKIT_ERROR_IO, "lodkit_asset_write: %s", status.message.c_str());
  return LODKIT_OK;
}

// Keeps the writer's warnings on the context (lodkit_write_warning); false when allocation fails.
bool keepWarnings(lodkit_context* context, const std::vector<std::string>& warnings) {
  std::vector<char> text;
  std::vector<size_t> starts;
  for (const std::string& warning : warnings) {
    starts.push_back(text.size());
    text.insert(text.end(), warning.begin(), warning.end());
    text.push_back('\0');
  }
  return context->writeWarningText.assign(context->allocator, text.data(), text.size()) &&
         context->writeWarningStarts.assign(context->allocator, starts.data(), starts.size());
}

}  // namespace

}  // namespace lodkit::capi

extern "C" {

uint32_t lodkit_write_warning_count(const lodkit_context* context) {
  return context == nullptr ? 0 : uint32_t(context->writeWarningStarts.size());
}

const char* lodkit_write_warning(const lodkit_context* context, uint32_t warning) {
  if (context == nullptr || warning >= context->writeWarningStarts.size()) return "";
  return context->writeWarningText.data() + context->writeWarningStarts[warning];
}

lodkit_result lodkit_asset_write(const lodkit_asset* asset, const lodkit_chain_options* given,
                                 const char* path) {
  using namespace lodkit::capi;
  if (asset == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  lodkit_context* context = contextOf(*asset);
  context->writeWarningText.reset();
  context->writeWarningStarts.reset();
  if (path == nullptr)
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT, "lodkit_asset_write: path is NULL");
  lodkit::OutputFormat format;
  if (!lodkit::outputFormatFromPath(path, &format)) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_asset_write: %s: the name must end in .glb, .gltf or .obj", path);
  }
  lodkit_chain_options options;
  lodkit_result result = readOptions(context, given, &options);
  if (result != LODKIT_OK) return result;
  if (options.target_count > 0 && options.target_kind == LODKIT_TARGET_TRIANGLES) {
    return fail(context, LODKIT_ERROR_INVALID_ARGUMENT,
                "lodkit_asset_write: TRIANGLES targets name one mesh's size; an asset's chains take RATIO "
                "or ERROR targets");
  }
  ProgressRelay relay;
  relay.options = &options;
  std::vector<lodkit::MeshLods> lods;
  const lodkit::Asset& source = sourceOf(*asset);
  lodkit::Status status =
      lodkit::buildLods(source, lodOptions(options), &lods,
                        options.progress != nullptr ? &ProgressRelay::report : nullptr, &relay);
  if (status.code == lodkit::StatusCode::Cancelled)
    return fail(context, LODKIT_ERROR_CANCELLED, "lodkit_asset_write: cancelled by the progress callback");
  if (!status.ok())
    return fail(context, toResult(status.code), "lodkit_asset_write: %s", status.message.c_str());
  lodkit::WrittenAsset written;
  status = lodkit::writeAssetFiles(source, lods, lodkit::LodLayout::MsftLod, format,
                                   std::filesystem::path(path).filename().string(), &written);
  if (!status.ok())
    return fail(context, toResult(status.code), "lodkit_asset_write: %s", status.message.c_str());
  if (!keepWarnings(context, written.warnings))
    return fail(context, LODKIT_ERROR_OUT_OF_MEMORY,
                "lodkit_asset_write: keeping the writer's warnings failed");
  result = writeFiles(context, path, written);
  return result != LODKIT_OK ? result : succeed(context);
}

}  // extern "C"
