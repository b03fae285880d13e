// The native host of the C layer: the reference helper never cancels and has nobody to tell about
// progress.
#include "host.h"

namespace lodkit::wasm {

bool hostReportProgress(double) { return true; }

}  // namespace lodkit::wasm
