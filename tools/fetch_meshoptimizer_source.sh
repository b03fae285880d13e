#!/usr/bin/env bash
# fetch_meshoptimizer_source.sh DEST — puts Debian's meshoptimizer source (the package behind the native
# libmeshoptimizer-dev) into DEST: the pipeline compiles it as a private copy, natively and for WASM
# (Debian ships meshoptimizer as a native library only), and the drop-in test builds its gltfpack.
#
# Uses apt with its own source list, package lists and cache under a temporary folder, so the
# machine's apt configuration and state are left as they are. Needs Debian's deb-src index to be
# reachable; exits non-zero (and DEST untouched) otherwise.
set -euo pipefail
dest=$1
version=$(dpkg-query -W -f='${Version}' libmeshoptimizer-dev 2>/dev/null || true)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/cache" "$work/download"
suite=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian $suite main" >"$work/sources.list"
apt_options=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
             -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o APT::Sandbox::User=root -qq)
apt-get "${apt_options[@]}" update >/dev/null
package=meshoptimizer
[ -n "$version" ] && package="meshoptimizer=$version"
(cd "$work/download" && apt-get "${apt_options[@]}" source --download-only "$package" >/dev/null)
tarball=$(ls "$work"/download/meshoptimizer_*.orig.tar.* | head -n 1)
mkdir -p "$work/extract"
tar -xf "$tarball" -C "$work/extract"
source_dir=$(find "$work/extract" -mindepth 1 -maxdepth 1 -type d | head -n 1)
[ -f "$source_dir/src/meshoptimizer.h" ] || { echo "fetch_meshoptimizer_source: no src/meshoptimizer.h in $tarball" >&2; exit 1; }
mkdir -p "$(dirname "$dest")"
rm -rf "$dest.partial"
cp -r "$source_dir" "$dest.partial"
mv "$dest.partial" "$dest"
echo "fetch_meshoptimizer_source: $(basename "$tarball") in $dest"
