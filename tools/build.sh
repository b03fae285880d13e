#!/usr/bin/env bash
# Builds LODkit natively (build/native) and, when Emscripten is installed, for WebAssembly (build/wasm).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native -j "$jobs"

if command -v emcmake >/dev/null && [ -f wasm/CMakeLists.txt ]; then
  # Debian's emcc needs NODE_PATH to find acorn.
  export NODE_PATH=/usr/share/nodejs
  emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release -DLODKIT_BUILD_TESTS=OFF -DLODKIT_BUILD_BENCH=OFF >/dev/null
  cmake --build build/wasm -j "$jobs"
fi
