// The `lodkit` command line: tokens into options, options into the settings of a simplify or lods call.
// Everything here runs before any file is read, so a bad command line never reads or writes anything.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "lodkit/asset.h"
#include "lodkit/pipeline.h"
#include "lodkit/writers.h"

namespace lodkit_cli {

// Exit codes, documented in --help and README: 0 success, 1 bad command line, 2 unreadable or invalid
// input, 3 simplification or measurement failed, 4 an output could not be written (or exists and was not
// written by lodkit, without --force).
enum Exit { kOk = 0, kUsage = 1, kInput = 2, kProcessing = 3, kOutput = 4 };

struct Arguments {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;  // name → value ("" for flags), in order
  std::string missingValue;  // an option at the end of the line that takes a value, if any
  bool has(const std::string& name) const;
  // The first occurrence's value, or `fallback`.
  std::string value(const std::string& name, const std::string& fallback = "") const;
};

// argv[2..] (argv[1] is the command); "-o" is "--output", "-h" is "--help".
void parseArguments(int argc, char** argv, Arguments* arguments);

// "" when every option belongs to `command`, else the problem naming the first that does not (a misspelt
// "--no-volum" would otherwise run with the default).
std::string unknownOption(const std::string& command, const Arguments& arguments);

bool parseNumber(const std::string& text, double* out);
// --threads N (0 = every core) into *threads; false when N is not a whole number in 0..4096.
bool parseThreads(const Arguments& arguments, unsigned* threads);
// --max-decoded-mb N into *limits; "" or the problem.
std::string parseReadLimits(const Arguments& arguments, lodkit::ReadLimits* limits);

// A simplify or lods call: what to build from what, and how.
struct ChainSettings {
  std::vector<std::string> inputs;  // files and folders, as given
  std::string output;               // -o: a file, or a folder when it ends in '/' or is one
  std::string outDir;               // --out-dir
  bool formatGiven = false;         // --format glb|gltf|obj (folder outputs; default glb)
  lodkit::OutputFormat format = lodkit::OutputFormat::Glb;
  lodkit::LodOptions options;  // for every file; threads stays 0 unless --threads is given
  bool threadsGiven = false;
  double faces = 0.0;  // simplify --faces N: the ratio is N over each asset's triangles (0: not given)
  unsigned jobs = 0;   // --jobs N: files at once and threads in all (0: every core)
  bool force = false;
  bool json = false;
  std::string depfile;
  lodkit::ReadLimits limits;
  // The options that shape the output bytes, by name → value (build_record.h compares it): every option
  // given except those that cannot change an output (where it goes, threads, reporting, read limits), so
  // an option added later is recorded without anyone listing it.
  nlohmann::json recordedOptions;
};

// Fills *settings from a simplify (lodsCommand false) or lods command line; "" or the problem.
std::string parseChainSettings(const Arguments& arguments, bool lodsCommand, ChainSettings* settings);

// The options for one asset: settings.options with simplify --faces turned into a ratio of its triangles.
lodkit::LodOptions optionsForAsset(const ChainSettings& settings, const lodkit::Asset& asset);

}  // namespace lodkit_cli
