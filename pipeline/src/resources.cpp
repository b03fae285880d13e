#include "lodkit/resources.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace lodkit {
namespace {

Status fileError(const std::string& message) {
  return Status::failure(StatusCode::InvalidArgument, message);
}

class FolderResources final : public ResourceProvider {
 public:
  explicit FolderResources(std::string folder) : folder_(std::move(folder)) {}
  Status read(const std::string& name, size_t maxBytes, std::vector<uint8_t>* out) const override {
    std::string problem = uriConfinementProblem(name);
    if (!problem.empty()) return fileError("refused side file '" + name + "': " + problem);
    std::string path = folder_.empty() ? name : folder_ + "/" + name;
    return readWholeFile(path, maxBytes, out);
  }

 private:
  std::string folder_;
};

class MemoryResources final : public ResourceProvider {
 public:
  explicit MemoryResources(std::map<std::string, std::vector<uint8_t>> files) : files_(std::move(files)) {}
  Status read(const std::string& name, size_t maxBytes, std::vector<uint8_t>* out) const override {
    std::string problem = uriConfinementProblem(name);
    if (!problem.empty()) return fileError("refused side file '" + name + "': " + problem);
    auto found = files_.find(name);
    if (found == files_.end()) return fileError("side file '" + name + "' was not provided");
    if (found->second.size() > maxBytes) {
      return fileError("side file '" + name + "' is larger than " + std::to_string(maxBytes) + " bytes");
    }
    *out = found->second;
    return Status::success();
  }

 private:
  std::map<std::string, std::vector<uint8_t>> files_;
};

}  // namespace

std::string uriConfinementProblem(const std::string& name) {
  if (name.empty()) return "empty name";
  if (name[0] == '/') return "absolute path";
  if (name.find('\\') != std::string::npos) return "backslash in path";
  if (name.find('\0') != std::string::npos) return "NUL byte in path";
  // A scheme ("file:", "http:", "C:") is letters followed by ':' before any '/'.
  size_t colon = name.find(':');
  if (colon != std::string::npos && name.find('/') > colon) return "URI scheme or drive letter";
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    if (name.compare(start, end - start, "..") == 0) return "'..' leaves the asset's folder";
    start = end + 1;
  }
  return {};
}

std::unique_ptr<ResourceProvider> makeFolderResources(const std::string& folder) {
  return std::make_unique<FolderResources>(folder);
}

std::unique_ptr<ResourceProvider> makeMemoryResources(std::map<std::string, std::vector<uint8_t>> files) {
  return std::make_unique<MemoryResources>(std::move(files));
}

Status readWholeFile(const std::string& path, size_t maxBytes, std::vector<uint8_t>* out) {
  out->clear();
  struct stat info;
  if (stat(path.c_str(), &info) != 0) return fileError("cannot open '" + path + "': no such file");
  if (!S_ISREG(info.st_mode)) return fileError("'" + path + "' is not a regular file");
  if (static_cast<unsigned long long>(info.st_size) > maxBytes) {
    return fileError("'" + path + "' has " + std::to_string(info.st_size) +
                     " bytes, more than the limit of " + std::to_string(maxBytes));
  }
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return fileError("cannot open '" + path + "'");
  out->resize(static_cast<size_t>(info.st_size));
  size_t got = out->empty() ? 0 : std::fread(out->data(), 1, out->size(), file);
  std::fclose(file);
  if (got != out->size()) {
    out->clear();
    return fileError("cannot read all of '" + path + "'");
  }
  return Status::success();
}

Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::string temporary = path + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) return fileError("cannot create '" + temporary + "'");
  size_t written = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file);
  bool flushed = std::fflush(file) == 0;
  bool closed = std::fclose(file) == 0;
  if (written != bytes.size() || !flushed || !closed) {
    std::remove(temporary.c_str());
    return fileError("cannot write '" + path + "' (disk full?)");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return fileError("cannot rename '" + temporary + "' to '" + path + "'");
  }
  return Status::success();
}

}  // namespace lodkit
