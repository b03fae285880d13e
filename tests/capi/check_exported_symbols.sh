#!/usr/bin/env bash
# liblodkit.so exports the C ABI and nothing else (no C++ symbol of the core, the pipeline, its private
# meshoptimizer or libstdc++ templates), imports no meshopt_*, and needs no exception machinery: nothing
# in it throws or catches.
#   usage: check_exported_symbols.sh <path to liblodkit.so>
set -euo pipefail
library=$1
exported=$(nm -D --defined-only "$library" | awk '$2 != "A" {print $3}')
if [ -z "$exported" ]; then
  echo "FAIL: $library exports nothing"; exit 1
fi
foreign=$(echo "$exported" | sed 's/@.*//' | grep -v '^lodkit_' || true)
if [ -n "$foreign" ]; then
  echo "FAIL: $library exports symbols outside the C ABI:"; echo "$foreign" | head -20; exit 1
fi
# One meshoptimizer per process (issue 18, item 2): the library's own copy is private — nothing of it
# exported, and no meshopt_* left for a host's meshoptimizer to satisfy.
if echo "$exported" | grep -q meshopt; then
  echo "FAIL: $library exports meshoptimizer symbols:"; echo "$exported" | grep meshopt | head; exit 1
fi
if nm -D --undefined-only "$library" | grep -q meshopt_; then
  echo "FAIL: $library imports meshopt_* (a host's meshoptimizer would interpose):"
  nm -D --undefined-only "$library" | grep meshopt_ | head; exit 1
fi
for symbol in __cxa_throw __cxa_begin_catch __gxx_personality_v0 __cxa_rethrow; do
  if nm -D --undefined-only "$library" | grep -qw "$symbol"; then
    echo "FAIL: $library needs $symbol (exceptions)"; exit 1
  fi
done
header_functions=$(grep -oE 'LODKIT_API [^(]*\(' "$(dirname "$0")/../../engine_integration/include/lodkit.h" |
                   grep -oE 'lodkit_[A-Za-z_]+\($' | tr -d '(' | sort)
missing=$(comm -23 <(echo "$header_functions") <(echo "$exported" | sed 's/@.*//' | sort))
if [ -n "$missing" ]; then
  echo "FAIL: declared in lodkit.h but not exported:"; echo "$missing"; exit 1
fi
echo "ok: $(echo "$exported" | wc -l) symbols, all lodkit_*, every lodkit.h function exported, no exception runtime"
