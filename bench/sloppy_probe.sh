#!/usr/bin/env bash
# bench/sloppy_probe.sh [MESH.off...] — meshopt_simplifySloppy of lodkit_meshopt against Debian's
# meshoptimizer 0.18, same call (target_error 0.1, gltfpack's `-sa` value), to 10 % and 2 % of the faces:
# triangles, rms distance to the input (`lodkit measure --samples 100000`, relative to the bounding
# box diagonal) and the median time of 5 calls, with lodkit / meshoptimizer ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/native
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(tests/data/meshes/{bunny00,armadillo,fandisk,cow}.off)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rms() { "$build/lodkit" measure "$1" "$2" --samples 100000 --json | sed -n 's/.*"relativeRmsDistance": \([^,]*\),.*/\1/p'; }
printf '%-10s %5s | %9s %10s %9s | %9s %10s %9s | %9s %9s\n' mesh ratio "tris" "rms" "s" "tris" "rms" "s" "rms ×" "time ×"
printf '%-10s %5s | %-31s | %-31s |\n' "" "" "meshoptimizer 0.18" "lodkit_meshopt"
for mesh in "${meshes[@]}"; do
  name=$(basename "$mesh" .off)
  for ratio in 0.1 0.02; do
    read -r stock_tris _ stock_s < <("$build/bench/sloppy_probe_stock" "$mesh" "$ratio" 0.1 "$work/stock.obj")
    read -r ours_tris _ ours_s < <("$build/bench/sloppy_probe_lodkit" "$mesh" "$ratio" 0.1 "$work/ours.obj")
    stock_rms=$(rms "$mesh" "$work/stock.obj")
    ours_rms=$(rms "$mesh" "$work/ours.obj")
    awk -v n="$name" -v r="$ratio" -v st="$stock_tris" -v sr="$stock_rms" -v ss="$stock_s" \
        -v ot="$ours_tris" -v orr="$ours_rms" -v os="$ours_s" \
        'BEGIN { printf "%-10s %5s | %9d %10.3e %9.4f | %9d %10.3e %9.4f | %9.2f %9.2f\n", n, r, st, sr, ss, ot, orr, os, orr / sr, os / ss }'
  done
done
