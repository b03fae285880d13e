#include "build_step.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "build_plan.h"
#include "build_record.h"
#include "lodkit/parallel.h"
#include "lodkit/report_json.h"
#include "progress_display.h"

namespace lodkit_cli {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using lodkit::Asset;
using lodkit::LevelReport;
using lodkit::MeshLods;
using lodkit::Status;

namespace {

using Clock = std::chrono::steady_clock;

enum class Outcome { Built, UpToDate, Failed };

// What became of one file; filled by buildItem, reported in input order once every file is done.
struct ItemResult {
  Outcome outcome = Outcome::Failed;
  int exitCode = kOk;
  std::string error;
  // The reader's warnings (each naming the file), then the levels' (lodkit/report_json.h); the first
  // assetWarnings are the reader's.
  std::vector<std::string> warnings;
  size_t assetWarnings = 0;
  std::vector<std::string> filesRead;  // the input, then its side files (depfile prerequisites)
  size_t outputBytes = 0;
  double seconds = 0.0;
  Json levels = Json::array();  // built: per level over all meshes
  Json meshes = Json::array();  // built: per mesh
};

// One file's work: the settings of the call, the item, the threads it may use, where progress goes.
struct ItemContext {
  const ChainSettings& settings;
  const BuildItem& item;
  size_t index;
  unsigned threads;
  ProgressDisplay* progress;
  ItemResult* result;

  bool failWith(int code, const std::string& message) const {
    result->outcome = Outcome::Failed;
    result->exitCode = code;
    result->error = message;
    return false;
  }
};

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

std::string folderOf(const std::string& path) {
  const std::string parent = fs::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

std::string sidePath(const std::string& input, const std::string& uri) {
  return (fs::path(folderOf(input)) / uri).lexically_normal().string();
}

// Where the pipeline's per-mesh progress goes: one file's row of the display.
struct MeshProgressTarget {
  ProgressDisplay* progress;
  size_t file;
};

bool reportMeshProgress(size_t mesh, size_t meshCount, double fraction, void* user) {
  const MeshProgressTarget& target = *static_cast<const MeshProgressTarget*>(user);
  target.progress->setMeshFraction(target.file, mesh, meshCount, fraction);
  return true;
}

// Per level over all meshes: triangle sums, the worst error, triangle-weighted ACMR, summed time.
Json levelTotals(const std::vector<MeshLods>& lods) {
  const size_t levelCount = lods.empty() ? 0 : lods[0].levels.size();
  Json levels = Json::array();
  for (size_t level = 0; level < levelCount; ++level) {
    LevelReport total;
    double before = 0, after = 0, relativeRms = 0;
    for (const MeshLods& chain : lods) {
      const LevelReport& report = chain.reports[level];
      total.triangles += report.triangles;
      total.vertices += report.vertices;
      total.maxError = std::max(total.maxError, report.maxError);
      total.rmsError = std::max(total.rmsError, report.rmsError);
      total.simplifierError = std::max(total.simplifierError, report.simplifierError);
      relativeRms = std::max(relativeRms, report.relativeRmsError);
      before += report.acmrBefore * double(report.triangles);
      after += report.acmrAfter * double(report.triangles);
      total.seconds += report.seconds;
      total.simplifySeconds += report.simplifySeconds;
      total.fitSeconds += report.fitSeconds;
      total.attributesFitted = total.attributesFitted || report.attributesFitted;
      total.targetRatio = report.targetRatio;
      total.targetTriangles += report.targetTriangles;
      if (total.stopReason == lodkit::StopReason::TargetReached) total.stopReason = report.stopReason;
      total.rejected.add(report.rejected);
      total.clustered = total.clustered || report.clustered;
    }
    total.relativeRmsError = relativeRms;
    total.acmrBefore = total.triangles ? before / double(total.triangles) : 0;
    total.acmrAfter = total.triangles ? after / double(total.triangles) : 0;
    levels.push_back(lodkit::levelReportJson(total, level));
  }
  return levels;
}

Json meshReports(const Asset& asset, const std::vector<MeshLods>& lods) {
  Json meshes = Json::array();
  for (const MeshLods& chain : lods) {
    Json reports = Json::array();
    for (size_t level = 0; level < chain.reports.size(); ++level)
      reports.push_back(lodkit::levelReportJson(chain.reports[level], level));
    meshes.push_back({{"mesh", chain.mesh},
                      {"name", asset.meshes[size_t(chain.mesh)].name},
                      {"boundingRadius", chain.boundingRadius},
                      {"levels", reports}});
  }
  return meshes;
}

// Stage 1: the input's bytes and hash; an existing output is up to date (true, *upToDate set), to be
// rebuilt, or not lodkit's and refused without --force.
bool checkOutput(const ItemContext& context, std::vector<uint8_t>* inputBytes, std::string* inputHash,
                 bool* upToDate) {
  const BuildItem& item = context.item;
  struct stat existing;
  const bool outputExists = stat(item.output.c_str(), &existing) == 0;
  if (outputExists && !context.settings.force && sameFile(item.input, item.output))
    return context.failWith(kOutput, item.output + ": is the input (use --force to overwrite it)");
  context.result->filesRead.push_back(item.input);
  Status status = lodkit::readWholeFile(item.input, lodkit::kMaxResourceBytes, inputBytes);
  if (!status.ok()) return context.failWith(kInput, status.message);
  *inputHash = hashText(contentHash(inputBytes->data(), inputBytes->size()));
  *upToDate = false;
  if (!outputExists || context.settings.force) return true;
  BuildRecord record;
  if (!readRecord(recordPath(item.output), &record))
    return context.failWith(kOutput, item.output + ": exists and has no lodkit record (" +
                                         recordPath(item.output) + "); use --force to overwrite it");
  if (recordMatches(record, context.settings.recordedOptions, *inputHash, folderOf(item.input),
                    item.output)) {
    for (const SideFile& file : record.sideFiles)
      context.result->filesRead.push_back(sidePath(item.input, file.uri));
    *upToDate = true;
  }
  return true;
}

// Stage 2: the asset from the bytes read, its side files through a recording provider.
bool readInput(const ItemContext& context, const std::vector<uint8_t>& bytes, Asset* asset,
               std::vector<SideFile>* sideFiles) {
  RecordingResources resources(lodkit::makeFolderResources(folderOf(context.item.input)));
  Status status = lodkit::readAsset(context.item.input, bytes, &resources, asset, context.settings.limits);
  *sideFiles = resources.sideFiles();
  for (const SideFile& file : *sideFiles)
    context.result->filesRead.push_back(sidePath(context.item.input, file.uri));
  if (!status.ok()) return context.failWith(kInput, status.message);
  return true;
}

// Stage 3: the chain of every mesh, and the report's levels, meshes and warnings.
bool buildChain(const ItemContext& context, const Asset& asset, std::vector<MeshLods>* lods) {
  lodkit::LodOptions options = optionsForAsset(context.settings, asset);
  if (!context.settings.threadsGiven) options.threads = context.threads;
  const size_t levelCount = options.errors.empty() ? options.ratios.size() : options.errors.size() + 1;
  context.progress->setPhase(context.index, Phase::Building, levelCount);
  MeshProgressTarget target{context.progress, context.index};
  Status status = lodkit::buildLods(asset, options, lods,
                                    context.progress->enabled() ? reportMeshProgress : nullptr, &target);
  if (!status.ok()) return context.failWith(kProcessing, status.message);
  ItemResult& result = *context.result;
  result.levels = levelTotals(*lods);
  result.meshes = meshReports(asset, *lods);
  result.warnings = asset.warnings;
  result.assetWarnings = asset.warnings.size();
  for (std::string& warning : lodkit::levelWarnings(asset, *lods))
    result.warnings.push_back(std::move(warning));
  return true;
}

// Stage 4a: the images a glTF output names by URI, beside it (folders made as needed). One already there
// with the same bytes is left alone (another asset of the batch wrote it, or it is the input's own);
// one with other bytes is replaced only when the output itself is lodkit's to replace (it exists, so
// checkOutput found its record, or --force).
bool writeSideFiles(const ItemContext& context, const std::vector<lodkit::SideFileOutput>& files) {
  const fs::path folder = fs::path(context.item.output).parent_path();
  std::error_code error;
  const bool replaceable = context.settings.force || fs::exists(context.item.output, error);
  for (const lodkit::SideFileOutput& file : files) {
    const fs::path path = folder / file.path;
    std::vector<uint8_t> existing;
    if (fs::exists(path, error)) {
      if (lodkit::readWholeFile(path.string(), lodkit::kMaxResourceBytes, &existing).ok() &&
          existing == file.bytes)
        continue;
      if (!replaceable)
        return context.failWith(kOutput, path.string() + ": exists with other content than image '" +
                                             file.uri + "' of " + context.item.output +
                                             " (use --force to overwrite it)");
    }
    const fs::path imageFolder = path.parent_path();
    if (!imageFolder.empty() && !fs::is_directory(imageFolder, error) &&
        !fs::create_directories(imageFolder, error))
      return context.failWith(kOutput,
                              imageFolder.string() + ": cannot create the image folder: " + error.message());
    Status status = lodkit::writeFileAtomically(path.string(), file.bytes);
    if (!status.ok()) return context.failWith(kOutput, status.message);
  }
  return true;
}

// Stage 4: the output (its folder made first) and its side files, the output replaced atomically last
// (it never names an image that is not there yet), then its record.
bool writeOutput(const ItemContext& context, const Asset& asset, const std::vector<MeshLods>& lods,
                 const std::string& inputHash, const std::vector<SideFile>& sideFiles) {
  const BuildItem& item = context.item;
  context.progress->setPhase(context.index, Phase::Writing);
  lodkit::OutputFormat format;
  lodkit::outputFormatFromPath(item.output, &format);
  lodkit::WrittenAsset written;
  Status status = lodkit::writeAssetFiles(asset, lods, context.settings.options.layout, format,
                                          fs::path(item.output).filename().string(), &written);
  if (!status.ok()) return context.failWith(kProcessing, status.message);
  ItemResult& result = *context.result;  // the writer's warnings name the file, as the reader's do
  result.warnings.insert(result.warnings.begin() + long(result.assetWarnings), written.warnings.begin(),
                         written.warnings.end());
  result.assetWarnings += written.warnings.size();
  const std::vector<uint8_t>& bytes = written.bytes;
  const fs::path parent = fs::path(item.output).parent_path();
  std::error_code error;
  if (!parent.empty() && !fs::is_directory(parent, error) && !fs::create_directories(parent, error))
    return context.failWith(kOutput,
                            parent.string() + ": cannot create the output folder: " + error.message());
  if (!writeSideFiles(context, written.sideFiles)) return false;
  status = lodkit::writeFileAtomically(item.output, bytes);
  if (!status.ok()) return context.failWith(kOutput, status.message);
  BuildRecord record{toolHash(), context.settings.recordedOptions, inputHash, sideFiles,
                     hashText(contentHash(bytes.data(), bytes.size()))};
  status = writeRecord(recordPath(item.output), record);
  if (!status.ok()) return context.failWith(kOutput, status.message);
  context.result->outputBytes = bytes.size();
  return true;
}

void buildItem(const ItemContext& context) {
  const Clock::time_point start = Clock::now();
  context.progress->setPhase(context.index, Phase::Checking);
  std::vector<uint8_t> inputBytes;
  std::string inputHash;
  bool upToDate = false;
  Asset asset;
  std::vector<SideFile> sideFiles;
  std::vector<MeshLods> lods;
  if (checkOutput(context, &inputBytes, &inputHash, &upToDate)) {
    if (upToDate) {
      context.result->outcome = Outcome::UpToDate;
    } else {
      context.progress->setPhase(context.index, Phase::Reading);
      if (readInput(context, inputBytes, &asset, &sideFiles) && buildChain(context, asset, &lods) &&
          writeOutput(context, asset, lods, inputHash, sideFiles))
        context.result->outcome = Outcome::Built;
    }
  }
  context.result->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  context.progress->setPhase(context.index, Phase::Done);
}

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::Built:
      return "built";
    case Outcome::UpToDate:
      return "upToDate";
    case Outcome::Failed:
      break;
  }
  return "failed";
}

Json fileJson(const BuildItem& item, const ItemResult& result) {
  Json file = {{"input", item.input}, {"output", item.output}, {"status", outcomeName(result.outcome)}};
  if (result.outcome == Outcome::Failed) {
    file["exitCode"] = result.exitCode;
    file["error"] = result.error;
  }
  if (result.outcome == Outcome::Built) {
    file["outputBytes"] = result.outputBytes;
    file["warnings"] = result.warnings;
    file["levels"] = result.levels;
    file["meshes"] = result.meshes;
  }
  file["seconds"] = result.seconds;
  return file;
}

void printLevelTable(const Json& levels) {
  std::printf(
      "level  triangles     target   vertices  max error    rms error  rel. rms   ACMR before  after    time "
      "s"
      "  stopped\n");
  for (const Json& level : levels) {
    const size_t target = level["targetTriangles"].get<size_t>();
    const std::string stop = level["stopReason"].get<std::string>();
    const std::string stopped =
        (stop == "targetReached" ? "" : stop) + (level["clustered"].get<bool>() ? " +clustered" : "");
    std::printf("%5d %10zu %10s %10zu %10.4g %12.4g %9.3g %12.3f %6.3f %9.3f  %s\n",
                level["level"].get<int>(), level["triangles"].get<size_t>(),
                target ? std::to_string(target).c_str() : "-", level["vertices"].get<size_t>(),
                level["maxError"].get<double>(), level["rmsError"].get<double>(),
                level["relativeRmsError"].get<double>(), level["acmrBefore"].get<double>(),
                level["acmrAfter"].get<double>(), level["seconds"].get<double>(), stopped.c_str());
  }
}

// The depfile's prerequisites: every file read (inputs, their side files), then every folder listed, each
// once, in that order.
std::vector<std::string> prerequisites(const BuildPlan& plan, const std::vector<ItemResult>& results) {
  std::vector<std::string> paths;
  auto add = [&paths](const std::string& path) {
    if (std::find(paths.begin(), paths.end(), path) == paths.end()) paths.push_back(path);
  };
  for (size_t i = 0; i < plan.items.size(); ++i) {
    add(plan.items[i].input);
    for (const std::string& path : results[i].filesRead) add(path);
  }
  for (const std::string& folder : plan.folders) add(folder);
  return paths;
}

std::string workingFolder() {
  std::error_code error;
  return fs::current_path(error).string();
}

Status writeDepfile(const std::string& path, const BuildPlan& plan, const std::vector<ItemResult>& results) {
  std::vector<std::string> targets;
  for (const BuildItem& item : plan.items) targets.push_back(item.output);
  const std::string text = depfileText(targets, prerequisites(plan, results), workingFolder());
  return lodkit::writeFileAtomically(path, std::vector<uint8_t>(text.begin(), text.end()));
}

// Workers and threads for `items` files: --jobs N files at once, each with up to twice its share of the
// N threads (at most N), so that a large file left last — 2CylinderEngine is 60 % of tests/data's work —
// does not finish on one core while the others idle; --threads N sets each file's threads instead.
unsigned workersFor(const ChainSettings& settings, size_t items, unsigned* threadsPerFile) {
  const unsigned budget = lodkit::threadCount(settings.jobs);
  const unsigned workers = unsigned(std::max<size_t>(1, std::min<size_t>(budget, items)));
  *threadsPerFile = std::min(budget, 2 * ((budget + workers - 1) / workers));
  return workers;
}

Json chainReport(bool lodsCommand, const Json& files, int exitCode, double seconds) {
  size_t counts[3] = {0, 0, 0};
  for (const Json& file : files) {
    const std::string status = file["status"].get<std::string>();
    ++counts[status == "built" ? 0 : status == "upToDate" ? 1 : 2];
  }
  return {{"command", lodsCommand ? "lods" : "simplify"},
          {"files", files},
          {"built", counts[0]},
          {"upToDate", counts[1]},
          {"failed", counts[2]},
          {"exitCode", exitCode},
          {"seconds", seconds}};
}

void printJson(const Json& report) {
  std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
}

// Every item of the plan on the --jobs workers, largest files first (so that a big one does not start
// last); the results land in input order regardless.
std::vector<ItemResult> buildItems(const ChainSettings& settings, const BuildPlan& plan) {
  const size_t count = plan.items.size();
  std::vector<std::string> names;
  std::vector<uint64_t> weights;
  for (const BuildItem& item : plan.items) {
    names.push_back(fs::path(item.input).filename().string());
    weights.push_back(item.inputBytes);
  }
  ProgressDisplay progress(isatty(STDERR_FILENO) != 0, names, weights);
  unsigned threadsPerFile = 1;
  const unsigned workers = workersFor(settings, count, &threadsPerFile);
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return plan.items[a].inputBytes > plan.items[b].inputBytes; });
  std::vector<ItemResult> results(count);
  lodkit::parallelFor(count, workers, [&](size_t k) {
    const size_t i = order[k];
    buildItem({settings, plan.items[i], i, threadsPerFile, &progress, &results[i]});
  });
  progress.clear();
  return results;
}

// Warnings and errors on stderr in input order, each file's JSON, and the first failure's exit code.
Json reportOutcomes(const BuildPlan& plan, const std::vector<ItemResult>& results, int* exitCode) {
  Json files = Json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    const ItemResult& result = results[i];
    for (size_t w = 0; w < result.warnings.size(); ++w)  // on stderr a level's warning names its file too
      std::fprintf(stderr, "lodkit: warning: %s%s\n",
                   w < result.assetWarnings ? "" : (plan.items[i].input + ": ").c_str(),
                   result.warnings[w].c_str());
    if (result.outcome == Outcome::Failed) {
      std::fprintf(stderr, "lodkit: %s\n", result.error.c_str());
      if (*exitCode == kOk) *exitCode = result.exitCode;
    }
    files.push_back(fileJson(plan.items[i], result));
  }
  return files;
}

// Without --json: per file a line (and the level table when built), then a summary for several files.
void printText(const BuildPlan& plan, const std::vector<ItemResult>& results, const Json& report) {
  for (size_t i = 0; i < results.size(); ++i) {
    const BuildItem& item = plan.items[i];
    if (results[i].outcome == Outcome::UpToDate)
      std::printf("%s -> %s: up to date\n", item.input.c_str(), item.output.c_str());
    if (results[i].outcome != Outcome::Built) continue;
    std::printf("%s -> %s (%zu bytes, %.2f s)\n", item.input.c_str(), item.output.c_str(),
                results[i].outputBytes, results[i].seconds);
    printLevelTable(results[i].levels);
  }
  if (results.size() > 1)
    std::printf("%zu built, %zu up to date, %zu failed (%.2f s)\n", report["built"].get<size_t>(),
                report["upToDate"].get<size_t>(), report["failed"].get<size_t>(),
                report["seconds"].get<double>());
}

}  // namespace

int failChainCommand(const Arguments& arguments, bool lodsCommand, int code, const std::string& message) {
  std::fprintf(stderr, "lodkit: %s\n", message.c_str());
  if (arguments.has("--json")) {
    Json report = chainReport(lodsCommand, Json::array(), code, 0.0);
    report["error"] = message;
    printJson(report);
  }
  return code;
}

int runChainCommand(const Arguments& arguments, bool lodsCommand) {
  const Clock::time_point start = Clock::now();
  ChainSettings settings;
  std::string problem = parseChainSettings(arguments, lodsCommand, &settings);
  BuildPlan plan;
  if (problem.empty()) problem = planBuild(settings, &plan);
  if (!problem.empty()) return failChainCommand(arguments, lodsCommand, kUsage, problem);
  const std::vector<ItemResult> results = buildItems(settings, plan);
  int exitCode = kOk;
  const Json files = reportOutcomes(plan, results, &exitCode);
  std::string depfileProblem;
  if (!settings.depfile.empty()) {
    Status status = writeDepfile(settings.depfile, plan, results);
    if (!status.ok()) {
      depfileProblem = status.message;
      std::fprintf(stderr, "lodkit: %s\n", depfileProblem.c_str());
      if (exitCode == kOk) exitCode = kOutput;
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  Json report = chainReport(lodsCommand, files, exitCode, seconds);
  if (!depfileProblem.empty()) report["error"] = depfileProblem;
  if (settings.json)
    printJson(report);
  else
    printText(plan, results, report);
  return exitCode;
}

}  // namespace lodkit_cli
