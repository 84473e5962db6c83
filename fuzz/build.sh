#!/usr/bin/env bash
# Build the libFuzzer targets with clang in build-fuzz-clang/ (separate from the normal build).
#   bash fuzz/build.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build-fuzz-clang}
if ! command -v clang++ > /dev/null; then
  echo "fuzz/build.sh: clang++ not found; install it with: apt-get install -y clang" >&2
  exit 1
fi
CC=clang CXX=clang++ cmake -S "$root/fuzz" -B "$dir" > /dev/null
cmake --build "$dir" -j"${JOBS:-1}"
