// lodkit — the native build-step command: simplify, lods, measure, info (issues 3, 4 and 18).
//
// Exit codes: 0 success, 1 bad command line, 2 unreadable or invalid input, 3 simplification or
// measurement failed, 4 an output could not be written (or exists without a lodkit record and --force
// was not given). Errors are one line on stderr: "lodkit: <file>: <JSON pointer or line>: <what>";
// with --json they are in the report on stdout as well.
//
// The stages live beside this file: arguments (command line → settings), build_plan (inputs → outputs,
// depfile), build_record (incremental records), build_step (the simplify/lods build), progress_display
// (the TTY line), inspect_commands (measure, info).
#include <cstdio>
#include <cstring>
#include <string>

#include "arguments.h"
#include "build_step.h"
#include "inspect_commands.h"
#include "lodkit/option_table.h"

namespace {

using namespace lodkit_cli;

const char* const kMainHelp =
    "usage: lodkit <command> [options]\n"
    "  simplify IN... -o OUT   simplify every mesh (glTF/GLB, OBJ, OFF in; .glb, .gltf, .obj out)\n"
    "  lods IN... -o OUT       write a chain of levels of detail (files and folders in, incremental)\n"
    "  measure A B             geometric and attribute deviation of B from A\n"
    "  info IN                 meshes, primitives, attributes, triangles, wedges per vertex\n"
    "Run 'lodkit <command> --help' for a command's options.\n";

// After a chain command's own lines and the option table's (lodkit::optionsHelp): the options that say
// how files are read and built.
const char* const kBuildHelp =
    "  --max-decoded-mb N          what a glTF's accessors may decode to, in MiB (default 64 × the file's\n"
    "                              size, at least 64, at most 4096)\n"
    "Build step:\n"
    "  IN may be several files and folders; a folder means every .glb/.gltf/.obj/.off in it, recursively\n"
    "  (sorted; names starting with '.', links to folders and the output folder skipped). With several\n"
    "  inputs or a folder, -o DIR/ or --out-dir DIR: each output mirrors its input's path below the\n"
    "  folder it was found in (a file named directly: its own name), with the extension of\n"
    "  --format glb|gltf|obj (default glb).\n"
    "  --jobs N                    N files at once (default 0: every core), each on up to twice its share\n"
    "                              of N threads; the outputs are the same for any N\n"
    "  --threads N                 threads per file instead (default: --jobs shared among the files)\n"
    "  Incremental: an output whose record (OUT.lodkit: hashes of the input, its side files, the options,\n"
    "  lodkit itself and the output) still matches is skipped as up to date; an output that exists\n"
    "  without a record is not lodkit's and is refused.\n"
    "  --force                     rebuild every output, overwriting what exists (even the input: it is\n"
    "                              read first)\n"
    "  --depfile FILE              write a Makefile rule (the compilers' -MD syntax): the outputs depend on\n"
    "                              every file read (inputs, buffers, images) and every folder listed;\n"
    "                              absolute paths are written relative to the current folder\n"
    "  --json                      print one JSON document on stdout: every file's outcome (built,\n"
    "                              upToDate, failed with its error) and report, also when the call fails\n"
    "A terminal (stderr a TTY) shows one progress line: files, meshes, levels, phase, time left.\n"
    "Exit codes: 0 success, 1 bad command line, 2 unreadable or invalid input, 3 simplification failed,\n"
    "4 an output could not be written or exists without a record; several files: the first failure's.\n";

const char* const kSimplifyHelp =
    "usage: lodkit simplify IN... -o OUT [--ratio R | --faces N] [--error E] [options]\n"
    "  --ratio R                   keep this fraction of the faces (default 0.5)\n"
    "  --faces N                   keep about N faces in all (shared across meshes by their sizes)\n"
    "  --error E                   stop before a collapse costs more than E (relative to the extent)\n";

const char* const kLodsHelp =
    "usage: lodkit lods IN... -o OUT [--levels 1,0.5,0.25] [--errors E1,E2,...] [--layout L] [options]\n";

const char* const kLodsReportHelp =
    "The table sums triangles, vertices and time over meshes; its errors are the worst mesh's, measured\n"
    "against the original (max: Hausdorff distance in the mesh's own units; rel. rms: rms divided by that\n"
    "mesh's bounding-box diagonal); ACMR (vertex cache of 16) is triangle-weighted. --json has per mesh.\n";

const char* const kMeasureHelp =
    "usage: lodkit measure ORIGINAL SIMPLIFIED [--samples N] [--threads N] [--json]\n"
    "  Samples N points (default 1000000) on each mesh, projects them on the other and reports rms and\n"
    "  max distance, Hausdorff distance and per-attribute deviation (paper, section 7).\n";

const char* const kInfoHelp = "usage: lodkit info IN [--json]\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    std::fputs(kMainHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? kUsage : kOk;
  }
  std::string command = argv[1];
  Arguments arguments;
  parseArguments(argc, argv, &arguments);
  const bool knownCommand =
      command == "simplify" || command == "lods" || command == "measure" || command == "info";
  const bool chainCommand = command == "simplify" || command == "lods";
  std::string problem = knownCommand ? unknownOption(command, arguments) : "";
  if (problem.empty() && !arguments.missingValue.empty()) problem = arguments.missingValue + " needs a value";
  if (!problem.empty()) {
    return chainCommand ? failChainCommand(arguments, command == "lods", kUsage, problem)
                        : fail(arguments, kUsage, problem);
  }
  bool help = arguments.has("--help");
  if (command == "simplify") {
    if (help) {
      std::printf("%s%s%s", kSimplifyHelp, lodkit::optionsHelp(lodkit::kCliSimplify).c_str(), kBuildHelp);
      return kOk;
    }
    return runChainCommand(arguments, false);
  }
  if (command == "lods") {
    if (help) {
      std::printf("%s%s%s%s", kLodsHelp, lodkit::optionsHelp(lodkit::kCliLods).c_str(), kLodsReportHelp,
                  kBuildHelp);
      return kOk;
    }
    return runChainCommand(arguments, true);
  }
  if (command == "measure") {
    if (help) return std::printf("%s", kMeasureHelp), kOk;
    return runMeasure(arguments);
  }
  if (command == "info") {
    if (help) return std::printf("%s", kInfoHelp), kOk;
    return runInfo(arguments);
  }
  return fail(arguments, kUsage, "unknown command '" + command + "'\n" + kMainHelp);
}
