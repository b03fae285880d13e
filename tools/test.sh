#!/usr/bin/env bash
# The whole test suite, from a fresh clone on a fresh Debian 12 machine: installs, builds, then runs the
# C++ suites (CTest, Release and again under ASan + UBSan) and the JavaScript suites (node's test runner:
# wasm package, browser demo).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh

echo "== C++ tests (ctest)"
ctest --test-dir build/native --output-on-failure -j "$(nproc)"

# The same C++ suites under AddressSanitizer and UndefinedBehaviorSanitizer (-O1 with line tables: it
# compiles in half the time of -O2 -g, runs the suites as fast, and still names file and line in every
# report): any report fails its test (UBSan stops at its first finding). LODKIT_SKIP_SANITIZE=1 skips this.
if [ "${LODKIT_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== C++ tests under address,undefined sanitizers (ctest, build/sanitize)"
  cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLODKIT_SANITIZE=address,undefined \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DLODKIT_BUILD_BENCH=OFF >/dev/null
  cmake --build build/sanitize -j "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$(nproc)"
fi

js_tests=()
for dir in tests wasm/test web_demo/test; do
  [ -d "$dir" ] && while IFS= read -r f; do js_tests+=("$f"); done < <(find "$dir" -name '*.test.mjs' | sort)
done
if [ ${#js_tests[@]} -gt 0 ]; then
  echo "== JavaScript tests (node --test)"
  node --test --test-concurrency=1 "${js_tests[@]}"
fi
