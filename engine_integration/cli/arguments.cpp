#include "arguments.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "lodkit/option_table.h"

namespace lodkit_cli {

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

// The chain's options (what a chain is: metric, levels, weights, ...) are the rows of the option table
// (lodkit/option_table.h), which also writes their --help. The lists here are the options the table does
// not have: the build step's (where and how files are built), simplify's per-asset targets and the
// measure and info commands'.
const char* const kFlags[] = {"--help", "-h", "--force", "--json"};

// The options each command reads besides its table rows; anything else is refused rather than silently
// ignored.
const char* const kChainOptions[] = {"--help",    "--output",  "--out-dir", "--format", "--jobs",
                                     "--depfile", "--threads", "--force",   "--json",   "--max-decoded-mb"};
// simplify's target: one level per asset, by ratio, by faces shared out over the asset's meshes, or by
// error bound (parseSimplifyTarget). Not table rows: the JS simplify call's ratio / targetFaces /
// maxError are one mesh's SimplifyOptions targets, with other ranges and meanings.
const char* const kSimplifyOnly[] = {"--ratio", "--faces", "--error"};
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

// The table's rows a chain command reads, each from its first occurrence (as Arguments::value), in
// table order; then what the threads and the shared-vertices layout imply. "" or the problem.
std::string parseTableOptions(const Arguments& arguments, unsigned use, lodkit::LodOptions* options) {
  for (const lodkit::OptionSpec& spec : lodkit::optionTable()) {
    if ((spec.uses & use) == 0 || spec.cliFlag == nullptr || !arguments.has(spec.cliFlag)) continue;
    std::string problem = lodkit::applyCliOption(spec, arguments.value(spec.cliFlag), options);
    if (!problem.empty()) return problem;
  }
  lodkit::finishOptions(arguments.has("--placement"), options);
  if (!parseThreads(arguments, &options->threads)) return "--threads must be a whole number >= 0";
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
  if (const lodkit::OptionSpec* spec = lodkit::findOptionByFlag(name, lodkit::kCli))
    return spec->kind != lodkit::OptionKind::Flag;
  return !listed(name, kFlags) &&
         (listed(name, kChainOptions) || listed(name, kSimplifyOnly) || listed(name, kMeasureOptions));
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
    const bool known = command == "simplify" ? listed(name, kChainOptions) || listed(name, kSimplifyOnly) ||
                                                   lodkit::findOptionByFlag(name, lodkit::kCliSimplify)
                       : command == "lods"
                           ? listed(name, kChainOptions) || lodkit::findOptionByFlag(name, lodkit::kCliLods)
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
  std::string problem =
      parseTableOptions(arguments, lodsCommand ? lodkit::kCliLods : lodkit::kCliSimplify, &settings->options);
  if (problem.empty() && !lodsCommand) problem = parseSimplifyTarget(arguments, settings);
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
