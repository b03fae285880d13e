// `lodkit simplify` and `lodkit lods` as a build step: plan the outputs (build_plan.h), then per file,
// on up to --jobs workers, check its record (build_record.h) → read → build the chain → write the
// output atomically → write its record; then one report for the call (text, or one JSON document with
// every file's outcome — built, upToDate or failed with its message) and the depfile.
#pragma once

#include <string>

#include "arguments.h"

namespace lodkit_cli {

// Runs a simplify or lods command line; returns the exit code (the first failed file's, in input order).
int runChainCommand(const Arguments& arguments, bool lodsCommand);

// A simplify or lods call that failed before any file was planned: the message on stderr and, with
// --json, a report with no files on stdout. Returns `code`.
int failChainCommand(const Arguments& arguments, bool lodsCommand, int code, const std::string& message);

}  // namespace lodkit_cli
