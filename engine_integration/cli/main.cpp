// lodkit — the native build-step command: simplify, lods, measure, info (issues 3 and 4).
//
// Exit codes: 0 success, 1 bad command line, 2 unreadable or invalid input, 3 simplification or
// measurement failed, 4 the output could not be written (or exists and --force was not given).
// Errors are one line on stderr: "lodkit: <file>: <JSON pointer or line>: <what>".
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/measure.h"
#include "lodkit/pipeline.h"
#include "lodkit/report_json.h"
#include "lodkit/wedge_mesh.h"
#include "lodkit/writers.h"

namespace {

using Json = nlohmann::json;
using namespace lodkit;

enum Exit { kOk = 0, kUsage = 1, kInput = 2, kProcessing = 3, kOutput = 4 };

const char* const kMainHelp =
    "usage: lodkit <command> [options]\n"
    "  simplify IN -o OUT   simplify every mesh (glTF/GLB, OBJ, OFF in; .glb, .gltf, .obj out)\n"
    "  lods IN -o OUT       write a chain of levels of detail\n"
    "  measure A B          geometric and attribute deviation of B from A\n"
    "  info IN              meshes, primitives, attributes, triangles, wedges per vertex\n"
    "Run 'lodkit <command> --help' for a command's options.\n";

const char* const kSimplifyOptionsHelp =
    "  --metric hoppe99|gh98|gh97  quadric (default hoppe99)\n"
    "  --no-memoryless             keep quadrics of the original (paper, 6.1)\n"
    "  --no-volume                 no volume preservation (paper, 6.2)\n"
    "  --no-straight-borders       let straight open borders move like curved ones (boundary quadric only)\n"
    "  --lock-borders              vertices on open borders never move\n"
    "  --placement optimal|endpoints\n"
    "  --no-refine-endpoints       endpoints: keep each collapse's endpoint (no final move to a "
    "better-fitting\n"
    "                              merged input vertex)\n"
    "  --allow-sloppy              a level left > 5 % above its target is finished by vertex clustering\n"
    "                              (optimal placement; the report says which levels)\n"
    "  --attribute-fit             re-solve each level's attributes by least squares against the original\n"
    "                              (0-21 % lower attribute error, about a third more time; optimal placement)\n"
    "  --weight K=V,...            attribute weights α, K in normal, color, uv, tangent, weight, morph\n"
    "  --overdraw                  also optimize for overdraw (meshopt_optimizeOverdraw)\n"
    "  --samples N                 error-measure samples per level and direction (default 1 per 4 faces,\n"
    "                              10k..50k; the report's rmsUncertainty is the rms's relative standard "
    "error)\n"
    "  --threads N                 threads (default 0: every core); the output is the same for any N\n"
    "  --max-decoded-mb N          what a glTF's accessors may decode to, in MiB (default 64 × the file's\n"
    "                              size, at least 64, at most 4096)\n"
    "  --force                     overwrite OUT if it exists (even the input: it is read first)\n"
    "  --json                      print a JSON report on stdout\n";

const char* const kSimplifyHelp =
    "usage: lodkit simplify IN -o OUT [--ratio R | --faces N] [--error E] [options]\n"
    "  --ratio R                   keep this fraction of the faces (default 0.5)\n"
    "  --faces N                   keep about N faces in all (shared across meshes by their sizes)\n"
    "  --error E                   stop before a collapse costs more than E (relative to the extent)\n";

const char* const kLodsHelp =
    "usage: lodkit lods IN -o OUT [--levels 1,0.5,0.25] [--errors E1,E2,...] [--layout L] [options]\n"
    "  --levels R,...              face ratios per level, descending (default 1,0.5,0.25,0.125,0.0625)\n"
    "  --errors E,...              error bounds per level after the original, ascending\n"
    "  --layout msft_lod|nodes|shared-vertices   how levels are written (default msft_lod)\n"
    "The table sums triangles, vertices and time over meshes; its errors are the worst mesh's, measured\n"
    "against the original (max: Hausdorff distance in the mesh's own units; rel. rms: rms divided by that\n"
    "mesh's bounding-box diagonal); ACMR (vertex cache of 16) is triangle-weighted. --json has per mesh.\n";

const char* const kMeasureHelp =
    "usage: lodkit measure ORIGINAL SIMPLIFIED [--samples N] [--threads N] [--json]\n"
    "  Samples N points (default 1000000) on each mesh, projects them on the other and reports rms and\n"
    "  max distance, Hausdorff distance and per-attribute deviation (paper, section 7).\n";

const char* const kInfoHelp = "usage: lodkit info IN [--json]\n";

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "lodkit: %s\n", message.c_str());
  return code;
}

struct Arguments {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;  // name → value ("" for flags)
  std::string missingValue;  // an option at the end of the line that takes a value, if any
  bool has(const std::string& name) const {
    for (const auto& option : options)
      if (option.first == name) return true;
    return false;
  }
  std::string value(const std::string& name, const std::string& fallback = "") const {
    for (const auto& option : options)
      if (option.first == name) return option.second;
    return fallback;
  }
};

bool isFlag(const std::string& name) {
  static const char* const kFlags[] = {"--help",
                                       "-h",
                                       "--no-memoryless",
                                       "--no-volume",
                                       "--no-straight-borders",
                                       "--lock-borders",
                                       "--no-refine-endpoints",
                                       "--allow-sloppy",
                                       "--attribute-fit",
                                       "--overdraw",
                                       "--force",
                                       "--json"};
  for (const char* flag : kFlags)
    if (name == flag) return true;
  return false;
}

void parseArguments(int argc, char** argv, Arguments* arguments) {
  for (int i = 2; i < argc; ++i) {
    std::string token = argv[i];
    if (token.size() > 1 && token[0] == '-' && !std::isdigit(uint8_t(token[1]))) {
      if (isFlag(token)) {
        arguments->options.push_back({token == "-h" ? "--help" : token, ""});
        continue;
      }
      const std::string name = token == "-o" ? "--output" : token;
      if (i + 1 >= argc) arguments->missingValue = token;
      arguments->options.push_back({name, i + 1 < argc ? argv[++i] : ""});
    } else {
      arguments->positional.push_back(token);
    }
  }
}

// The options each command reads; anything else is refused rather than silently ignored (a misspelt
// "--no-volum" would otherwise run with the default).
const char* const kChainOptions[] = {"--help",          "--output",    "--metric",
                                     "--no-memoryless", "--no-volume", "--no-straight-borders",
                                     "--lock-borders",  "--placement", "--no-refine-endpoints",
                                     "--weight",        "--overdraw",  "--samples",
                                     "--threads",       "--force",     "--json",
                                     "--max-decoded-mb", "--allow-sloppy",
                                     "--attribute-fit"};
const char* const kSimplifyOnly[] = {"--ratio", "--faces", "--error"};
const char* const kLodsOnly[] = {"--levels", "--errors", "--layout"};
const char* const kMeasureOptions[] = {"--help", "--samples", "--threads", "--json", "--max-decoded-mb"};
const char* const kInfoOptions[] = {"--help", "--json", "--max-decoded-mb"};

template <size_t N>
bool listed(const std::string& name, const char* const (&names)[N]) {
  for (const char* known : names)
    if (name == known) return true;
  return false;
}

// "" when every option belongs to the command, else the problem naming the first that does not.
std::string unknownOption(const std::string& command, const Arguments& arguments) {
  for (const auto& option : arguments.options) {
    const std::string& name = option.first;
    const bool known = command == "simplify"  ? listed(name, kChainOptions) || listed(name, kSimplifyOnly)
                       : command == "lods"    ? listed(name, kChainOptions) || listed(name, kLodsOnly)
                       : command == "measure" ? listed(name, kMeasureOptions)
                                              : listed(name, kInfoOptions);
    if (!known)
      return "unknown option " + name + " for '" + command + "' (see lodkit " + command + " --help)";
  }
  return "";
}

bool parseNumber(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(*out);
}

bool parseList(const std::string& text, std::vector<double>* out) {
  out->clear();
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    double value;
    if (!parseNumber(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                     &value))
      return false;
    out->push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return !out->empty();
}

// --threads N (default 0, every core) into *threads; false when N is not a whole number >= 0.
bool parseThreads(const Arguments& arguments, unsigned* threads) {
  if (!arguments.has("--threads")) return true;
  double value;
  if (!parseNumber(arguments.value("--threads"), &value) || value < 0 || value != std::floor(value) ||
      value > 4096)
    return false;
  *threads = unsigned(value);
  return true;
}

// Options shared by simplify and lods; returns "" or the problem.
std::string parseSimplifyOptions(const Arguments& arguments, LodOptions* options) {
  std::string metric = arguments.value("--metric", "hoppe99");
  if (metric == "hoppe99")
    options->simplify.metric = Metric::Hoppe99;
  else if (metric == "gh98")
    options->simplify.metric = Metric::GH98;
  else if (metric == "gh97")
    options->simplify.metric = Metric::GH97;
  else
    return "--metric must be hoppe99, gh98 or gh97, not '" + metric + "'";
  options->simplify.memoryless = !arguments.has("--no-memoryless");
  options->simplify.preserveVolume = !arguments.has("--no-volume");
  options->simplify.keepStraightBorders = !arguments.has("--no-straight-borders");
  options->simplify.lockBorders = arguments.has("--lock-borders");
  options->simplify.refineEndpoints = !arguments.has("--no-refine-endpoints");
  options->simplify.allowSloppy = arguments.has("--allow-sloppy");
  std::string placement = arguments.value("--placement", "optimal");
  if (placement == "optimal")
    options->simplify.placement = Placement::Optimal;
  else if (placement == "endpoints")
    options->simplify.placement = Placement::Endpoints;
  else
    return "--placement must be optimal or endpoints";
  options->optimizeOverdraw = arguments.has("--overdraw");
  options->attributeFit = arguments.has("--attribute-fit");
  if (!parseThreads(arguments, &options->threads)) return "--threads must be a whole number >= 0";
  if (arguments.has("--samples")) {
    double samples;
    if (!parseNumber(arguments.value("--samples"), &samples) || samples < 1)
      return "--samples must be a positive number";
    options->measureSamples = size_t(samples);
  }
  std::string weights = arguments.value("--weight");
  size_t start = 0;
  while (!weights.empty() && start < weights.size()) {
    size_t comma = weights.find(',', start);
    std::string pair = weights.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t equals = pair.find('=');
    double value;
    if (equals == std::string::npos || !parseNumber(pair.substr(equals + 1), &value) || value < 0) {
      return "--weight expects KIND=VALUE pairs with VALUE >= 0, got '" + pair + "'";
    }
    std::string kind = pair.substr(0, equals);
    if (kind == "normal")
      options->weights.normal = float(value);
    else if (kind == "color")
      options->weights.color = float(value);
    else if (kind == "uv" || kind == "texcoord")
      options->weights.texcoord = float(value);
    else if (kind == "tangent")
      options->weights.tangent = float(value);
    else if (kind == "weight")
      options->weights.weight = float(value);
    else if (kind == "morph")
      options->weights.morph = float(value);
    else
      return "--weight: unknown kind '" + kind + "'";
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return "";
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

bool showProgress(size_t mesh, size_t meshCount, double fraction, void*) {
  double overall = (double(mesh) + std::min(fraction, 1.0)) / double(std::max<size_t>(meshCount, 1));
  int filled = int(overall * 40.0);
  std::fprintf(stderr, "\r[%-40.*s] %3d%% mesh %zu/%zu", filled, "########################################",
               int(overall * 100.0), std::min(mesh + 1, meshCount), meshCount);
  std::fflush(stderr);
  return true;
}

// Reads an input; --max-decoded-mb N bounds what its accessors may decode to (ReadLimits).
int readInput(const Arguments& arguments, const std::string& path, Asset* asset) {
  ReadLimits limits;
  if (arguments.has("--max-decoded-mb")) {
    double megabytes;
    if (!parseNumber(arguments.value("--max-decoded-mb"), &megabytes) || !(megabytes >= 1) ||
        megabytes > double(kMaxDecodedBytes >> 20))
      return fail(kUsage,
                  "--max-decoded-mb must be a number of MiB in 1.." + std::to_string(kMaxDecodedBytes >> 20));
    limits.maxDecodedBytes = uint64_t(megabytes * 1048576.0);
  }
  Status status = readAssetFile(path, asset, limits);
  if (!status.ok()) return fail(kInput, status.message);
  return kOk;
}

// simplify and lods: read, build, write atomically, report.
int runChain(const Arguments& arguments, bool lodsCommand) {
  if (arguments.positional.size() != 1 || !arguments.has("--output")) {
    return fail(kUsage, std::string("expected one input and -o OUT (see lodkit ") +
                            (lodsCommand ? "lods" : "simplify") + " --help)");
  }
  std::string input = arguments.positional[0], output = arguments.value("--output");
  OutputFormat format;
  if (!outputFormatFromPath(output, &format))
    return fail(kUsage, output + ": output must end in .glb, .gltf or .obj");
  // The input is read whole before anything is written, and the output replaces the file atomically,
  // so even overwriting the input with --force can never leave it half-written.
  struct stat existing;
  if (stat(output.c_str(), &existing) == 0 && !arguments.has("--force")) {
    return fail(kOutput, output + (sameFile(input, output) ? ": is the input (use --force to overwrite it)"
                                                           : ": exists (use --force to overwrite)"));
  }
  LodOptions options;
  std::string problem = parseSimplifyOptions(arguments, &options);
  if (!problem.empty()) return fail(kUsage, problem);
  Asset asset;
  int code = readInput(arguments, input, &asset);
  if (code != kOk) return code;
  if (lodsCommand) {
    if (arguments.has("--levels") && !parseList(arguments.value("--levels"), &options.ratios)) {
      return fail(kUsage, "--levels expects comma-separated numbers");
    }
    if (arguments.has("--errors") && !parseList(arguments.value("--errors"), &options.errors)) {
      return fail(kUsage, "--errors expects comma-separated numbers");
    }
    std::string layout = arguments.value("--layout", "msft_lod");
    if (layout == "msft_lod")
      options.layout = LodLayout::MsftLod;
    else if (layout == "nodes")
      options.layout = LodLayout::Nodes;
    else if (layout == "shared-vertices") {
      options.layout = LodLayout::SharedVertices;
      if (!arguments.has("--placement")) options.simplify.placement = Placement::Endpoints;
    } else {
      return fail(kUsage, "--layout must be msft_lod, nodes or shared-vertices");
    }
  } else {
    double ratio = 0.5;
    if (arguments.has("--ratio") &&
        (!parseNumber(arguments.value("--ratio"), &ratio) || ratio <= 0 || ratio > 1)) {
      return fail(kUsage, "--ratio must be in (0, 1]");
    }
    if (arguments.has("--faces")) {
      double faces;
      size_t total = 0;
      for (const Mesh& mesh : asset.meshes) total += mesh.triangleCount();
      if (!parseNumber(arguments.value("--faces"), &faces) || faces < 1)
        return fail(kUsage, "--faces must be at least 1");
      ratio = total ? std::min(1.0, faces / double(total)) : 1.0;
    }
    options.ratios = {ratio};
    if (arguments.has("--error")) {
      double error;
      if (!parseNumber(arguments.value("--error"), &error) || error < 0)
        return fail(kUsage, "--error must be >= 0");
      options.simplify.maxError = error;
      if (!arguments.has("--ratio") && !arguments.has("--faces")) options.ratios = {1e-9};
    }
  }
  for (const std::string& warning : asset.warnings)
    std::fprintf(stderr, "lodkit: warning: %s\n", warning.c_str());
  bool progress = isatty(2) != 0;
  std::vector<MeshLods> lods;
  auto start = std::chrono::steady_clock::now();
  Status status = buildLods(asset, options, &lods, progress ? showProgress : nullptr, nullptr);
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  if (!status.ok()) return fail(kProcessing, status.message);
  std::vector<uint8_t> bytes;
  status = writeAsset(asset, lods, options.layout, format, &bytes);
  if (!status.ok()) return fail(kProcessing, status.message);
  status = writeFileAtomically(output, bytes);
  if (!status.ok()) return fail(kOutput, status.message);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Per level over all meshes: triangle sums, the worst error, triangle-weighted ACMR, summed time.
  size_t levelCount = lods.empty() ? 0 : lods[0].levels.size();
  Json levels = Json::array(), meshes = Json::array();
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
      if (total.stopReason == StopReason::TargetReached) total.stopReason = report.stopReason;
      total.rejected.add(report.rejected);
      total.clustered = total.clustered || report.clustered;
    }
    total.relativeRmsError = relativeRms;
    total.acmrBefore = total.triangles ? before / double(total.triangles) : 0;
    total.acmrAfter = total.triangles ? after / double(total.triangles) : 0;
    levels.push_back(levelReportJson(total, level));
  }
  // A level that missed its target says why (lodkit/simplify.h, describeStop), on stderr and in --json.
  std::vector<std::string> warnings = asset.warnings;
  for (const std::string& warning : levelWarnings(asset, lods)) {
    std::fprintf(stderr, "lodkit: warning: %s\n", warning.c_str());
    warnings.push_back(warning);
  }
  for (const MeshLods& chain : lods) {
    Json reports = Json::array();
    for (size_t level = 0; level < chain.reports.size(); ++level)
      reports.push_back(levelReportJson(chain.reports[level], level));
    meshes.push_back({{"mesh", chain.mesh},
                      {"name", asset.meshes[size_t(chain.mesh)].name},
                      {"boundingRadius", chain.boundingRadius},
                      {"levels", reports}});
  }
  if (arguments.has("--json")) {
    Json report = {{"input", input},     {"output", output},           {"outputBytes", bytes.size()},
                   {"seconds", seconds}, {"warnings", warnings},       {"levels", levels},
                   {"meshes", meshes}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
    return kOk;
  }
  std::printf("%s -> %s (%zu bytes, %.2f s)\n", input.c_str(), output.c_str(), bytes.size(), seconds);
  std::printf(
      "level  triangles     target   vertices  max error    rms error  rel. rms   ACMR before  after    time s"
      "  stopped\n");
  for (const Json& level : levels) {
    const size_t target = level["targetTriangles"].get<size_t>();
    const std::string stop = level["stopReason"].get<std::string>();
    const std::string stopped =
        (stop == "targetReached" ? "" : stop) + (level["clustered"].get<bool>() ? " +clustered" : "");
    std::printf("%5d %10zu %10s %10zu %10.4g %12.4g %9.3g %12.3f %6.3f %9.3f  %s\n", level["level"].get<int>(),
                level["triangles"].get<size_t>(), target ? std::to_string(target).c_str() : "-",
                level["vertices"].get<size_t>(), level["maxError"].get<double>(),
                level["rmsError"].get<double>(), level["relativeRmsError"].get<double>(),
                level["acmrBefore"].get<double>(), level["acmrAfter"].get<double>(),
                level["seconds"].get<double>(), stopped.c_str());
  }
  return kOk;
}

int runMeasure(const Arguments& arguments) {
  if (arguments.positional.size() != 2)
    return fail(kUsage, "expected ORIGINAL and SIMPLIFIED (see lodkit measure --help)");
  MeasureOptions options;
  if (!parseThreads(arguments, &options.threads))
    return fail(kUsage, "--threads must be a whole number >= 0");
  if (arguments.has("--samples")) {
    double samples;
    if (!parseNumber(arguments.value("--samples"), &samples) || samples < 1)
      return fail(kUsage, "--samples must be a positive number");
    options.samples = size_t(samples);
  }
  Asset a, b;
  int code = readInput(arguments, arguments.positional[0], &a);
  if (code == kOk) code = readInput(arguments, arguments.positional[1], &b);
  if (code != kOk) return code;
  std::vector<std::string> semantics;
  MeasureResult result = measureAssets(a, b, options, &semantics);
  if (!result.status.ok()) return fail(kProcessing, result.status.message);
  Json attributes = Json::array();
  for (size_t g = 0; g < result.attributes.size(); ++g) {
    const AttributeDeviation& deviation = result.attributes[g];
    Json entry = {{"semantic", g < semantics.size() ? semantics[g] : ""},
                  {"kind", attributeKindName(deviation.kind)},
                  {"rms", deviation.rms},
                  {"max", deviation.max}};
    if (deviation.kind == AttributeKind::Normal || deviation.kind == AttributeKind::Tangent) {
      entry["meanAngleDegrees"] = deviation.meanAngleDegrees;
      entry["maxAngleDegrees"] = deviation.maxAngleDegrees;
    }
    attributes.push_back(entry);
  }
  if (arguments.has("--json")) {
    Json report = {{"original", arguments.positional[0]},
                   {"simplified", arguments.positional[1]},
                   {"samples", options.samples},
                   {"rmsDistance", result.rmsDistance},
                   {"maxDistance", result.maxDistance},
                   {"relativeRmsDistance", result.relativeRmsDistance},
                   {"relativeMaxDistance", result.relativeMaxDistance},
                   {"hausdorffDistance", result.hausdorffDistance},
                   {"diagonal", result.diagonal},
                   {"originalToSimplified",
                    {{"rms", result.originalToSimplified.rms}, {"max", result.originalToSimplified.max}}},
                   {"simplifiedToOriginal",
                    {{"rms", result.simplifiedToOriginal.rms}, {"max", result.simplifiedToOriginal.max}}},
                   {"attributes", attributes}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
    return kOk;
  }
  std::printf(
      "geometry: rms %.6g, max %.6g (relative to diagonal %.6g: rms %.4g, max %.4g), Hausdorff %.6g\n",
      result.rmsDistance, result.maxDistance, result.diagonal, result.relativeRmsDistance,
      result.relativeMaxDistance, result.hausdorffDistance);
  for (const Json& entry : attributes) {
    std::printf("%-12s %-9s rms %.6g  max %.6g", entry["semantic"].get<std::string>().c_str(),
                entry["kind"].get<std::string>().c_str(), entry["rms"].get<double>(),
                entry["max"].get<double>());
    if (entry.contains("meanAngleDegrees"))
      std::printf("  mean angle %.3g°", entry["meanAngleDegrees"].get<double>());
    std::printf("\n");
  }
  return kOk;
}

int runInfo(const Arguments& arguments) {
  if (arguments.positional.size() != 1) return fail(kUsage, "expected one input (see lodkit info --help)");
  Asset asset;
  int code = readInput(arguments, arguments.positional[0], &asset);
  if (code != kOk) return code;
  Json meshes = Json::array();
  for (const Mesh& mesh : asset.meshes) {
    Json primitives = Json::array();
    for (const Primitive& primitive : mesh.primitives) {
      Json attributes = Json::array({"POSITION"});
      for (const VertexStream& stream : primitive.streams) attributes.push_back(stream.semantic);
      for (const JointStream& joints : primitive.joints) attributes.push_back(joints.semantic);
      primitives.push_back(
          {{"kind", primitive.kind == PrimitiveKind::Triangles ? "triangles" : "points/lines"},
           {"material", primitive.material},
           {"vertices", primitive.vertexCount()},
           {"triangles", primitive.triangleCount()},
           {"attributes", attributes},
           {"morphTargets", primitive.targets.size()}});
    }
    // Wedges per vertex: how many attribute variants share a position (1 = no seams at all).
    double wedgesPerVertex = 0.0;
    size_t vertices = 0, wedges = 0;
    if (countWedges(mesh, &vertices, &wedges).ok() && vertices)
      wedgesPerVertex = double(wedges) / double(vertices);
    meshes.push_back({{"name", mesh.name},
                      {"triangles", mesh.triangleCount()},
                      {"vertices", vertices},
                      {"wedges", wedges},
                      {"wedgesPerVertex", wedgesPerVertex},
                      {"primitives", primitives}});
  }
  if (arguments.has("--json")) {
    Json report = {{"input", arguments.positional[0]},
                   {"meshes", meshes},
                   {"materials", asset.materialNames},
                   {"warnings", asset.warnings}};
    std::printf("%s\n", report.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
    return kOk;
  }
  for (const std::string& warning : asset.warnings)
    std::fprintf(stderr, "lodkit: warning: %s\n", warning.c_str());
  std::printf("%s: %zu meshes, %zu materials\n", arguments.positional[0].c_str(), asset.meshes.size(),
              asset.materialNames.size());
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Json& mesh = meshes[m];
    std::printf("mesh %zu '%s': %zu triangles, %zu vertices, %.3f wedges per vertex\n", m,
                mesh["name"].get<std::string>().c_str(), mesh["triangles"].get<size_t>(),
                mesh["vertices"].get<size_t>(), mesh["wedgesPerVertex"].get<double>());
    for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
      const Json& primitive = mesh["primitives"][p];
      std::string attributes;
      for (const Json& name : primitive["attributes"])
        attributes += (attributes.empty() ? "" : " ") + name.get<std::string>();
      std::printf(
          "  primitive %zu: %s, material %d, %zu vertices, %zu triangles, %s%s\n", p,
          primitive["kind"].get<std::string>().c_str(), primitive["material"].get<int>(),
          primitive["vertices"].get<size_t>(), primitive["triangles"].get<size_t>(), attributes.c_str(),
          primitive["morphTargets"].get<size_t>()
              ? (", " + std::to_string(primitive["morphTargets"].get<size_t>()) + " morph targets").c_str()
              : "");
    }
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    std::fputs(kMainHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? kUsage : kOk;
  }
  std::string command = argv[1];
  Arguments arguments;
  parseArguments(argc, argv, &arguments);
  const bool knownCommand =
      command == "simplify" || command == "lods" || command == "measure" || command == "info";
  const std::string unknown = knownCommand ? unknownOption(command, arguments) : "";
  if (!unknown.empty()) return fail(kUsage, unknown);
  if (!arguments.missingValue.empty()) return fail(kUsage, arguments.missingValue + " needs a value");
  bool help = arguments.has("--help");
  if (command == "simplify") {
    if (help) return std::printf("%s%s", kSimplifyHelp, kSimplifyOptionsHelp), kOk;
    return runChain(arguments, false);
  }
  if (command == "lods") {
    if (help) return std::printf("%s%s", kLodsHelp, kSimplifyOptionsHelp), kOk;
    return runChain(arguments, true);
  }
  if (command == "measure") {
    if (help) return std::printf("%s", kMeasureHelp), kOk;
    return runMeasure(arguments);
  }
  if (command == "info") {
    if (help) return std::printf("%s", kInfoHelp), kOk;
    return runInfo(arguments);
  }
  return fail(kUsage, "unknown command '" + command + "'\n" + kMainHelp);
}
