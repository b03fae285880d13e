// `lodkit measure` and `lodkit info`: read one or two assets, report on them, write nothing.
#pragma once

#include <string>

#include "arguments.h"

namespace lodkit_cli {

// measure ORIGINAL SIMPLIFIED: geometric and attribute deviation (lodkit/measure.h).
int runMeasure(const Arguments& arguments);
// info IN: meshes, primitives, attributes, triangles, wedges per vertex.
int runInfo(const Arguments& arguments);

// A failed command: "lodkit: <message>" on stderr and, with --json, {"error", "exitCode"} on stdout.
// Returns `code`.
int fail(const Arguments& arguments, int code, const std::string& message);

}  // namespace lodkit_cli
