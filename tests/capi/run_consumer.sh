#!/usr/bin/env bash
# Installs LODkit's package from a build tree into a fresh prefix, then builds and runs an external
# project against it four ways: CMake's find_package (shared and static targets) and pkg-config (lodkit,
# lodkit-static); and runs the installed CLI.
#   usage: run_consumer.sh <lodkit build dir> <consumer source dir> <work dir> <C compiler>
set -euo pipefail
build=$1 source=$2 work=$3 cc=$4
rm -rf "$work"
prefix=$work/prefix
cmake --install "$build" --component lodkit --prefix "$prefix" >/dev/null
pc=$(find "$prefix" -name lodkit.pc | head -1)
if [ -z "$pc" ]; then echo "FAIL: the install has no lodkit.pc"; exit 1; fi
libdir=$(dirname "$(dirname "$pc")")
for file in "$prefix/include/lodkit.h" "$libdir/liblodkit.a" "$libdir/liblodkit.so" "$libdir/cmake/lodkit/lodkitConfig.cmake"; do
  if [ ! -e "$file" ]; then echo "FAIL: the install has no $file"; exit 1; fi
done

cmake -S "$source" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$cc" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer_shared"
"$work/build/consumer_static"
if ldd "$work/build/consumer_static" | grep -q liblodkit; then
  echo "FAIL: consumer_static loads liblodkit.so"; exit 1
fi

export PKG_CONFIG_PATH=$libdir/pkgconfig
"$cc" "$source/main.c" -o "$work/consumer_pkgconfig" $(pkg-config --cflags --libs lodkit)
LD_LIBRARY_PATH=$(pkg-config --variable=libdir lodkit) "$work/consumer_pkgconfig"
"$cc" "$source/main.c" -o "$work/consumer_pkgconfig_static" $(pkg-config --cflags --libs lodkit-static)
"$work/consumer_pkgconfig_static"
if ldd "$work/consumer_pkgconfig_static" | grep -q liblodkit; then
  echo "FAIL: consumer_pkgconfig_static (pkg-config lodkit-static) loads liblodkit.so"; exit 1
fi

# The CLI comes with the package and runs from the prefix.
"$prefix/bin/lodkit" --help >/dev/null || { echo "FAIL: the installed lodkit CLI does not run"; exit 1; }
echo "ok: installed package consumed through find_package (shared, static) and pkg-config (shared, static); CLI runs"
