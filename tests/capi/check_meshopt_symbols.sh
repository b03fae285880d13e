#!/usr/bin/env bash
# liblodkit_meshopt.so exports meshoptimizer's simplifier functions (all of them, by meshoptimizer's
# names) and lodkit_simplify_last_error, nothing else — no C++ symbol of the core — and needs no
# exception runtime.   usage: check_meshopt_symbols.sh <path to liblodkit_meshopt.so>
set -euo pipefail
library=$1
exported=$(nm -D --defined-only "$library" | awk '$2 != "A" {print $3}' | sed 's/@.*//' | sort)
expected=$(printf '%s\n' lodkit_simplify_last_error meshopt_simplify meshopt_simplifyPoints meshopt_simplifyPrune \
                         meshopt_simplifyScale meshopt_simplifySloppy meshopt_simplifyWithAttributes \
                         meshopt_simplifyWithUpdate | sort)
if [ "$exported" != "$expected" ]; then
  echo "FAIL: $library exports:"; echo "$exported" | head -20; echo "expected:"; echo "$expected"; exit 1
fi
for symbol in __cxa_throw __cxa_begin_catch __gxx_personality_v0; do
  if nm -D --undefined-only "$library" | grep -qw "$symbol"; then echo "FAIL: needs $symbol"; exit 1; fi
done
echo "ok: $(echo "$exported" | wc -l) symbols, meshoptimizer's simplifier API and lodkit_simplify_last_error"
