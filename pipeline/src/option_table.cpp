// The option rows (lodkit/option_table.h) and the one parser per kind that both front ends use.
// nlohmann::json is used without exceptions: every value is type-checked before it is read.
#include "lodkit/option_table.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace lodkit {
namespace {

using nlohmann::json;

constexpr double kUnbounded = std::numeric_limits<double>::max();
constexpr double kLargestWhole = 9007199254740991.0;  // 2^53 - 1, the largest exact JS integer

const char* const kMetricNames[] = {"hoppe99", "gh98", "gh97", nullptr};
const Metric kMetrics[] = {Metric::Hoppe99, Metric::GH98, Metric::GH97};
const char* const kPlacementNames[] = {"optimal", "endpoints", nullptr};
const Placement kPlacements[] = {Placement::Optimal, Placement::Endpoints};
const char* const kLayoutNames[] = {"msft_lod", "nodes", "shared-vertices", nullptr};
const LodLayout kLayouts[] = {LodLayout::MsftLod, LodLayout::Nodes, LodLayout::SharedVertices};

using Setter = void (*)(LodOptions*, const OptionValue&);

// Row builders, one per kind: the fields a kind does not use stay zero / nullptr.
OptionSpec row(const char* key, const char* cliFlag, OptionKind kind, unsigned uses, const char* defaultText,
               const char* doc, Setter set) {
  OptionSpec spec{};
  spec.key = key;
  spec.cliFlag = cliFlag;
  spec.kind = kind;
  spec.uses = uses;
  spec.defaultText = defaultText;
  spec.doc = doc;
  spec.set = set;
  return spec;
}

OptionSpec flag(const char* key, const char* cliFlag, unsigned uses, bool flagSets, const char* defaultText,
                const char* doc, Setter set) {
  OptionSpec spec = row(key, cliFlag, OptionKind::Flag, uses, defaultText, doc, set);
  spec.flagSets = flagSets;
  return spec;
}

OptionSpec number(const char* key, const char* cliFlag, unsigned uses, double lowest, double highest,
                  bool lowestOpen, bool whole, const char* expected, const char* cliValue,
                  const char* defaultText, const char* doc, Setter set) {
  OptionSpec spec = row(key, cliFlag, OptionKind::Number, uses, defaultText, doc, set);
  spec.lowest = lowest;
  spec.highest = highest;
  spec.lowestOpen = lowestOpen;
  spec.whole = whole;
  spec.expected = expected;
  spec.cliValue = cliValue;
  return spec;
}

OptionSpec choice(const char* key, const char* cliFlag, unsigned uses, const char* const* names,
                  const char* defaultText, const char* doc, Setter set) {
  OptionSpec spec = row(key, cliFlag, OptionKind::Choice, uses, defaultText, doc, set);
  spec.choices = names;
  return spec;
}

OptionSpec list(const char* key, const char* cliFlag, unsigned uses, double lowest, double highest,
                bool lowestOpen, const char* cliValue, const char* defaultText, const char* doc, Setter set) {
  OptionSpec spec = row(key, cliFlag, OptionKind::NumberList, uses, defaultText, doc, set);
  spec.lowest = lowest;
  spec.highest = highest;
  spec.lowestOpen = lowestOpen;
  spec.cliValue = cliValue;
  return spec;
}

OptionSpec weights(const char* key, const char* cliFlag, unsigned uses, const char* cliValue,
                   const char* defaultText, const char* doc, Setter set) {
  OptionSpec spec = row(key, cliFlag, OptionKind::Weights, uses, defaultText, doc, set);
  spec.cliValue = cliValue;
  return spec;
}

std::vector<OptionSpec> makeTable() {
  using V = const OptionValue&;
  return {
      // The chain's levels (lods).
      list("levels", "--levels", kCliLods | kJsLods, 0.0, 1.0, true, "R,...", "[1, 0.5, 0.25, 0.125, 0.0625]",
           "Face-count ratios per level, descending; 1 = the original.",
           [](LodOptions* o, V v) { o->ratios = v.list; }),
      list("errors", "--errors", kCliLods | kJsLods, 0.0, kUnbounded, false, "E,...", "none",
           "Error bounds per level after the original, ascending (relative to the mesh's extent); overrides "
           "levels.",
           [](LodOptions* o, V v) { o->errors = v.list; }),
      choice("layout", "--layout", kCliLods | kJsLods, kLayoutNames, "'msft_lod'",
             "How levels are written: MSFT_lod nodes, plain extra nodes, or index-only levels over one "
             "vertex buffer ('shared-vertices' means placement 'endpoints' unless a placement is given).",
             [](LodOptions* o, V v) { o->layout = kLayouts[v.choice]; }),
      // One simplification's targets (the JS simplify call; the CLI's simplify targets are per asset).
      number("ratio", nullptr, kJsSimplify, 0.0, 1.0, false, false, nullptr, nullptr, "0",
             "Target face count as a fraction of the input's (0..1). Used when targetFaces is 0 or absent.",
             [](LodOptions* o, V v) { o->simplify.targetRatio = v.number; }),
      number("targetFaces", nullptr, kJsSimplify, 0.0, kLargestWhole, false, true, "a whole number >= 0",
             nullptr, "0", "Target face count; 0 = as far as maxError and the validity checks allow.",
             [](LodOptions* o, V v) { o->simplify.targetFaces = size_t(v.number); }),
      number("maxError", nullptr, kJsSimplify, 0.0, kUnbounded, false, false, nullptr, nullptr, "unbounded",
             "Largest collapse error allowed, relative to the largest bounding-box extent.",
             [](LodOptions* o, V v) { o->simplify.maxError = v.number; }),
      // The simplifier (core/include/lodkit/simplify.h), for every level.
      choice("metric", "--metric", kEveryFront, kMetricNames, "'hoppe99'",
             "The quadric: 'hoppe99' (the paper's), 'gh98' or 'gh97' (Garland-Heckbert).",
             [](LodOptions* o, V v) { o->simplify.metric = kMetrics[v.choice]; }),
      flag("memoryless", "--no-memoryless", kEveryFront, false, "true",
           "Quadrics from the mesh simplified so far (paper 6.1).",
           [](LodOptions* o, V v) { o->simplify.memoryless = v.flag; }),
      flag("preserveVolume", "--no-volume", kEveryFront, false, "true",
           "Keep the enclosed volume (paper 6.2).",
           [](LodOptions* o, V v) { o->simplify.preserveVolume = v.flag; }),
      flag("keepStraightBorders", "--no-straight-borders", kEveryFront, false, "true",
           "Straight open borders keep their line and corners (curved ones follow the boundary quadric).",
           [](LodOptions* o, V v) { o->simplify.keepStraightBorders = v.flag; }),
      flag("lockBorder", "--lock-borders", kEveryFront, true, "false",
           "Vertices on open boundaries never move.",
           [](LodOptions* o, V v) { o->simplify.lockBorders = v.flag; }),
      choice("placement", "--placement", kEveryFront, kPlacementNames, "'optimal'",
             "'optimal': positions and attributes solved; 'endpoints': output vertices are input vertices.",
             [](LodOptions* o, V v) { o->simplify.placement = kPlacements[v.choice]; }),
      flag("refineEndpoints", "--no-refine-endpoints", kEveryFront, false, "true",
           "With placement 'endpoints': after the last collapse a vertex may move to an input vertex merged "
           "into it that fits the input better.",
           [](LodOptions* o, V v) { o->simplify.refineEndpoints = v.flag; }),
      flag("allowSloppy", "--allow-sloppy", kEveryFront, true, "false",
           "A run (each level of a chain) left more than 5 % above its face target is finished by vertex "
           "clustering (placement 'optimal' only; the report's `clustered` says when).",
           [](LodOptions* o, V v) { o->simplify.allowSloppy = v.flag; }),
      flag(
          "attributeFit", "--attribute-fit", kEveryFront, true, "false",
          "After the last collapse, re-solve every vertex's attributes by least squares against the input "
          "(lodkit/attribute_fit.h; placement 'optimal' only; skin weights are kept): 0-21 % lower attribute "
          "error (bunny normals 5-8 %), about a third more time on a chain. The report's `attributesFitted` "
          "says when.",
          [](LodOptions* o, V v) { o->attributeFit = v.flag; }),
      weights(
          "weights", "--weight", kCli | kJsLods, "K=V,...", "the core's defaultAttributeWeight per kind",
          "Attribute weights α by kind: normal, color, texcoord (uv on the command line), tangent, weight, "
          "morph (morph targets and custom streams).",
          [](LodOptions* o, V v) { o->weights = v.weights; }),
      // The simplify call's finer controls (SimplifyOptions), which the chain leaves at their defaults.
      flag(
          "meshoptWeights", nullptr, kJsSimplify, true, "false",
          "The given weights are meshoptimizer's (simplifyWithAttributes), not α: scaled so attributes weigh "
          "against positions as there (SimplifyOptions.meshoptWeights); LodkitSimplifier sets it.",
          [](LodOptions* o, V v) { o->simplify.meshoptWeights = v.flag; }),
      number("boundaryWeight", nullptr, kJsSimplify, 0.0, kUnbounded, false, false, nullptr, nullptr, "1",
             "Weight of the edge quadrics on open boundaries.",
             [](LodOptions* o, V v) { o->simplify.boundaryWeight = v.number; }),
      number("sharpEdgeWeight", nullptr, kJsSimplify, 0.0, kUnbounded, false, false, nullptr, nullptr, "1",
             "Weight of the edge quadrics on attribute discontinuities (creases, seams).",
             [](LodOptions* o, V v) { o->simplify.sharpEdgeWeight = v.number; }),
      number("maxNormalRotationDeg", nullptr, kJsSimplify, 0.0, 180.0, false, false, nullptr, nullptr, "60",
             "Veto a collapse that turns a surviving face's normal by more than this many degrees.",
             [](LodOptions* o, V v) { o->simplify.maxNormalRotationDeg = v.number; }),
      flag("allowComponentRemoval", nullptr, kJsSimplify, true, "false",
           "Allow collapses that delete the last faces around a vertex.",
           [](LodOptions* o, V v) { o->simplify.allowComponentRemoval = v.flag; }),
      flag("permissive", nullptr, kJsSimplify, true, "false",
           "Endpoints placement: let a vertex collapse across its attribute seams onto another's wedges even "
           "when an attribute is outside the cost (meshoptimizer's 'Permissive').",
           [](LodOptions* o, V v) { o->simplify.permissive = v.flag; }),
      // The chain's post-passes, measurement and switch points.
      flag("optimizeOverdraw", "--overdraw", kCli | kJsLods, true, "false",
           "Also optimize each level for overdraw (meshopt_optimizeOverdraw).",
           [](LodOptions* o, V v) { o->optimizeOverdraw = v.flag; }),
      number(
          "measureSamples", "--samples", kCli | kJsLods, 0.0, kLargestWhole, false, true,
          "a whole number >= 0", "N", "0",
          "Error-measure samples per level and direction; 0 = one per 8 faces, 4,000..25,000, plus as many "
          "vertex probes at most for the max (the report's rmsUncertainty is the rms's relative standard error).",
          [](LodOptions* o, V v) { o->measureSamples = size_t(v.number); }),
      number("pixelTolerance", "--pixel-error", kCli | kJsLods, 0.0, kUnbounded, true, false,
             "a number of pixels > 0", "P", "1",
             "A level serves while its measured error spans at most this many pixels (sets the "
             "MSFT_screencoverage thresholds).",
             [](LodOptions* o, V v) { o->pixelTolerance = v.number; }),
      number("screenHeightPixels", "--screen-height", kCli | kJsLods, 1.0, kUnbounded, false, false,
             "a number of pixels >= 1", "H", "1080",
             "The height in pixels of the screen pixelTolerance is for.",
             [](LodOptions* o, V v) { o->screenHeightPixels = v.number; }),
  };
}

std::string numberText(double value) {
  if (value >= kUnbounded) return "inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  // The shortest form that reads back the same, so 0.1 is "0.1", not "0.10000000000000001".
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return text;
}

bool inRange(const OptionSpec& spec, double value) {
  if (!std::isfinite(value) || value > spec.highest) return false;
  if (spec.lowestOpen ? !(value > spec.lowest) : !(value >= spec.lowest)) return false;
  return !spec.whole || value == std::floor(value);
}

// "a number in (0, 1]", "a whole number >= 0", "a number > 0".
std::string rangeExpectation(const OptionSpec& spec) {
  std::string text = spec.whole ? "a whole number" : "a number";
  if (spec.highest >= kUnbounded) return text + (spec.lowestOpen ? " > " : " >= ") + numberText(spec.lowest);
  return text + " in " + (spec.lowestOpen ? "(" : "[") + numberText(spec.lowest) + ", " +
         numberText(spec.highest) + "]";
}

std::string choiceNames(const OptionSpec& spec, const char* separator) {
  std::string names;
  for (const char* const* name = spec.choices; *name != nullptr; ++name)
    names += (name == spec.choices ? "" : separator) + std::string(*name);
  return names;
}

bool choiceIndex(const OptionSpec& spec, const std::string& name, size_t* index) {
  for (size_t i = 0; spec.choices[i] != nullptr; ++i) {
    if (name == spec.choices[i]) {
      *index = i;
      return true;
    }
  }
  return false;
}

const char* const kWeightKinds[] = {"normal", "color", "texcoord", "tangent", "weight", "morph"};
constexpr char kWeightExpectation[] = "a number >= 0";

// The weight of a kind by name ("uv" too when the command line spelt it); nullptr when there is none.
float* weightOf(AttributeWeights* weights, const std::string& kind, bool acceptUv) {
  float* fields[] = {&weights->normal,  &weights->color,  &weights->texcoord,
                     &weights->tangent, &weights->weight, &weights->morph};
  if (acceptUv && kind == "uv") return &weights->texcoord;
  for (size_t i = 0; i < 6; ++i)
    if (kind == kWeightKinds[i]) return fields[i];
  return nullptr;
}

std::string unknownWeightKind(const std::string& name, const std::string& kind) {
  return name + " has no kind '" + kind + "' (normal, color, texcoord, tangent, weight, morph)";
}

// Both front ends' message: "<name> must be <expectation>". The value is not repeated: the command line
// or the caller's object has it, and the CLI's messages have always read so (its tests compare them).
std::string mustBe(const std::string& name, const std::string& expectation) {
  return name + " must be " + expectation;
}

bool parseNumberText(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(*out);
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

std::string applyJsonOption(const OptionSpec& spec, const json& given, LodOptions* options) {
  const std::string name = "options." + std::string(spec.key);
  OptionValue value;
  switch (spec.kind) {
    case OptionKind::Flag:
      if (!given.is_boolean()) return mustBe(name, "true or false");
      value.flag = given.get<bool>();
      break;
    case OptionKind::Number:
      if (!given.is_number() || !inRange(spec, given.get<double>()))
        return mustBe(name, optionExpectation(spec));
      value.number = given.get<double>();
      break;
    case OptionKind::Choice:
      if (!given.is_string() || !choiceIndex(spec, given.get_ref<const std::string&>(), &value.choice))
        return mustBe(name, optionExpectation(spec));
      break;
    case OptionKind::NumberList:
      if (!given.is_array() || given.empty())
        return mustBe(name, "a non-empty array of " + optionExpectation(spec));
      for (size_t i = 0; i < given.size(); ++i) {
        if (!given[i].is_number() || !inRange(spec, given[i].get<double>()))
          return mustBe(name + "[" + std::to_string(i) + "]", rangeExpectation(spec));
        value.list.push_back(given[i].get<double>());
      }
      break;
    case OptionKind::Weights:
      if (!given.is_object()) return mustBe(name, "an object {kind: weight}");
      for (auto entry = given.begin(); entry != given.end(); ++entry) {
        float* weight = weightOf(&value.weights, entry.key(), false);
        if (weight == nullptr) return unknownWeightKind(name, entry.key());
        if (!entry->is_number() || !std::isfinite(entry->get<double>()) || entry->get<double>() < 0)
          return mustBe(name + "." + entry.key(), kWeightExpectation);
        *weight = entry->get<float>();
      }
      break;
  }
  assert(spec.set != nullptr && (spec.kind != OptionKind::Choice || spec.choices[value.choice] != nullptr));
  spec.set(options, value);
  return "";
}

}  // namespace

const std::vector<OptionSpec>& optionTable() {
  static const std::vector<OptionSpec> table = makeTable();
  return table;
}

const OptionSpec* findOptionByKey(const std::string& key, unsigned use) {
  for (const OptionSpec& spec : optionTable())
    if ((spec.uses & use) != 0 && key == spec.key) return &spec;
  return nullptr;
}

const OptionSpec* findOptionByFlag(const std::string& flag, unsigned use) {
  for (const OptionSpec& spec : optionTable())
    if ((spec.uses & use) != 0 && spec.cliFlag != nullptr && flag == spec.cliFlag) return &spec;
  return nullptr;
}

std::string optionExpectation(const OptionSpec& spec) {
  if (spec.expected != nullptr) return spec.expected;
  switch (spec.kind) {
    case OptionKind::Flag:
      return "true or false";
    case OptionKind::Number:
      return rangeExpectation(spec);
    case OptionKind::Choice:
      return "one of " + choiceNames(spec, ", ");
    case OptionKind::NumberList:
      return (spec.whole ? "whole numbers" : "numbers") + rangeExpectation(spec).substr(spec.whole ? 14 : 8);
    case OptionKind::Weights:
      return "KIND=VALUE pairs with VALUE >= 0";
  }
  return "";
}

std::string applyCliOption(const OptionSpec& spec, const std::string& text, LodOptions* options) {
  const std::string name = spec.cliFlag;
  OptionValue value;
  switch (spec.kind) {
    case OptionKind::Flag:
      value.flag = spec.flagSets;
      break;
    case OptionKind::Number:
      if (!parseNumberText(text, &value.number) || !inRange(spec, value.number))
        return mustBe(name, optionExpectation(spec));
      break;
    case OptionKind::Choice:
      if (!choiceIndex(spec, text, &value.choice)) return mustBe(name, optionExpectation(spec));
      break;
    case OptionKind::NumberList: {
      const std::vector<std::string> parts = splitCommas(text);
      for (size_t i = 0; i < parts.size(); ++i) {
        double entry;
        if (!parseNumberText(parts[i], &entry))
          return mustBe(name, "comma-separated " + optionExpectation(spec));
        if (!inRange(spec, entry))
          return mustBe(name + "[" + std::to_string(i) + "]", rangeExpectation(spec));
        value.list.push_back(entry);
      }
      break;
    }
    case OptionKind::Weights:
      value.weights = options->weights;  // --weight adds to what an earlier row set (none today)
      if (text.empty()) break;
      for (const std::string& pair : splitCommas(text)) {
        const size_t equals = pair.find('=');
        if (equals == std::string::npos) return mustBe(name, optionExpectation(spec));
        const std::string kind = pair.substr(0, equals);
        float* weight = weightOf(&value.weights, kind, true);
        if (weight == nullptr) return unknownWeightKind(name, kind);
        double number;
        if (!parseNumberText(pair.substr(equals + 1), &number) || number < 0)
          return mustBe(name + "." + kind, kWeightExpectation);
        *weight = float(number);
      }
      break;
  }
  assert(spec.set != nullptr && (spec.kind != OptionKind::Choice || spec.choices[value.choice] != nullptr));
  spec.set(options, value);
  return "";
}

std::string applyJsonOptions(const json& object, unsigned use, LodOptions* options) {
  for (const OptionSpec& spec : optionTable()) {
    if ((spec.uses & use) == 0) continue;
    auto found = object.find(spec.key);
    if (found == object.end() || found->is_null()) continue;
    std::string problem = applyJsonOption(spec, *found, options);
    if (!problem.empty()) return problem;
  }
  auto placement = object.find("placement");
  finishOptions(placement != object.end() && !placement->is_null(), options);
  return "";
}

void finishOptions(bool placementGiven, LodOptions* options) {
  if (options->layout == LodLayout::SharedVertices && !placementGiven)
    options->simplify.placement = Placement::Endpoints;
}

std::string optionsHelp(unsigned use) {
  constexpr size_t kDocColumn = 30, kWidth = 100;
  std::string help;
  for (const OptionSpec& spec : optionTable()) {
    if ((spec.uses & use) == 0 || spec.cliFlag == nullptr) continue;
    std::string head = "  " + std::string(spec.cliFlag);
    if (spec.kind == OptionKind::Choice)
      head += " " + choiceNames(spec, "|");
    else if (spec.cliValue != nullptr)
      head += " " + std::string(spec.cliValue);
    std::string doc = spec.doc;
    if (spec.kind == OptionKind::Flag && !spec.flagSets) {
      // A --no-… flag: the doc says what is on by default.
      if (doc[0] >= 'A' && doc[0] <= 'Z') doc[0] = char(doc[0] - 'A' + 'a');
      doc = "turns off: " + doc;
    } else if (spec.kind != OptionKind::Flag) {
      doc += " Default " + std::string(spec.defaultText) + ".";
    }
    // The doc wrapped at kWidth, every line from kDocColumn; a long head gets a line of its own.
    std::string line =
        head.size() + 1 < kDocColumn ? head + std::string(kDocColumn - head.size(), ' ') : head;
    if (head.size() + 1 >= kDocColumn) {
      help += line + "\n";
      line = std::string(kDocColumn, ' ');
    }
    size_t start = 0;
    bool first = true;
    while (start < doc.size()) {
      size_t end = doc.find(' ', start);
      if (end == std::string::npos) end = doc.size();
      const std::string word = doc.substr(start, end - start);
      if (!first && line.size() + 1 + word.size() > kWidth) {
        help += line + "\n";
        line = std::string(kDocColumn, ' ') + word;
      } else {
        line += (first ? "" : " ") + word;
      }
      first = false;
      start = end + 1;
    }
    help += line + "\n";
  }
  return help;
}

std::vector<std::string> optionKeys(unsigned use) {
  std::vector<std::string> keys;
  for (const OptionSpec& spec : optionTable())
    if ((spec.uses & use) != 0) keys.push_back(spec.key);
  return keys;
}

json optionTableJson() {
  const char* const kindNames[] = {"flag", "number", "choice", "numberList", "weights"};
  const std::pair<unsigned, const char*> useNames[] = {
      {kCliSimplify, "cliSimplify"}, {kCliLods, "cliLods"}, {kJsSimplify, "jsSimplify"}, {kJsLods, "jsLods"}};
  json rows = json::array();
  for (const OptionSpec& spec : optionTable()) {
    json uses = json::array();
    for (const auto& use : useNames)
      if ((spec.uses & use.first) != 0) uses.push_back(use.second);
    rows.push_back({{"key", spec.key},
                    {"cli", spec.cliFlag != nullptr ? json(spec.cliFlag) : json(nullptr)},
                    {"kind", kindNames[size_t(spec.kind)]},
                    {"uses", std::move(uses)},
                    {"expected", optionExpectation(spec)},
                    {"default", spec.defaultText},
                    {"doc", spec.doc}});
  }
  return rows;
}

}  // namespace lodkit
