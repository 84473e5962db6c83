#!/usr/bin/env bash
# Installs what the project needs, builds it (Release) and runs the test suite (CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD=${BUILD:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build "$BUILD" -j"${JOBS:-2}"
cd "$BUILD"
ctest --output-on-failure -j"${JOBS:-2}" --timeout 600
