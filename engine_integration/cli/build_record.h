// Incremental builds: what an output was made from, kept beside it in a small sidecar "<output>.lodkit".
//
// The record is JSON: {"format": 1, "tool": hash of the lodkit executable, "options": the options that
// shape the output (ChainSettings::recordedOptions), "input": hash of the input's bytes, "sideFiles":
// [{"uri", "hash"}] for every buffer and image the reader fetched (URIs relative to the input's folder,
// in the order read), "output": hash of the output's bytes}. No path in it is absolute, and none names
// the input or output, so a record is the same wherever the tree is checked out.
//
// An output is up to date when its record exists and every one of those matches: the same lodkit, the
// same options, the same input and side files (all re-hashed, so a changed .bin or texture rebuilds), and
// the output still as written. Why a sidecar rather than the glTF's asset.extras: it serves .obj outputs
// too, checking it needs no parse of a large output, and the outputs stay byte-identical to what the C
// ABI and WebAssembly write. The output is written (atomically) before its record, so a run killed
// between the two leaves the old record, whose output hash no longer matches: the next run rebuilds.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lodkit/resources.h"

namespace lodkit_cli {

// XXH64, xxHash's 64-bit function (Debian's libxxhash; tests/cli checks its published values). Not
// cryptographic: it tells accidental changes apart, as make's timestamps would, without depending on
// them. Stable across platforms and runs.
uint64_t contentHash(const uint8_t* data, size_t size, uint64_t seed = 0);
std::string hashText(uint64_t hash);  // 16 lower-case hex digits

struct SideFile {
  std::string uri;  // as the asset names it, relative to its folder
  std::string hash;
};

struct BuildRecord {
  std::string tool;
  nlohmann::json options;
  std::string input;
  std::vector<SideFile> sideFiles;
  std::string output;
};

std::string recordPath(const std::string& output);  // "<output>.lodkit"

// The hash of this lodkit executable (/proc/self/exe), computed once: a rebuilt lodkit rebuilds outputs.
const std::string& toolHash();

// Reads and checks a record; false when it is absent or is not one (then the output is not lodkit's).
bool readRecord(const std::string& path, BuildRecord* record);
lodkit::Status writeRecord(const std::string& path, const BuildRecord& record);

// Whether `record` still describes `output`: same tool, options, input bytes (already hashed by the
// caller), side files re-read from `inputFolder`, and output bytes.
bool recordMatches(const BuildRecord& record, const nlohmann::json& options, const std::string& inputHash,
                   const std::string& inputFolder, const std::string& output);

// Side files through another provider, each fetched one recorded with its hash (the record's sideFiles
// and the depfile's prerequisites).
class RecordingResources final : public lodkit::ResourceProvider {
 public:
  explicit RecordingResources(std::unique_ptr<lodkit::ResourceProvider> inner) : inner_(std::move(inner)) {}
  lodkit::Status read(const std::string& name, size_t maxBytes, std::vector<uint8_t>* out) const override;
  std::vector<SideFile> sideFiles() const;

 private:
  std::unique_ptr<lodkit::ResourceProvider> inner_;
  mutable std::mutex mutex_;
  mutable std::vector<SideFile> read_;
};

}  // namespace lodkit_cli
