#!/usr/bin/env bash
# Installs LODkit's package from a build tree into a fresh prefix, then builds and runs an external
# project against it three ways: CMake's find_package (shared and static targets) and pkg-config.
#   usage: run_consumer.sh <lodkit build dir> <consumer source dir> <work dir> <C compiler>
set -euo pipefail
build=$1 source=$2 work=$3 cc=$4
rm -rf "$work"
prefix=$work/prefix
cmake --install "$build" --component lodkit --prefix "$prefix" >/dev/null
for file in include/lodkit.h lib/liblodkit.a lib/cmake/lodkit/lodkitConfig.cmake lib/pkgconfig/lodkit.pc; do
  found=$(ls -d "$prefix"/$file "$prefix"/lib/*/"${file#lib/}" 2>/dev/null | head -1 || true)
  if [ -z "$found" ]; then echo "FAIL: the install has no $file"; exit 1; fi
done
ls "$prefix"/lib*/liblodkit.so* "$prefix"/lib/*/liblodkit.so* 2>/dev/null | head -1 | grep -q . ||
  { echo "FAIL: the install has no liblodkit.so"; exit 1; }

cmake -S "$source" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$cc" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer_shared"
"$work/build/consumer_static"
if ldd "$work/build/consumer_static" | grep -q liblodkit; then
  echo "FAIL: consumer_static loads liblodkit.so"; exit 1
fi

pcdir=$(dirname "$(ls "$prefix"/lib*/pkgconfig/lodkit.pc "$prefix"/lib/*/pkgconfig/lodkit.pc 2>/dev/null | head -1)")
export PKG_CONFIG_PATH=$pcdir
"$cc" "$source/main.c" -o "$work/consumer_pkgconfig" $(pkg-config --cflags --libs lodkit)
LD_LIBRARY_PATH=$(pkg-config --variable=libdir lodkit) "$work/consumer_pkgconfig"
echo "ok: installed package consumed through find_package (shared, static) and pkg-config"
