// The option table (lodkit/option_table.h) through both of its front ends: the CLI's parser
// (parseArguments + parseChainSettings, as `lodkit` runs them) and the WASM module's JSON parser
// (wasm/src/options_json.cpp, compiled in natively). Every row that both read must give the same
// LodOptions from the same value and refuse the same bad value with the same words.
#include "lodkit/option_table.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "arguments.h"
#include "options_json.h"

namespace {

using lodkit::LodOptions;
using lodkit::OptionKind;
using lodkit::OptionSpec;
using nlohmann::json;

// The front-end pairs that read the same rows: a CLI command and the JS call that does its work.
struct FrontPair {
  const char* command;
  unsigned cliUse, jsUse;
};
const FrontPair kPairs[] = {{"simplify", lodkit::kCliSimplify, lodkit::kJsSimplify},
                            {"lods", lodkit::kCliLods, lodkit::kJsLods}};

json simplifyJson(const lodkit::SimplifyOptions& s) {
  return {{"metric", int(s.metric)},
          {"memoryless", s.memoryless},
          {"preserveVolume", s.preserveVolume},
          {"placement", int(s.placement)},
          {"targetFaces", s.targetFaces},
          {"targetRatio", s.targetRatio},
          {"maxError", std::isinf(s.maxError) ? json("inf") : json(s.maxError)},
          {"attributeWeights", s.attributeWeights},
          {"meshoptWeights", s.meshoptWeights},
          {"boundaryWeight", s.boundaryWeight},
          {"sharpEdgeWeight", s.sharpEdgeWeight},
          {"lockBorders", s.lockBorders},
          {"keepStraightBorders", s.keepStraightBorders},
          {"refineEndpoints", s.refineEndpoints},
          {"permissive", s.permissive},
          {"allowSloppy", s.allowSloppy},
          {"maxNormalRotationDeg", s.maxNormalRotationDeg},
          {"allowComponentRemoval", s.allowComponentRemoval},
          {"threads", s.threads}};
}

// Every field of LodOptions, so that two values compare (and print) as one JSON text.
json lodJson(const LodOptions& o) {
  const lodkit::AttributeWeights& w = o.weights;
  return {{"ratios", o.ratios},
          {"errors", o.errors},
          {"simplify", simplifyJson(o.simplify)},
          {"weights", {w.normal, w.color, w.texcoord, w.tangent, w.weight, w.morph}},
          {"layout", int(o.layout)},
          {"optimizeOverdraw", o.optimizeOverdraw},
          {"attributeFit", o.attributeFit},
          {"measureSamples", o.measureSamples},
          {"pixelTolerance", o.pixelTolerance},
          {"screenHeightPixels", o.screenHeightPixels},
          {"threads", o.threads}};
}

std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// A value the row accepts, as command-line text and as JSON.
struct Sample {
  std::string text;
  json value;
};

std::vector<Sample> goodSamples(const OptionSpec& spec) {
  const bool bounded = spec.highest < 1e300;
  switch (spec.kind) {
    case OptionKind::Flag:
      return {{"", spec.flagSets}};
    case OptionKind::Number: {
      double value = bounded ? (spec.lowest + spec.highest) / 2 : spec.lowest + 2.5;
      if (spec.whole) value = std::floor(spec.lowest + 3);
      return {{numberText(value), value}};
    }
    case OptionKind::Choice: {
      std::vector<Sample> samples;
      for (const char* const* name = spec.choices; *name != nullptr; ++name)
        samples.push_back({*name, *name});
      return samples;
    }
    case OptionKind::NumberList: {
      const double first = bounded ? spec.highest : spec.lowest + 1;
      const double second = (spec.lowest + first) / 2;
      return {{numberText(first) + "," + numberText(second), json::array({first, second})}};
    }
    case OptionKind::Weights:
      return {{"normal=2,uv=0.5,morph=0", {{"normal", 2}, {"texcoord", 0.5}, {"morph", 0}}}};
  }
  return {};
}

std::vector<Sample> badSamples(const OptionSpec& spec) {
  const bool bounded = spec.highest < 1e300;
  switch (spec.kind) {
    case OptionKind::Flag:
      return {};  // a command-line flag has no value to be wrong
    case OptionKind::Number: {
      std::vector<Sample> samples = {{numberText(spec.lowest - 1), spec.lowest - 1}, {"x", "x"}};
      if (spec.lowestOpen) samples.push_back({numberText(spec.lowest), spec.lowest});
      if (bounded) samples.push_back({numberText(spec.highest + 1), spec.highest + 1});
      if (spec.whole) samples.push_back({numberText(spec.lowest + 1.5), spec.lowest + 1.5});
      return samples;
    }
    case OptionKind::Choice:
      return {{"nope", "nope"}};
    case OptionKind::NumberList: {
      std::vector<Sample> samples = {{numberText(spec.lowest - 1), json::array({spec.lowest - 1})}};
      if (bounded)
        samples.push_back({"1," + numberText(spec.highest + 1), json::array({1, spec.highest + 1})});
      return samples;
    }
    case OptionKind::Weights:
      return {{"bogus=1", {{"bogus", 1}}}, {"normal=-1", {{"normal", -1}}}};
  }
  return {};
}

// The CLI's settings for `lodkit <command> in.glb -o out.glb <flag> [text]`; "" or the problem.
std::string parseCli(const char* command, const OptionSpec* spec, const std::string& text,
                     lodkit_cli::ChainSettings* settings) {
  std::vector<std::string> words = {"lodkit", command, "in.glb", "-o", "out.glb"};
  if (spec != nullptr) {
    words.push_back(spec->cliFlag);
    if (spec->kind != OptionKind::Flag) words.push_back(text);
  }
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(&word[0]);
  lodkit_cli::Arguments arguments;
  lodkit_cli::parseArguments(int(argv.size()), argv.data(), &arguments);
  const std::string unknown = lodkit_cli::unknownOption(command, arguments);
  if (!unknown.empty()) return unknown;
  return lodkit_cli::parseChainSettings(arguments, std::string(command) == "lods", settings);
}

// What the JS call's parser makes of {key: value}, as the CLI's command would compare it: the lods call's
// LodOptions; the simplify call's SimplifyOptions and attributeFit. "" or the problem.
std::string parseJs(const FrontPair& pair, const json& object, json* parsed) {
  if (pair.jsUse == lodkit::kJsLods) {
    LodOptions options;
    std::string name;
    lodkit::Status status = lodkit::wasm::readLodOptions(object, &options, &name);
    *parsed = lodJson(options);
    return status.ok() ? "" : status.message;
  }
  lodkit::wasm::SimplifyRequest request;
  lodkit::Status status = lodkit::wasm::readSimplifyRequest(object, &request);
  *parsed = {{"simplify", simplifyJson(request.options)}, {"attributeFit", request.attributeFit}};
  return status.ok() ? "" : status.message;
}

json cliParsed(const FrontPair& pair, const lodkit_cli::ChainSettings& settings) {
  if (pair.jsUse == lodkit::kJsLods) return lodJson(settings.options);
  return {{"simplify", simplifyJson(settings.options.simplify)},
          {"attributeFit", settings.options.attributeFit}};
}

// A message without the name it starts with ("--ratio must be …" → " must be …").
std::string withoutName(const std::string& message, const std::string& name) {
  if (message.compare(0, name.size(), name) != 0) return "name " + name + " missing from: " + message;
  return message.substr(name.size());
}

// Help text with its wrapping undone: every run of spaces and newlines one space.
std::string oneLine(const std::string& text) {
  std::string line;
  for (char c : text) {
    const bool space = c == ' ' || c == '\n';
    if (space && !line.empty() && line.back() == ' ') continue;
    line += space ? ' ' : c;
  }
  return line;
}

}  // namespace

TEST_CASE("the option table has no key or flag twice in one front end, and every row is complete") {
  for (unsigned use : {lodkit::kCliSimplify, lodkit::kCliLods, lodkit::kJsSimplify, lodkit::kJsLods}) {
    std::set<std::string> keys, flags;
    for (const OptionSpec& spec : lodkit::optionTable()) {
      if ((spec.uses & use) == 0) continue;
      CHECK_MESSAGE(keys.insert(spec.key).second, spec.key);
      if (spec.cliFlag != nullptr) CHECK_MESSAGE(flags.insert(spec.cliFlag).second, spec.cliFlag);
    }
    if (use == lodkit::kJsSimplify) {
      for (const char* key : lodkit::wasm::kSimplifyMeshKeys) CHECK_MESSAGE(keys.count(key) == 0, key);
    }
    if (use == lodkit::kJsLods) {
      for (const char* key : lodkit::wasm::kLodsInputKeys) CHECK_MESSAGE(keys.count(key) == 0, key);
    }
  }
  for (const OptionSpec& spec : lodkit::optionTable()) {
    INFO(spec.key);
    CHECK(spec.uses != 0);
    CHECK(((spec.uses & lodkit::kCli) != 0) == (spec.cliFlag != nullptr));
    CHECK((spec.set != nullptr));
    CHECK(std::string(spec.doc).size() > 10);
    CHECK(std::string(spec.defaultText).size() > 0);
    if (spec.kind == OptionKind::Choice) CHECK(spec.choices != nullptr);
    if (spec.cliFlag != nullptr) {
      // The CLI's own options are never shadowed by a row.
      CHECK(lodkit::findOptionByFlag(spec.cliFlag, lodkit::kCli) == &spec);
      CHECK(std::string(spec.cliFlag).rfind("--", 0) == 0);
    }
  }
}

TEST_CASE("every row both front ends read gives the same options from the CLI and from JSON") {
  for (const FrontPair& pair : kPairs) {
    lodkit_cli::ChainSettings plain;
    REQUIRE(parseCli(pair.command, nullptr, "", &plain) == "");
    json plainJs;
    REQUIRE(parseJs(pair, json::object(), &plainJs) == "");
    CHECK(cliParsed(pair, plain).dump() == plainJs.dump());
    for (const OptionSpec& spec : lodkit::optionTable()) {
      if ((spec.uses & pair.cliUse) == 0 || (spec.uses & pair.jsUse) == 0) continue;
      bool changesSomething = false;
      for (const Sample& sample : goodSamples(spec)) {
        INFO(pair.command << " " << spec.cliFlag << " " << sample.text << " / " << spec.key << ": "
                          << sample.value.dump());
        lodkit_cli::ChainSettings settings;
        REQUIRE(parseCli(pair.command, &spec, sample.text, &settings) == "");
        json fromJs;
        REQUIRE(parseJs(pair, json{{spec.key, sample.value}}, &fromJs) == "");
        const json fromCli = cliParsed(pair, settings);
        CHECK(fromCli.dump() == fromJs.dump());
        changesSomething = changesSomething || fromCli.dump() != plainJs.dump();
      }
      CHECK_MESSAGE(changesSomething, spec.key);
    }
  }
}

TEST_CASE("a bad value is refused by both front ends with the same words") {
  for (const FrontPair& pair : kPairs) {
    for (const OptionSpec& spec : lodkit::optionTable()) {
      if ((spec.uses & pair.cliUse) == 0 || (spec.uses & pair.jsUse) == 0) continue;
      for (const Sample& sample : badSamples(spec)) {
        INFO(pair.command << " " << spec.cliFlag << " " << sample.text << " / " << spec.key << ": "
                          << sample.value.dump());
        lodkit_cli::ChainSettings settings;
        const std::string cliProblem = parseCli(pair.command, &spec, sample.text, &settings);
        json ignored;
        const std::string jsProblem = parseJs(pair, json{{spec.key, sample.value}}, &ignored);
        REQUIRE(cliProblem != "");
        REQUIRE(jsProblem != "");
        CHECK(withoutName(cliProblem, spec.cliFlag) ==
              withoutName(jsProblem, "options." + std::string(spec.key)));
        if ((spec.kind == OptionKind::Number || spec.kind == OptionKind::Choice) && sample.text != "x")
          CHECK(cliProblem.find(optionExpectation(spec).substr(0, 8)) != std::string::npos);
      }
    }
  }
}

TEST_CASE("JSON rows refuse values of the wrong type, naming the key") {
  for (const OptionSpec& spec : lodkit::optionTable()) {
    if ((spec.uses & lodkit::kJs) == 0) continue;
    INFO(spec.key);
    const FrontPair& pair = (spec.uses & lodkit::kJsLods) != 0 ? kPairs[1] : kPairs[0];
    json ignored;
    const json wrong = spec.kind == OptionKind::Flag ? json(1) : json(true);
    const std::string problem = parseJs(pair, json{{spec.key, wrong}}, &ignored);
    CHECK(problem.rfind("options." + std::string(spec.key) + " must be ", 0) == 0);
  }
  json ignored;
  CHECK(parseJs(kPairs[0], json{{"ratio", 1.5}}, &ignored) == "options.ratio must be a number in [0, 1]");
  CHECK(parseJs(kPairs[1], json{{"metric", "qslim"}}, &ignored) ==
        "options.metric must be one of hoppe99, gh98, gh97");
  CHECK(parseJs(kPairs[1], json{{"levels", {1, 2}}}, &ignored) ==
        "options.levels[1] must be a number in (0, 1]");
}

TEST_CASE("the CLI keeps the messages its tests and users know") {
  lodkit_cli::ChainSettings settings;
  CHECK(parseCli("simplify", lodkit::findOptionByFlag("--pixel-error", lodkit::kCli), "0", &settings) ==
        "--pixel-error must be a number of pixels > 0");
  CHECK(parseCli("lods", lodkit::findOptionByFlag("--screen-height", lodkit::kCli), "0.5", &settings) ==
        "--screen-height must be a number of pixels >= 1");
  CHECK(parseCli("lods", lodkit::findOptionByFlag("--levels", lodkit::kCli), "1,x", &settings) ==
        "--levels must be comma-separated numbers in (0, 1]");
  CHECK(parseCli("lods", lodkit::findOptionByFlag("--weight", lodkit::kCli), "normal", &settings) ==
        "--weight must be KIND=VALUE pairs with VALUE >= 0");
  CHECK(parseCli("simplify", lodkit::findOptionByFlag("--levels", lodkit::kCli), "1", &settings) ==
        "unknown option --levels for 'simplify' (see lodkit simplify --help)");
}

TEST_CASE("layout shared-vertices means endpoint placement unless a placement is given, in both front ends") {
  const OptionSpec* layout = lodkit::findOptionByKey("layout", lodkit::kCliLods);
  REQUIRE(layout != nullptr);
  lodkit_cli::ChainSettings settings;
  REQUIRE(parseCli("lods", layout, "shared-vertices", &settings) == "");
  CHECK(settings.options.simplify.placement == lodkit::Placement::Endpoints);
  LodOptions options;
  std::string name;
  REQUIRE(lodkit::wasm::readLodOptions(json{{"layout", "shared-vertices"}}, &options, &name).ok());
  CHECK(options.simplify.placement == lodkit::Placement::Endpoints);
  REQUIRE(lodkit::wasm::readLodOptions(json{{"layout", "shared-vertices"}, {"placement", "optimal"}},
                                       &options, &name)
              .ok());
  CHECK(options.simplify.placement == lodkit::Placement::Optimal);
}

TEST_CASE("--help lists every CLI row of the command, with its default, and no row of the other command") {
  const std::string simplifyHelp = lodkit::optionsHelp(lodkit::kCliSimplify);
  const std::string lodsHelp = lodkit::optionsHelp(lodkit::kCliLods);
  for (const OptionSpec& spec : lodkit::optionTable()) {
    if (spec.cliFlag == nullptr) continue;
    INFO(spec.cliFlag);
    const std::string head = "  " + std::string(spec.cliFlag) + (spec.kind == OptionKind::Flag ? " " : "");
    CHECK(((spec.uses & lodkit::kCliSimplify) != 0) == (simplifyHelp.find(head) != std::string::npos));
    CHECK(((spec.uses & lodkit::kCliLods) != 0) == (lodsHelp.find(head) != std::string::npos));
    if (spec.kind != OptionKind::Flag)
      CHECK(oneLine(lodsHelp).find("Default " + std::string(spec.defaultText) + ".") != std::string::npos);
  }
  size_t start = 0;
  while (start < lodsHelp.size()) {
    const size_t end = lodsHelp.find('\n', start);
    CHECK(end - start <= 100);
    start = end + 1;
  }
}

TEST_CASE("the module's option keys: the table's rows and the mesh keys, once each") {
  const json keys = lodkit::wasm::optionKeysJson();
  for (const char* front : {"simplify", "lods"}) {
    std::set<std::string> seen;
    for (const json& key : keys[front]) CHECK_MESSAGE(seen.insert(key.get<std::string>()).second, key.dump());
  }
  CHECK(keys["simplify"].size() == lodkit::optionKeys(lodkit::kJsSimplify).size() + 4);
  CHECK(keys["lods"].size() == lodkit::optionKeys(lodkit::kJsLods).size() + 1);
  CHECK(keys["table"].size() == lodkit::optionTable().size());
}
