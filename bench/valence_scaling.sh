#!/usr/bin/env bash
# Work per input triangle of the core on fans of growing size (one vertex of valence N: a TRIANGLE_FAN,
# an N-gon triangulated from one corner), against a closed grid-like mesh's, counted by callgrind
# (deterministic). Near-linear time whatever the valence means a flat column.
#
#   bash bench/valence_scaling.sh [--ratio R] [SIZES...]     (default 0.1; 5000 20000 100000)
# Needs build/native/bench/core_work.
set -euo pipefail
cd "$(dirname "$0")/.."
ratio=0.1 sizes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ratio) ratio="$2"; shift 2 ;;
    *) sizes+=("$1"); shift ;;
  esac
done
[ ${#sizes[@]} -eq 0 ] && sizes=(5000 20000 100000)
tool=build/native/bench/core_work
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "core instructions per input triangle (callgrind), fans to ratio $ratio"
echo
echo "| fan faces (centre valence) | LODkit instr / input tri | meshopt_simplify 0.18 instr / input tri |"
echo "|---|---|---|"
for n in "${sizes[@]}"; do
  row="| $n |"
  for fn in runLodkit runMeshopt; do
    flag=""; [ "$fn" = runMeshopt ] && flag="--meshopt"
    valgrind --tool=callgrind --callgrind-out-file="$out/$fn.cg" --toggle-collect="*$fn*" "$tool" --fan "$n" \
      --ratio "$ratio" $flag >/dev/null 2>&1
    total=$(callgrind_annotate "$out/$fn.cg" 2>/dev/null | awk '/PROGRAM TOTALS/ && !done {gsub(",", "", $1); print $1; done = 1}')
    row="$row $(awk -v t="$total" -v n="$n" 'BEGIN { printf "%.0f", t / n }') |"
  done
  echo "$row"
done
