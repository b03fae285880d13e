// wasm/src/host.h — the two things the C layer asks of whoever hosts it: the JS side under WASM
// (host_emscripten.cpp), the reference helper natively (wasm/test/native/host_native.cpp).
#pragma once

namespace lodkit::wasm {

// Tells the host that fraction (0..1) of the current call is done. Returns false when the host wants
// the call to stop (the core then returns StatusCode::Cancelled with the mesh left valid).
bool hostReportProgress(double fraction);

}  // namespace lodkit::wasm
