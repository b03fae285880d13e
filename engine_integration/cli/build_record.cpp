#include "build_record.h"

#include <xxhash.h>

#include <cstdio>
#include <cstring>

namespace lodkit_cli {

using Json = nlohmann::json;
using lodkit::Status;

namespace {

constexpr int kRecordFormat = 1;

std::string hashOfFile(const std::string& path) {
  std::vector<uint8_t> bytes;
  if (!lodkit::readWholeFile(path, lodkit::kMaxResourceBytes, &bytes).ok()) return "";
  return hashText(contentHash(bytes.data(), bytes.size()));
}

bool stringField(const Json& object, const char* key, std::string* out) {
  if (!object.contains(key) || !object[key].is_string()) return false;
  *out = object[key].get<std::string>();
  return true;
}

}  // namespace

uint64_t contentHash(const uint8_t* data, size_t size, uint64_t seed) {
  return XXH64(data, size, seed);
}

std::string hashText(uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string recordPath(const std::string& output) {
  return output + ".lodkit";
}

const std::string& toolHash() {
  static const std::string hash = hashOfFile("/proc/self/exe");
  return hash;
}

bool readRecord(const std::string& path, BuildRecord* record) {
  std::vector<uint8_t> bytes;
  if (!lodkit::readWholeFile(path, 1 << 20, &bytes).ok()) return false;
  const Json json = Json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (!json.is_object() || !json.contains("format") || json["format"] != kRecordFormat ||
      !json.contains("options") || !json["options"].is_object() || !json.contains("sideFiles") ||
      !json["sideFiles"].is_array())
    return false;
  *record = BuildRecord();
  record->options = json["options"];
  if (!stringField(json, "tool", &record->tool) || !stringField(json, "input", &record->input) ||
      !stringField(json, "output", &record->output))
    return false;
  for (const Json& side : json["sideFiles"]) {
    SideFile file;
    if (!side.is_object() || !stringField(side, "uri", &file.uri) || !stringField(side, "hash", &file.hash))
      return false;
    record->sideFiles.push_back(file);
  }
  return true;
}

Status writeRecord(const std::string& path, const BuildRecord& record) {
  Json sideFiles = Json::array();
  for (const SideFile& file : record.sideFiles) sideFiles.push_back({{"uri", file.uri}, {"hash", file.hash}});
  const Json json = {{"format", kRecordFormat}, {"tool", record.tool},    {"options", record.options},
                     {"input", record.input},   {"sideFiles", sideFiles}, {"output", record.output}};
  const std::string text = json.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
  return lodkit::writeFileAtomically(path, std::vector<uint8_t>(text.begin(), text.end()));
}

bool recordMatches(const BuildRecord& record, const Json& options, const std::string& inputHash,
                   const std::string& inputFolder, const std::string& output) {
  if (record.tool.empty() || record.tool != toolHash() || record.options != options ||
      record.input != inputHash)
    return false;
  const std::unique_ptr<lodkit::ResourceProvider> folder = lodkit::makeFolderResources(inputFolder);
  for (const SideFile& file : record.sideFiles) {
    std::vector<uint8_t> bytes;
    if (!folder->read(file.uri, lodkit::kMaxResourceBytes, &bytes).ok() ||
        hashText(contentHash(bytes.data(), bytes.size())) != file.hash)
      return false;
  }
  return hashOfFile(output) == record.output;
}

Status RecordingResources::read(const std::string& name, size_t maxBytes, std::vector<uint8_t>* out) const {
  Status status = inner_->read(name, maxBytes, out);
  if (!status.ok()) return status;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const SideFile& file : read_)
    if (file.uri == name) return status;
  read_.push_back({name, hashText(contentHash(out->data(), out->size()))});
  return status;
}

std::vector<SideFile> RecordingResources::sideFiles() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return read_;
}

}  // namespace lodkit_cli
