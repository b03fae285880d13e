// Planning a build: which outputs a folder input gives (mirrored, sorted, hidden files and the output
// folder skipped), the single-file form, usage errors, and the depfile's text.
#include "build_plan.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using lodkit_cli::BuildPlan;
using lodkit_cli::ChainSettings;

namespace {

// A fresh folder under the system's temporary one, removed with the value.
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    char name[] = "/tmp/lodkit-plan-XXXXXX";
    path = ::mkdtemp(name);
  }
  ~TemporaryFolder() {
    std::error_code error;
    fs::remove_all(path, error);
  }
  std::string touch(const std::string& relative) const {
    fs::create_directories((path / relative).parent_path());
    std::ofstream(path / relative) << "x";
    return (path / relative).string();
  }
};

ChainSettings settingsFor(std::vector<std::string> inputs, std::string output) {
  ChainSettings settings;
  settings.inputs = std::move(inputs);
  settings.output = std::move(output);
  return settings;
}

}  // namespace

TEST_CASE("a folder gives its mesh files, sorted by path, mirrored below the output folder") {
  TemporaryFolder tree;
  //   assets/ b.OBJ  a.glb  notes.txt  .hidden/x.off  sub/z.gltf  sub/deep/y.off  sub/loop → assets
  //           lods/old.glb (the output)
  for (const char* file : {"assets/b.OBJ", "assets/a.glb", "assets/notes.txt", "assets/.hidden/x.off",
                           "assets/sub/z.gltf", "assets/sub/deep/y.off", "assets/lods/old.glb"})
    tree.touch(file);
  const std::string assets = (tree.path / "assets").string();
  fs::create_directory_symlink(assets, assets + "/sub/loop");  // a cycle, never followed
  BuildPlan plan;
  REQUIRE(lodkit_cli::planBuild(settingsFor({assets + "/"}, assets + "/lods/"), &plan) == "");
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& item : plan.items)
    pairs.push_back({fs::path(item.input).lexically_relative(assets).string(),
                     fs::path(item.output).lexically_relative(assets).string()});
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"a.glb", "lods/a.glb"},
      {"b.OBJ", "lods/b.glb"},
      {"sub/deep/y.off", "lods/sub/deep/y.glb"},
      {"sub/z.gltf", "lods/sub/z.glb"}};
  CHECK(pairs == expected);
  CHECK(plan.items[0].inputBytes == 1);
  CHECK(plan.folders == std::vector<std::string>{assets, assets + "/sub", assets + "/sub/deep"});
}

TEST_CASE("--format and a file named directly: its own name in the output folder") {
  TemporaryFolder tree;
  const std::string cow = tree.touch("meshes/cow.off");
  ChainSettings settings = settingsFor({cow}, "");
  settings.outDir = (tree.path / "out").string();
  settings.formatGiven = true;
  settings.format = lodkit::OutputFormat::Gltf;
  BuildPlan plan;
  REQUIRE(lodkit_cli::planBuild(settings, &plan) == "");
  REQUIRE(plan.items.size() == 1);
  CHECK(plan.items[0].input == cow);
  CHECK(plan.items[0].output == (tree.path / "out" / "cow.gltf").string());
}

TEST_CASE("the single-file form and its usage errors") {
  TemporaryFolder tree;
  const std::string cow = tree.touch("cow.off"), horse = tree.touch("horse.off");
  BuildPlan plan;
  REQUIRE(lodkit_cli::planBuild(settingsFor({cow}, "out.obj"), &plan) == "");
  CHECK(plan.items[0].output == "out.obj");
  CHECK(lodkit_cli::planBuild(settingsFor({cow}, "out.fbx"), &plan) ==
        "out.fbx: output must end in .glb, .gltf or .obj (or '/' for a folder)");
  CHECK(lodkit_cli::planBuild(settingsFor({cow, horse}, "out.glb"), &plan) ==
        "several inputs or a folder need an output folder: -o DIR/ or --out-dir DIR");
  CHECK(lodkit_cli::planBuild(settingsFor({tree.path.string()}, "out.glb"), &plan) ==
        "several inputs or a folder need an output folder: -o DIR/ or --out-dir DIR");
  ChainSettings disagreeing = settingsFor({cow}, "out.glb");
  disagreeing.formatGiven = true;
  disagreeing.format = lodkit::OutputFormat::Obj;
  CHECK(lodkit_cli::planBuild(disagreeing, &plan) == "--format obj disagrees with -o out.glb");
}

TEST_CASE("two inputs onto one output are refused; one file named twice is built once") {
  TemporaryFolder tree;
  const std::string off = tree.touch("a/cow.off"), obj = tree.touch("b/cow.obj");
  const std::string out = (tree.path / "out").string() + "/";
  BuildPlan plan;
  CHECK(lodkit_cli::planBuild(settingsFor({off, obj}, out), &plan) ==
        off + " and " + obj + " would both be written to " + (tree.path / "out" / "cow.glb").string());
  REQUIRE(lodkit_cli::planBuild(settingsFor({off, (tree.path / "a").string()}, out), &plan) == "");
  CHECK(plan.items.size() == 1);
}

TEST_CASE("an input folder that is also the output folder is refused") {
  TemporaryFolder tree;
  tree.touch("assets/cow.off");
  const std::string assets = (tree.path / "assets").string();
  BuildPlan plan;
  CHECK(lodkit_cli::planBuild(settingsFor({assets}, assets + "/./"), &plan) ==
        assets + ": is also the output folder, whose outputs the next run would read as inputs");
}

TEST_CASE("a folder without mesh files is an error naming it") {
  TemporaryFolder tree;
  tree.touch("empty/readme.txt");
  const std::string empty = (tree.path / "empty").string();
  BuildPlan plan;
  CHECK(lodkit_cli::planBuild(settingsFor({empty}, "out/"), &plan) ==
        empty + ": no .glb, .gltf, .obj or .off files in the folder");
}

TEST_CASE("depfile: targets, then one prerequisite a line; relative paths; make's escapes") {
  const std::string text = lodkit_cli::depfileText(
      {"/work/tree/out/a b.glb", "out/c.glb"},
      {"/work/tree/assets/a b.gltf", "/work/tree/assets/#1.bin", "./assets/$x.off", "/work/other/shared.bin"},
      "/work/tree");
  CHECK(text ==
        "out/a\\ b.glb out/c.glb: \\\n"
        "  assets/a\\ b.gltf \\\n"
        "  assets/\\#1.bin \\\n"
        "  assets/$$x.off \\\n"
        "  ../other/shared.bin\n");
}
