// lodkit/option_table.h — every option of a simplification or a LOD chain, described once.
//
// One row per option: its JSON / JS key, its `lodkit` CLI flag, its kind and range, its default, a
// one-line doc and a setter into LodOptions (SimplifyOptions through LodOptions::simplify). The rows
// drive the CLI's parsing and the option part of `lodkit simplify|lods --help`
// (engine_integration/cli/arguments.cpp), the WASM module's JSON options (wasm/src/options_json.cpp),
// the JS key filters (wasm/js/index.mjs asks the module for the keys) and the typings' docs
// (wasm/test/option_table.test.mjs checks wasm/js/index.d.ts against the rows). A new option is one row.
//
// Both front ends refuse a bad value with the same words, only the name differs: "--pixel-error must be
// a number of pixels > 0" and "options.pixelTolerance must be a number of pixels > 0". A row's `uses` says
// which front ends read it; an option only one of them has is a row with that front end alone, so the key
// filters and typings still come from here.
//
// What is not a row (each front end keeps it, with a comment where it is parsed): the CLI's build-step
// options (-o, --out-dir, --format, --jobs, --threads, --depfile, --force, --json, --max-decoded-mb),
// which say where and how files are built rather than what a chain is; the CLI simplify command's
// --ratio / --faces / --error, which become a one-level chain per asset (arguments.cpp); and the WASM
// simplify call's mesh description (attributeLayout, per-group weights, weldEpsilon, keepInputVertices),
// which shapes the wedge mesh rather than LodOptions (options_json.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lodkit/pipeline.h"

namespace lodkit {

// The front ends that read an option (a bit set).
enum OptionUse : unsigned {
  kCliSimplify = 1u,  // lodkit simplify
  kCliLods = 2u,      // lodkit lods
  kJsSimplify = 4u,   // simplify() of the JS package (lodkitWasmSimplify)
  kJsLods = 8u,       // generateLods() of the JS package (lodkitWasmGenerateLods)
  kCli = kCliSimplify | kCliLods,
  kJs = kJsSimplify | kJsLods,
  kEveryFront = kCli | kJs,
};

enum class OptionKind : uint8_t {
  Flag,        // JSON true/false; on the command line a flag without a value that sets `flagSets`
  Number,      // a finite number in the row's range (whole when `whole`)
  Choice,      // one of `choices`, by name
  NumberList,  // numbers in the row's range: JSON a non-empty array, on the command line "a,b,c"
  Weights,     // AttributeWeights: JSON {kind: α}, on the command line "kind=α,…" (α >= 0)
};

// A value of any kind, as the setter receives it.
struct OptionValue {
  bool flag = false;
  double number = 0.0;
  size_t choice = 0;  // index into the row's choices
  std::vector<double> list;
  AttributeWeights weights;
};

struct OptionSpec {
  const char* key;      // JSON / JS key: "preserveVolume"
  const char* cliFlag;  // "--no-volume"; nullptr when the CLI does not read it
  OptionKind kind;
  unsigned uses;  // OptionUse bits
  // Flag: what the CLI flag sets (false for the --no-… flags of options that default to true).
  bool flagSets;
  // Number and NumberList: the range of a value (or of each entry), lowest excluded when lowestOpen.
  double lowest, highest;
  bool lowestOpen;
  bool whole;
  // Choice: the names, in OptionValue::choice order, nullptr-terminated.
  const char* const* choices;
  // The expectation in messages and help when the range alone says too little ("a number of pixels
  // > 0"); nullptr: made from the kind and range ("a number in [0, 1]").
  const char* expected;
  const char* cliValue;     // the CLI value's placeholder in --help ("N", "R,..."); nullptr for flags
  const char* defaultText;  // the default as the docs say it: "true", "'hoppe99'", "1", "unbounded"
  const char* doc;          // one sentence, JS wording; the CLI's help and index.d.ts carry it
  void (*set)(LodOptions* options, const OptionValue& value);
};

// Every row, in help order.
const std::vector<OptionSpec>& optionTable();

// The row a front end reads under this JSON key / CLI flag, or nullptr.
const OptionSpec* findOptionByKey(const std::string& key, unsigned use);
const OptionSpec* findOptionByFlag(const std::string& flag, unsigned use);

// What a valid value is, as messages and --help say it: "a number in (0, 1]", "one of optimal, endpoints".
std::string optionExpectation(const OptionSpec& spec);

// The CLI side: sets the option from its flag's text ("" for a flag) and returns "" or the problem,
// named by the flag ("--metric must be one of hoppe99, gh98, gh97").
std::string applyCliOption(const OptionSpec& spec, const std::string& text, LodOptions* options);

// The JSON side: every row of `use` present (and not null) in object, in table order; "" or the first
// problem, named "options.<key>". Also the rule both front ends share: layout 'shared-vertices' without
// a placement given means endpoint placement (index-only levels need input vertices).
std::string applyJsonOptions(const nlohmann::json& object, unsigned use, LodOptions* options);

// After the CLI's rows are applied: the same shared-vertices rule (placementGiven: --placement was on
// the command line).
void finishOptions(bool placementGiven, LodOptions* options);

// The option part of --help for one CLI command (kCliSimplify or kCliLods): a line per row, the flag
// and its value padded to 30 columns, the doc wrapped at 100 with the default.
std::string optionsHelp(unsigned use);

// The JSON keys one front end reads from the table (kJsSimplify or kJsLods), in table order.
std::vector<std::string> optionKeys(unsigned use);

// The table as JSON, for the JS package and its typings test: [{key, cli, kind, uses: [...], doc,
// default, expected}].
nlohmann::json optionTableJson();

}  // namespace lodkit
