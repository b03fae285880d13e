#!/usr/bin/env bash
# Runs "<program> <file>" when the shared data file exists; exit code 77 (CTest: skipped) when it does not.
#   usage: run_if_present.sh <file> <program> [arguments...]
set -euo pipefail
file=$1
shift
if [ ! -e "$file" ]; then
  echo "skipped: $file is absent"
  exit 77
fi
"$@" "$file"
