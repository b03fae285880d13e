#!/usr/bin/env bash
# The whole test suite, from a fresh clone on a fresh Debian 12 machine: installs, builds, then runs the
# C++ suites (CTest) and the JavaScript suites (node's test runner: wasm package, browser demo).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh

echo "== C++ tests (ctest)"
ctest --test-dir build/native --output-on-failure -j "$(nproc)"

js_tests=()
for dir in tests wasm/test web_demo/test; do
  [ -d "$dir" ] && while IFS= read -r f; do js_tests+=("$f"); done < <(find "$dir" -name '*.test.mjs' | sort)
done
if [ ${#js_tests[@]} -gt 0 ]; then
  echo "== JavaScript tests (node --test)"
  node --test --test-concurrency=1 "${js_tests[@]}"
fi
