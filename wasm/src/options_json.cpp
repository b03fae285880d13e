// Option objects from JSON (see options_json.h). nlohmann::json is used without exceptions: every value
// is type-checked before it is read, and parse errors come back as a discarded value.
#include "options_json.h"

#include "wasm_api.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace lodkit::wasm {
namespace {

using nlohmann::json;

std::string describe(const json& value) { return value.dump(); }

Status invalid(std::string message) { return Status::failure(StatusCode::InvalidArgument, std::move(message)); }

bool kindFromName(const std::string& name, AttributeKind* kind) {
  const AttributeKind kinds[] = {AttributeKind::Normal,  AttributeKind::Color,  AttributeKind::Texcoord,
                                 AttributeKind::Tangent, AttributeKind::Weight, AttributeKind::Generic};
  for (AttributeKind candidate : kinds) {
    if (name == attributeKindName(candidate)) {
      *kind = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace

// Absent key: *out unchanged. Present: a finite number in [lowest, highest] or an error naming the key.
Status readNumber(const json& object, const char* key, double lowest, double highest, double* out) {
  auto found = object.find(key);
  if (found == object.end() || found->is_null()) return Status::success();
  if (!found->is_number()) return invalid("options." + std::string(key) + " = " + describe(*found) + " is not a number");
  double value = found->get<double>();
  if (!std::isfinite(value) || value < lowest || value > highest) {
    return invalid("options." + std::string(key) + " = " + describe(*found) + " is not in [" +
                   json(lowest).dump() + ", " + json(highest).dump() + "]");
  }
  *out = value;
  return Status::success();
}

Status readBoolean(const json& object, const char* key, bool* out) {
  auto found = object.find(key);
  if (found == object.end() || found->is_null()) return Status::success();
  if (!found->is_boolean()) return invalid("options." + std::string(key) + " = " + describe(*found) + " is not true or false");
  *out = found->get<bool>();
  return Status::success();
}

Status parseOptionsObject(const char* text, json* object) {
  if (text == nullptr || *text == '\0') {
    *object = json::object();
    return Status::success();
  }
  json parsed = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return invalid("options are not valid JSON");
  if (parsed.is_null()) parsed = json::object();
  if (!parsed.is_object()) return invalid("options must be an object, not " + describe(parsed));
  *object = std::move(parsed);
  return Status::success();
}

Status readAttributeLayout(const json& object, const char* key, const std::string& prefix,
                           AttributeSchema* schema) {
  schema->groups.clear();
  auto found = object.find(key);
  if (found == object.end() || found->is_null()) return Status::success();
  const std::string name = prefix + key;
  if (!found->is_array()) return invalid(name + " must be an array of {kind, width}");
  for (size_t i = 0; i < found->size(); ++i) {
    const json& entry = (*found)[i];
    const std::string where = name + "[" + std::to_string(i) + "]";
    if (!entry.is_object()) return invalid(where + " must be an object {kind, width}");
    auto kindValue = entry.find("kind");
    AttributeKind kind = AttributeKind::Generic;
    if (kindValue == entry.end() || !kindValue->is_string() ||
        !kindFromName(kindValue->get_ref<const std::string&>(), &kind)) {
      return invalid(where + ".kind must be one of normal, color, texcoord, tangent, weight, generic");
    }
    auto widthValue = entry.find("width");
    if (widthValue == entry.end() || !widthValue->is_number_integer() || widthValue->get<int64_t>() < 1 ||
        widthValue->get<int64_t>() > 16) {
      return invalid(where + ".width must be an integer in [1, 16]");
    }
    schema->groups.push_back(makeAttributeGroup(kind, uint32_t(widthValue->get<int64_t>())));
  }
  return Status::success();
}

Status readCount(const json& object, const char* key, size_t lowest, size_t* out) {
  double value = double(*out);
  Status status = readNumber(object, key, double(lowest), 9007199254740991.0, &value);
  if (!status.ok()) return status;
  if (value != std::floor(value)) return invalid("options." + std::string(key) + " must be a whole number");
  *out = size_t(value);
  return Status::success();
}

Status readSeed(const json& object, const char* key, uint64_t* out) {
  double value = double(*out);
  Status status = readNumber(object, key, 0.0, 9007199254740991.0, &value);
  if (!status.ok()) return status;
  if (value != std::floor(value)) return invalid("options." + std::string(key) + " must be a whole number");
  *out = uint64_t(value);
  return Status::success();
}

Status readAttributeWeights(const json& object, const char* key, const AttributeSchema& schema,
                            std::vector<float>* weights) {
  weights->clear();
  auto found = object.find(key);
  if (found == object.end() || found->is_null()) return Status::success();
  const std::string name = "options." + std::string(key);
  const size_t groups = schema.groups.size();
  weights->resize(groups);
  if (found->is_array()) {
    if (found->size() != groups) {
      return invalid(name + " has " + std::to_string(found->size()) + " entries but attributeLayout has " +
                     std::to_string(groups) + " groups");
    }
    for (size_t i = 0; i < groups; ++i) {
      const json& value = (*found)[i];
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
        return invalid(name + "[" + std::to_string(i) + "] = " + describe(value) + " is not a number >= 0");
      }
      (*weights)[i] = value.get<float>();
    }
    return Status::success();
  }
  if (!found->is_object()) return invalid(name + " must be an object {kind: weight} or an array");
  for (auto entry = found->begin(); entry != found->end(); ++entry) {
    AttributeKind kind;
    if (!kindFromName(entry.key(), &kind)) {
      return invalid(name + "." + entry.key() + " is not an attribute kind (normal, color, texcoord, tangent, weight, generic)");
    }
    if (!entry->is_number() || !std::isfinite(entry->get<double>()) || entry->get<double>() < 0) {
      return invalid(name + "." + entry.key() + " = " + describe(*entry) + " is not a number >= 0");
    }
  }
  for (size_t i = 0; i < groups; ++i) {
    const AttributeKind kind = schema.groups[i].kind;
    auto value = found->find(attributeKindName(kind));
    (*weights)[i] = value != found->end() ? value->get<float>() : defaultAttributeWeight(kind);
  }
  return Status::success();
}

Status readSimplifyRequest(const json& object, SimplifyRequest* request) {
  // The table's rows (lodkit/option_table.h) set SimplifyOptions through a LodOptions; attributeFit is the
  // request's (the call refits once, after simplifying).
  LodOptions lodOptions;
  lodOptions.simplify = request->options;
  lodOptions.attributeFit = request->attributeFit;
  std::string problem = applyJsonOptions(object, kJsSimplify, &lodOptions);
  if (!problem.empty()) return invalid(std::move(problem));
  request->options = std::move(lodOptions.simplify);
  request->attributeFit = lodOptions.attributeFit;

  // The mesh's description (kSimplifyMeshKeys): how vertices become wedges and what the attributes are.
  const double unbounded = std::numeric_limits<double>::max();
  Status status;
  if (!(status = readNumber(object, "weldEpsilon", 0.0, unbounded, &request->weld.epsilon)).ok()) return status;
  if (!(status = readBoolean(object, "keepInputVertices", &request->keepInputVertices)).ok()) return status;
  if (!(status = readBoolean(object, "reportProgress", &request->reportProgress)).ok()) return status;
  if (!(status = readAttributeLayout(object, "attributeLayout", "options.", &request->schema)).ok()) return status;
  return readAttributeWeights(object, "weights", request->schema, &request->options.attributeWeights);
}

Status readLodOptions(const json& object, LodOptions* options, std::string* name) {
  std::string problem = applyJsonOptions(object, kJsLods, options);
  if (!problem.empty()) return invalid(std::move(problem));
  auto nameValue = object.find("name");
  if (nameValue != object.end() && !nameValue->is_null()) {
    if (!nameValue->is_string() || nameValue->get_ref<const std::string&>().empty()) {
      return invalid("options.name must be a non-empty string");
    }
    *name = nameValue->get<std::string>();
  }
  return Status::success();
}

json optionKeysJson() {
  json simplify = optionKeys(kJsSimplify);
  for (const char* key : kSimplifyMeshKeys) simplify.push_back(key);
  json lods = optionKeys(kJsLods);
  for (const char* key : kLodsInputKeys) lods.push_back(key);
  json measure = json::array();
  for (const char* key : kMeasureKeys) measure.push_back(key);
  return {{"simplify", std::move(simplify)},
          {"lods", std::move(lods)},
          {"measure", std::move(measure)},
          {"table", optionTableJson()}};
}

}  // namespace lodkit::wasm

extern "C" const char* lodkitWasmOptionTable() {
  static const std::string text = lodkit::wasm::optionKeysJson().dump();
  return text.c_str();
}
