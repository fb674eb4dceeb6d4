#!/usr/bin/env bash
# Installs what is missing, configures, builds (2 jobs) and runs every test.
#   tools/test.sh            build in ./build and run ctest
#   BUILD_DIR=out tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh

BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$JOBS"
ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure
