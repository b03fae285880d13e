// The JS side of the host interface: wasm/js/module.mjs sets Module.lodkitProgress to a function taking
// the fraction done and returning false to cancel (the worker reads its cancel flag there).
#include <emscripten.h>

#include "host.h"

// clang-format off
EM_JS(int, lodkitJsReportProgress, (double fraction), {
  const report = Module["lodkitProgress"];
  return report ? (report(fraction) === false ? 0 : 1) : 1;
});
// clang-format on

namespace lodkit::wasm {

bool hostReportProgress(double fraction) { return lodkitJsReportProgress(fraction) != 0; }

}  // namespace lodkit::wasm
