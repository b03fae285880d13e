#!/usr/bin/env bash
# Installs everything LODkit's build and tests need on a fresh Debian 12 machine: Debian packages, then
# the pinned npm packages of package-lock.json. Safe to run again; skips apt when all packages are present.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
          libmeshoptimizer-dev libxxhash-dev doctest-dev emscripten chromium)
# Node.js 20 and npm come with the machine image; Debian's own are only a fallback when node is missing
# (installing Debian's npm next to the image's node would conflict).
command -v node >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
fi
