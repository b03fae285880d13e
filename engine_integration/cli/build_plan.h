// Which outputs a simplify or lods call builds from which inputs, and the depfile that tells a build
// system what they were made from. Pure path arithmetic and folder listing: nothing is read or written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arguments.h"

namespace lodkit_cli {

struct BuildItem {
  std::string input;        // as given, or the folder as given joined with the path found inside it
  std::string output;       // -o FILE, or the output folder joined with the input's mirrored relative path
  uint64_t inputBytes = 0;  // the input file's size (scheduling and progress weights), 0 if unknown
};

struct BuildPlan {
  std::vector<BuildItem> items;      // inputs in the order given, each folder's files sorted
  std::vector<std::string> folders;  // every folder listed (a depfile prerequisite: new files appear)
};

// Input extensions a folder contributes (case-insensitive); a file named explicitly may be anything the
// readers recognise.
bool isMeshFileName(const std::string& name);

// Expands the inputs: a folder means every .glb/.gltf/.obj/.off in it, recursively, sorted by relative
// path (component by component, each in byte order; entries whose name starts with '.', links to folders
// and the output folder itself are skipped). With an output folder each output mirrors its input's path
// relative to the folder it was found in (a file given by name: its own name), the extension replaced by the
// format's. One input and -o FILE is the single-file form. Returns "" or the problem: several inputs or a
// folder without an output folder, a folder that cannot be listed, holds no mesh files or is the output
// folder, two inputs mapped to one output.
std::string planBuild(const ChainSettings& settings, BuildPlan* plan);

// Make rule in the compilers' -MD syntax: "targets: prerequisites", one per line after the first
// continued with " \", spaces and '#' escaped with '\', '$' written "$$". Every path is made relative
// to `workingFolder` (an absolute path, normally the current directory) when it is absolute, so the
// file names nothing outside the build's own tree by absolute path.
std::string depfileText(const std::vector<std::string>& targets,
                        const std::vector<std::string>& prerequisites, const std::string& workingFolder);

// A path as the depfile and a hermetic report should name it: lexically normal, relative to
// `workingFolder` when absolute.
std::string relativePath(const std::string& path, const std::string& workingFolder);

}  // namespace lodkit_cli
