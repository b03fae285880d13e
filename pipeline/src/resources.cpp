#include "lodkit/resources.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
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
    // The text of the name stays inside the folder; its real path must too (a symlink out of the asset's
    // folder is refused, so a batch or server run cannot be made to read and embed other files).
    char real[PATH_MAX], root[PATH_MAX];
    if (::realpath(path.c_str(), real) == nullptr)
      return fileError("cannot open '" + path + "': no such file");
    if (::realpath(folder_.empty() ? "." : folder_.c_str(), root) == nullptr)
      return fileError("cannot open the asset's folder '" + folder_ + "'");
    const std::string realPath = real, rootPath = root;
    if (realPath.compare(0, rootPath.size(), rootPath) != 0 ||
        (realPath.size() > rootPath.size() && rootPath != "/" && realPath[rootPath.size()] != '/'))
      return fileError("refused side file '" + name + "': it resolves to '" + realPath +
                       "', outside the asset's folder");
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

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string sideFileName(const std::string& uri) {
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hexValue(uri[i + 1]) >= 0 && hexValue(uri[i + 2]) >= 0) {
      decoded.push_back(char(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2])));
      i += 2;
    } else {
      decoded.push_back(uri[i]);
    }
  }
  for (char& c : decoded)
    if (c == '\\') c = '/';
  return decoded;
}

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

namespace {

bool writeAll(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// A fresh name next to `path` that nothing has: "<path>.tmp-<pid>-<n>", claimed by `claim(name)` (an
// O_EXCL create or a link, both failing with EEXIST on an existing name — a planted symlink included).
template <class Claim>
bool claimTemporaryName(const std::string& path, Claim&& claim, std::string* name) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    *name = path + ".tmp-" + std::to_string(long(getpid())) + "-" + std::to_string(attempt);
    if (claim(*name)) return true;
    if (errno != EEXIST) return false;
  }
  return false;
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  // The output keeps the mode of the file it replaces; a new one gets 0666 less the umask.
  struct stat existing;
  const bool replacing = ::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
  const mode_t mode = replacing ? (existing.st_mode & 07777) : 0666;
  const std::string folder = folderOf(path);
  std::string temporary;
  int fd = -1;
#ifdef O_TMPFILE
  // An unnamed file in the output's folder: a run killed before the rename leaves nothing behind.
  fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
#endif
  const bool unnamed = fd >= 0;
  if (!unnamed) {
    const bool claimed = claimTemporaryName(
        path,
        [&](const std::string& name) {
          fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
          return fd >= 0;
        },
        &temporary);
    if (!claimed) return fileError("cannot create a temporary file next to '" + path + "'");
  }
  auto fail = [&](const std::string& message) {
    if (fd >= 0) ::close(fd);
    if (!temporary.empty()) ::unlink(temporary.c_str());
    return fileError(message);
  };
  if (!writeAll(fd, bytes)) return fail("cannot write '" + path + "' (disk full?)");
  if (replacing && ::fchmod(fd, mode) != 0) return fail("cannot set the mode of '" + path + "'");
  if (::fsync(fd) != 0) return fail("cannot write '" + path + "' to the disk (fsync)");
  if (unnamed) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    const bool linked = claimTemporaryName(
        path,
        [&](const std::string& name) {
          return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0;
        },
        &temporary);
    if (!linked) return fail("cannot name the temporary file next to '" + path + "'");
  }
  if (::close(fd) != 0) {
    fd = -1;
    return fail("cannot write '" + path + "' (close)");
  }
  fd = -1;
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    return fail("cannot rename '" + temporary + "' to '" + path + "'");
  temporary.clear();
  const int directory = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory >= 0) {  // the rename itself made durable; best effort (some filesystems refuse)
    ::fsync(directory);
    ::close(directory);
  }
  return Status::success();
}

}  // namespace lodkit
