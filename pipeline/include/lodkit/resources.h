// lodkit/resources.h — where an asset's side files (.bin buffers, images) come from.
//
// The readers never touch the filesystem themselves: a glTF names its buffers and images by URI and the
// reader asks a ResourceProvider for the bytes. Natively that is a folder (the asset's own, and nothing
// outside it); in WebAssembly it is a map of names to bytes the caller handed over.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lodkit/status.h"

namespace lodkit {

// Side files larger than this are refused: a URI that names a device or a huge file must not exhaust
// memory. 1 GiB is above any buffer a glTF 2.0 asset can address usefully and below WASM's 2–4 GB.
constexpr size_t kMaxResourceBytes = size_t(1) << 30;

class ResourceProvider {
 public:
  virtual ~ResourceProvider() = default;
  // Reads the side file called `name` (a URI already percent-decoded, relative to the asset) into *out.
  // Fails with a message naming the file when it is absent, unreadable or larger than maxBytes.
  virtual Status read(const std::string& name, size_t maxBytes, std::vector<uint8_t>* out) const = 0;
};

// The side-file name a glTF URI stands for: percent-decoded (RFC 3986), with '\' read as '/', since
// assets exported on Windows write "textures\SpiderTex.jpg". The result still needs
// uriConfinementProblem: "C:\x" or "\\server\x" become a drive letter or an absolute path there.
std::string sideFileName(const std::string& uri);

// Checks that a relative URI stays inside the asset's folder: no "..", no absolute path, no drive
// letter, no backslash, no scheme (file:, http:, ...). Returns "" when fine, else the reason.
std::string uriConfinementProblem(const std::string& name);

// Side files from one folder on disk; names are checked with uriConfinementProblem first, and their real
// paths (symlinks resolved) must lie inside the folder's, so nothing outside `folder` is ever read.
std::unique_ptr<ResourceProvider> makeFolderResources(const std::string& folder);

// Side files from memory (WASM, tests). The map is copied.
std::unique_ptr<ResourceProvider> makeMemoryResources(std::map<std::string, std::vector<uint8_t>> files);

// Reads a whole file (at most maxBytes) into *out, with a message naming the path on failure.
Status readWholeFile(const std::string& path, size_t maxBytes, std::vector<uint8_t>* out);

// Writes bytes to `path` atomically: into an unnamed file in its folder (O_TMPFILE; where the filesystem
// has none, a fresh "<path>.tmp-<pid>-<n>" created with O_EXCL | O_NOFOLLOW, so a planted symlink is never
// followed), fsynced, then renamed over `path`: a reader never sees a partial file, a failure leaves no
// file behind, and a killed run leaves none either (a named temporary only between link and rename).
// A replaced file keeps its mode.
Status writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace lodkit
