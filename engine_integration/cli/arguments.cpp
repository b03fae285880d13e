#include "arguments.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace lodkit_cli {

using lodkit::LodLayout;
using lodkit::Metric;
using lodkit::Placement;

bool Arguments::has(const std::string& name) const {
  for (const auto& option : options)
    if (option.first == name) return true;
  return false;
}

std::string Arguments::value(const std::string& name, const std::string& fallback) const {
  for (const auto& option : options)
    if (option.first == name) return option.second;
  return fallback;
}

namespace {

const char* const kFlags[] = {"--help",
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

// The options each command reads; anything else is refused rather than silently ignored.
const char* const kChainOptions[] = {"--help",
                                     "--output",
                                     "--out-dir",
                                     "--format",
                                     "--jobs",
                                     "--depfile",
                                     "--metric",
                                     "--no-memoryless",
                                     "--no-volume",
                                     "--no-straight-borders",
                                     "--lock-borders",
                                     "--placement",
                                     "--no-refine-endpoints",
                                     "--weight",
                                     "--overdraw",
                                     "--samples",
                                     "--threads",
                                     "--force",
                                     "--json",
                                     "--max-decoded-mb",
                                     "--allow-sloppy",
                                     "--attribute-fit",
                                     "--pixel-error",
                                     "--screen-height"};
const char* const kSimplifyOnly[] = {"--ratio", "--faces", "--error"};
const char* const kLodsOnly[] = {"--levels", "--errors", "--layout"};
const char* const kMeasureOptions[] = {"--help", "--samples", "--threads", "--json", "--max-decoded-mb"};
const char* const kInfoOptions[] = {"--help", "--json", "--max-decoded-mb"};
// Chain options that cannot change an output's bytes: where outputs go, how many threads build them
// (the output is the same for any count), what is reported, how much a read may decode (it either
// succeeds with the same asset or fails). Every other option given is part of an output's record.
const char* const kNotRecorded[] = {"--help",    "--output",  "--out-dir", "--format", "--jobs",
                                    "--depfile", "--threads", "--force",   "--json",   "--max-decoded-mb"};

template <size_t N>
bool listed(const std::string& name, const char* const (&names)[N]) {
  for (const char* known : names)
    if (name == known) return true;
  return false;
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

// --weight normal=1,uv=0.5 into *weights; "" or the problem.
std::string parseWeights(const std::string& weights, lodkit::AttributeWeights* out) {
  size_t start = 0;
  while (!weights.empty() && start < weights.size()) {
    size_t comma = weights.find(',', start);
    std::string pair = weights.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t equals = pair.find('=');
    double value;
    if (equals == std::string::npos || !parseNumber(pair.substr(equals + 1), &value) || value < 0)
      return "--weight expects KIND=VALUE pairs with VALUE >= 0, got '" + pair + "'";
    std::string kind = pair.substr(0, equals);
    if (kind == "normal")
      out->normal = float(value);
    else if (kind == "color")
      out->color = float(value);
    else if (kind == "uv" || kind == "texcoord")
      out->texcoord = float(value);
    else if (kind == "tangent")
      out->tangent = float(value);
    else if (kind == "weight")
      out->weight = float(value);
    else if (kind == "morph")
      out->morph = float(value);
    else
      return "--weight: unknown kind '" + kind + "'";
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return "";
}

// The core's and the chain's choices shared by simplify and lods; "" or the problem.
std::string parseSimplifyOptions(const Arguments& arguments, lodkit::LodOptions* options) {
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
  // Screen coverage (pipeline/src/lod_chain.cpp): a level serves while its error spans at most
  // --pixel-error pixels of a screen --screen-height pixels tall.
  if (arguments.has("--pixel-error") &&
      (!parseNumber(arguments.value("--pixel-error"), &options->pixelTolerance) ||
       !(options->pixelTolerance > 0)))
    return "--pixel-error must be a number of pixels > 0";
  if (arguments.has("--screen-height") &&
      (!parseNumber(arguments.value("--screen-height"), &options->screenHeightPixels) ||
       !(options->screenHeightPixels >= 1)))
    return "--screen-height must be a number of pixels >= 1";
  return parseWeights(arguments.value("--weight"), &options->weights);
}

// lods: --levels, --errors, --layout.
std::string parseLodsOptions(const Arguments& arguments, lodkit::LodOptions* options) {
  if (arguments.has("--levels") && !parseList(arguments.value("--levels"), &options->ratios))
    return "--levels expects comma-separated numbers";
  if (arguments.has("--errors") && !parseList(arguments.value("--errors"), &options->errors))
    return "--errors expects comma-separated numbers";
  std::string layout = arguments.value("--layout", "msft_lod");
  if (layout == "msft_lod") {
    options->layout = LodLayout::MsftLod;
  } else if (layout == "nodes") {
    options->layout = LodLayout::Nodes;
  } else if (layout == "shared-vertices") {
    options->layout = LodLayout::SharedVertices;
    if (!arguments.has("--placement")) options->simplify.placement = Placement::Endpoints;
  } else {
    return "--layout must be msft_lod, nodes or shared-vertices";
  }
  return "";
}

// simplify: one level, by --ratio (default 0.5), --faces (per asset, optionsForAsset) and/or --error.
std::string parseSimplifyTarget(const Arguments& arguments, ChainSettings* settings) {
  double ratio = 0.5;
  if (arguments.has("--ratio") &&
      (!parseNumber(arguments.value("--ratio"), &ratio) || ratio <= 0 || ratio > 1))
    return "--ratio must be in (0, 1]";
  if (arguments.has("--faces") &&
      (!parseNumber(arguments.value("--faces"), &settings->faces) || settings->faces < 1))
    return "--faces must be at least 1";
  settings->options.ratios = {ratio};
  if (arguments.has("--error")) {
    double error;
    if (!parseNumber(arguments.value("--error"), &error) || error < 0) return "--error must be >= 0";
    settings->options.simplify.maxError = error;
    if (!arguments.has("--ratio") && !arguments.has("--faces")) settings->options.ratios = {1e-9};
  }
  return "";
}

std::string parseJobs(const Arguments& arguments, unsigned* jobs) {
  if (!arguments.has("--jobs")) return "";
  double value;
  if (!parseNumber(arguments.value("--jobs"), &value) || value < 0 || value != std::floor(value) ||
      value > 4096)
    return "--jobs must be a whole number >= 0 (0: every core)";
  *jobs = unsigned(value);
  return "";
}

// An option some command reads with a value (an unknown one takes none, so that a misspelt option
// cannot swallow the --json after it: its error is then reported as JSON).
bool takesValue(const std::string& name) {
  return !listed(name, kFlags) && (listed(name, kChainOptions) || listed(name, kSimplifyOnly) ||
                                   listed(name, kLodsOnly) || listed(name, kMeasureOptions));
}

}  // namespace

void parseArguments(int argc, char** argv, Arguments* arguments) {
  for (int i = 2; i < argc; ++i) {
    std::string token = argv[i];
    if (token.size() > 1 && token[0] == '-' && !std::isdigit(uint8_t(token[1]))) {
      const std::string name = token == "-o" ? "--output" : token == "-h" ? "--help" : token;
      if (!takesValue(name)) {
        arguments->options.push_back({name, ""});
        continue;
      }
      if (i + 1 >= argc) arguments->missingValue = token;
      arguments->options.push_back({name, i + 1 < argc ? argv[++i] : ""});
    } else {
      arguments->positional.push_back(token);
    }
  }
}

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

bool parseThreads(const Arguments& arguments, unsigned* threads) {
  if (!arguments.has("--threads")) return true;
  double value;
  if (!parseNumber(arguments.value("--threads"), &value) || value < 0 || value != std::floor(value) ||
      value > 4096)
    return false;
  *threads = unsigned(value);
  return true;
}

std::string parseReadLimits(const Arguments& arguments, lodkit::ReadLimits* limits) {
  if (!arguments.has("--max-decoded-mb")) return "";
  double megabytes;
  if (!parseNumber(arguments.value("--max-decoded-mb"), &megabytes) || !(megabytes >= 1) ||
      megabytes > double(lodkit::kMaxDecodedBytes >> 20))
    return "--max-decoded-mb must be a number of MiB in 1.." + std::to_string(lodkit::kMaxDecodedBytes >> 20);
  limits->maxDecodedBytes = uint64_t(megabytes * 1048576.0);
  return "";
}

std::string parseChainSettings(const Arguments& arguments, bool lodsCommand, ChainSettings* settings) {
  settings->inputs = arguments.positional;
  settings->output = arguments.value("--output");
  settings->outDir = arguments.value("--out-dir");
  settings->force = arguments.has("--force");
  settings->json = arguments.has("--json");
  settings->depfile = arguments.value("--depfile");
  settings->threadsGiven = arguments.has("--threads");
  const std::string command = lodsCommand ? "lods" : "simplify";
  if (settings->inputs.empty() || (settings->output.empty() && settings->outDir.empty()))
    return "expected inputs and -o OUT or --out-dir DIR (see lodkit " + command + " --help)";
  if (!settings->output.empty() && !settings->outDir.empty()) return "give -o or --out-dir, not both";
  if (arguments.has("--depfile") && settings->depfile.empty()) return "--depfile needs a file name";
  if (arguments.has("--format")) {
    const std::string format = arguments.value("--format");
    if (!lodkit::outputFormatFromPath("." + format, &settings->format) ||
        format.find('.') != std::string::npos)
      return "--format must be glb, gltf or obj, not '" + format + "'";
    settings->formatGiven = true;
  }
  std::string problem = parseSimplifyOptions(arguments, &settings->options);
  if (problem.empty())
    problem = lodsCommand ? parseLodsOptions(arguments, &settings->options)
                          : parseSimplifyTarget(arguments, settings);
  if (problem.empty()) problem = parseJobs(arguments, &settings->jobs);
  if (problem.empty()) problem = parseReadLimits(arguments, &settings->limits);
  if (!problem.empty()) return problem;
  settings->recordedOptions = {{"command", command}};
  for (const auto& option : arguments.options)
    if (!listed(option.first, kNotRecorded) && !settings->recordedOptions.contains(option.first))
      settings->recordedOptions[option.first] = option.second;
  return "";
}

lodkit::LodOptions optionsForAsset(const ChainSettings& settings, const lodkit::Asset& asset) {
  lodkit::LodOptions options = settings.options;
  if (settings.faces > 0) {
    size_t total = 0;
    for (const lodkit::Mesh& mesh : asset.meshes) total += mesh.triangleCount();
    options.ratios = {total ? std::min(1.0, settings.faces / double(total)) : 1.0};
  }
  return options;
}

}  // namespace lodkit_cli
