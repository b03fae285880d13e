// Where the shared real meshes live, and how a test skips when they are absent (a fresh clone has none).
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace lodkit::test {

// Path of a file under ../shared/data, or "" (after a message) when it is not there.
inline std::string sharedData(const std::string& relative) {
  std::filesystem::path path = std::filesystem::path(LODKIT_SHARED_DATA) / relative;
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path.string() << " is absent");
    return {};
  }
  return path.string();
}

}  // namespace lodkit::test
