#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (clang 14 with ASan + UBSan, every library instrumented for
# coverage) for a given time each, from their committed corpora; prints each run's summary. New inputs
# that add coverage are merged back into tests/fuzz/corpus/<target> with --merge (commit them).
#
#   bash tools/fuzz.sh [--seconds N] [--jobs J] [--merge] [target ...]
#
# Default: every target, 60 s each, one job. Crashes and slow inputs (over 10 s) are written to
# build/fuzz/findings/<target>/ and the script exits non-zero. Needs clang-14 (apt-get install clang-14).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60 jobs=1 merge=0 targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --merge) merge=1; shift ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 1 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_simplify fuzz_read_asset fuzz_meshopt_filters fuzz_capi fuzz_meshopt)
command -v clang++-14 >/dev/null || { echo "fuzz.sh: needs clang-14 (apt-get install clang-14)" >&2; exit 1; }

cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
  -DLODKIT_SANITIZE=address,undefined -DLODKIT_LIBFUZZER=ON -DLODKIT_BUILD_BENCH=OFF >/dev/null
cmake --build build/fuzz -j "$(nproc)" --target "${targets[@]}"

status=0
for target in "${targets[@]}"; do
  work=build/fuzz/corpus/$target findings=build/fuzz/findings/$target
  mkdir -p "$work" "$findings"
  cp -n tests/fuzz/corpus/"$target"/* "$work"/ 2>/dev/null || true
  echo "== $target: $seconds s, $jobs job(s)"
  if ! build/fuzz/tests/fuzz/"$target" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -jobs="$jobs" -workers="$jobs" -artifact_prefix="$findings/" -print_final_stats=1 \
      >"build/fuzz/$target.log" 2>&1; then
    status=1
    echo "$target: FOUND A PROBLEM (build/fuzz/$target.log, $findings)"
  fi
  grep -hE "^stat::number_of_executed_units|^stat::peak_rss_mb|Done [0-9]+ runs" build/fuzz/$target.log fuzz-*.log 2>/dev/null | tail -3 || true
  if [ "$merge" = 1 ]; then
    build/fuzz/tests/fuzz/"$target" -merge=1 tests/fuzz/corpus/"$target" "$work" >/dev/null 2>&1
    echo "$target: corpus now $(ls tests/fuzz/corpus/"$target" | wc -l) inputs"
  fi
done
rm -f fuzz-*.log
exit $status
