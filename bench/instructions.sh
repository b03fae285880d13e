#!/usr/bin/env bash
# Instructions per input triangle of the core (buildWedgeMesh + simplify + toIndexedMesh) and of Debian's
# meshopt_simplify 0.18 on the same input, counted by callgrind (deterministic: the figures that decide).
#
#   bash bench/instructions.sh [--ratio R] [--grid N] [--memory-based] [--quick]
#
# Cases: bunny00 (geometry), bunny00 + smooth normals, armadillo, the colour grid of N × N vertices
# (default 301), each at ratio R (default 0.1); the meshes are the test copies in tests/data/meshes.
# --quick runs bunny00 only. Needs build/native/bench/core_work.
set -euo pipefail
cd "$(dirname "$0")/.."
ratio=0.1 grid=301 mode="" quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --ratio) ratio="$2"; shift 2 ;;
    --grid) grid="$2"; shift 2 ;;
    --memory-based) mode="--memory-based"; shift ;;
    --quick) quick=1; shift ;;
    *) echo "instructions.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
tool=build/native/bench/core_work
shared=tests/data/meshes
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# count NAME FUNCTION ARGS...: prints the instructions callgrind counted inside FUNCTION.
count() {
  local name="$1" fn="$2"; shift 2
  valgrind --tool=callgrind --callgrind-out-file="$out/$name.cg" --toggle-collect="$fn" "$tool" "$@" \
    >"$out/$name.txt" 2>"$out/$name.err"
  callgrind_annotate "$out/$name.cg" 2>/dev/null | awk '/PROGRAM TOTALS/ && !done {gsub(",", "", $1); print $1; done = 1}'
}

row() {
  local label="$1"; shift
  local ours theirs faces input evaluations collapses
  ours=$(count ours "*runLodkit*" --ratio "$ratio" $mode "$@")
  input=$(awk '/^input_faces/ {print $2}' "$out/ours.txt")
  faces=$(awk '/^faces/ {print $2}' "$out/ours.txt")
  collapses=$(awk '/^collapses/ {print $2}' "$out/ours.txt")
  evaluations=$(awk '/^evaluations/ {print $2}' "$out/ours.txt")
  theirs=$(count theirs "*runMeshopt*" --ratio "$ratio" --meshopt "$@")
  awk -v l="$label" -v o="$ours" -v t="$theirs" -v i="$input" -v f="$faces" -v c="$collapses" -v e="$evaluations" \
    'BEGIN { printf "| %s | %d → %d | %.0f | %.0f | %.1f | %.2f |\n", l, i, f, o / i, t / i, o / t, e / (c > 0 ? c : 1) }'
}

echo "core instructions per input triangle (callgrind), ratio $ratio${mode:+, $mode}"
echo
echo "| input | faces in → out | LODkit instr / input tri | meshopt_simplify 0.18 instr / input tri | ratio | evaluations / collapse |"
echo "|---|---|---|---|---|---|"
if [ -f "$shared/bunny00.off" ]; then
  row "bunny00" "$shared/bunny00.off"
  if [ "$quick" = 0 ]; then
    row "bunny00 + normals" --normals "$shared/bunny00.off"
    row "armadillo" "$shared/armadillo.off"
  fi
fi
[ "$quick" = 0 ] && row "colour grid ${grid}x${grid}" --grid "$grid"
exit 0
