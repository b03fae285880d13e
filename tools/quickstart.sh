#!/usr/bin/env bash
# Quick start, step 1: installs what LODkit needs (Debian 12), builds it natively and for WebAssembly, and
# runs the main job — an LOD chain — on the embedded default asset (a generated torus knot with normals
# and vertex colours), writing out/default_lods.glb with its MSFT_lod chain.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh
mkdir -p out
node tools/default_asset.mjs out/default.obj
build/native/lodkit lods out/default.obj -o out/default_lods.glb --force
echo "quickstart: wrote out/default_lods.glb — open web_demo (see README) to compare it with meshoptimizer"
