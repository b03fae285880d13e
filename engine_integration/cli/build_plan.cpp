#include "build_plan.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <system_error>

namespace lodkit_cli {

namespace fs = std::filesystem;

namespace {

const char* extensionOf(lodkit::OutputFormat format) {
  switch (format) {
    case lodkit::OutputFormat::Gltf:
      return ".gltf";
    case lodkit::OutputFormat::Obj:
      return ".obj";
    case lodkit::OutputFormat::Glb:
      break;
  }
  return ".glb";
}

bool isFolder(const std::string& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

uint64_t sizeOf(const fs::path& path) {
  std::error_code error;
  const uintmax_t size = fs::file_size(path, error);
  return error ? 0 : uint64_t(size);
}

// The output folder, or "" for the single-file form (-o FILE).
std::string outputFolderOf(const ChainSettings& settings) {
  if (!settings.outDir.empty()) return settings.outDir;
  if (settings.output.back() == '/' || isFolder(settings.output)) return settings.output;
  return "";
}

// Mesh files under `folder` (relative paths, sorted) and its subfolders (joined with it, sorted), the
// output folder left out so that outputs written inside an input folder are never read back as inputs.
std::string listFolder(const std::string& folder, const fs::path& outputFolder, std::vector<fs::path>* files,
                       std::vector<std::string>* folders) {
  std::error_code error;
  fs::path root = fs::path(folder).lexically_normal();
  if (root.filename().empty()) root = root.parent_path();  // "assets/" is "assets"
  folders->push_back(root.string());
  fs::recursive_directory_iterator it(folder, fs::directory_options::none, error), end;
  for (; !error && it != end; it.increment(error)) {
    const fs::path& path = it->path();
    std::error_code entryError;
    const bool directory = it->is_directory(entryError);
    // A link to a folder is not followed (no cycles, nothing outside the tree); a link to a file is read.
    if (directory && it->is_symlink(entryError)) continue;
    if (path.filename().string()[0] == '.' || (directory && fs::equivalent(path, outputFolder, entryError))) {
      if (directory) it.disable_recursion_pending();
      continue;
    }
    if (directory)
      folders->push_back(path.lexically_normal().string());
    else if (it->is_regular_file(entryError) && isMeshFileName(path.filename().string()))
      files->push_back(path.lexically_relative(folder));
  }
  if (error) return folder + ": cannot list the folder: " + error.message();
  if (files->empty()) return folder + ": no .glb, .gltf, .obj or .off files in the folder";
  std::sort(files->begin(), files->end());
  std::sort(folders->begin() + 1, folders->end());
  return "";
}

std::string escapeForMake(const std::string& path) {
  std::string escaped;
  for (char c : path) {
    if (c == ' ' || c == '#') escaped += '\\';
    if (c == '$') escaped += '$';
    escaped += c;
  }
  return escaped;
}

}  // namespace

bool isMeshFileName(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  std::string extension = name.substr(dot);
  for (char& c : extension) c = char(std::tolower(uint8_t(c)));
  return extension == ".glb" || extension == ".gltf" || extension == ".obj" || extension == ".off";
}

std::string planBuild(const ChainSettings& settings, BuildPlan* plan) {
  *plan = BuildPlan();
  const std::string outputFolder = outputFolderOf(settings);
  if (outputFolder.empty()) {
    if (settings.inputs.size() > 1 || isFolder(settings.inputs[0]))
      return "several inputs or a folder need an output folder: -o DIR/ or --out-dir DIR";
    lodkit::OutputFormat format;
    if (!lodkit::outputFormatFromPath(settings.output, &format))
      return settings.output + ": output must end in .glb, .gltf or .obj (or '/' for a folder)";
    if (settings.formatGiven && format != settings.format)
      return "--format " + std::string(extensionOf(settings.format) + 1) + " disagrees with -o " +
             settings.output;
    plan->items.push_back({settings.inputs[0], settings.output, sizeOf(settings.inputs[0])});
    return "";
  }
  std::error_code error;
  const fs::path canonicalOutput = fs::weakly_canonical(outputFolder, error);
  std::map<std::string, size_t> itemOfOutput;
  for (const std::string& input : settings.inputs) {
    std::vector<fs::path> relativePaths;
    const bool folder = isFolder(input);
    if (folder && fs::equivalent(input, outputFolder, error))
      return input + ": is also the output folder, whose outputs the next run would read as inputs";
    if (folder) {
      std::string problem = listFolder(input, canonicalOutput, &relativePaths, &plan->folders);
      if (!problem.empty()) return problem;
    } else {
      fs::path named = fs::path(input).lexically_normal();
      relativePaths.push_back(named.has_filename() ? named.filename() : named.parent_path().filename());
    }
    for (const fs::path& relative : relativePaths) {
      BuildItem item;
      item.input = folder ? (fs::path(input) / relative).lexically_normal().string() : input;
      item.output =
          (fs::path(outputFolder) / fs::path(relative).replace_extension(extensionOf(settings.format)))
              .lexically_normal()
              .string();
      item.inputBytes = sizeOf(item.input);
      auto found = itemOfOutput.find(item.output);
      if (found != itemOfOutput.end()) {
        const std::string& other = plan->items[found->second].input;
        if (fs::equivalent(other, item.input, error)) continue;  // the same file named twice
        return other + " and " + item.input + " would both be written to " + item.output;
      }
      itemOfOutput[item.output] = plan->items.size();
      plan->items.push_back(item);
    }
  }
  return "";
}

std::string relativePath(const std::string& path, const std::string& workingFolder) {
  const fs::path given(path);
  return (given.is_absolute() ? given.lexically_proximate(workingFolder) : given.lexically_normal()).string();
}

std::string depfileText(const std::vector<std::string>& targets,
                        const std::vector<std::string>& prerequisites, const std::string& workingFolder) {
  std::string text;
  for (const std::string& target : targets)
    text += (text.empty() ? "" : " ") + escapeForMake(relativePath(target, workingFolder));
  text += ":";
  for (const std::string& prerequisite : prerequisites)
    text += " \\\n  " + escapeForMake(relativePath(prerequisite, workingFolder));
  return text + "\n";
}

}  // namespace lodkit_cli
