#!/usr/bin/env bash
# Installs what is missing, configures, builds (2 jobs) and runs every test.
#   tools/test.sh               build in ./build and run ctest
#   tools/test.sh --sanitize    the same with AddressSanitizer (+ LeakSanitizer) and
#                               UndefinedBehaviorSanitizer, no recovery, in ./build-sanitize
#   BUILD_DIR=out tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    *) echo "usage: tools/test.sh [--sanitize]" >&2; exit 2 ;;
  esac
done

bash tools/setup.sh

JOBS=${JOBS:-2}
if ((sanitize)); then
  BUILD_DIR=${BUILD_DIR:-build-sanitize}
  # Any report fails its test: halt on the first one, leaks included, with a stack.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # Leaks in system libraries that cannot be fixed here, each explained in the file.
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp:print_suppressions=0}
  # Benchmarks are not tests: leaving them out saves build time.
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMMSIM_SANITIZE=ON \
    -DMMSIM_BUILD_BENCHMARKS=OFF
  start=$SECONDS
  cmake --build "$BUILD_DIR" -j "$JOBS"
  echo "test.sh: sanitize build took $((SECONDS - start)) s"
  start=$SECONDS
  ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure --label-exclude no_sanitize
  echo "test.sh: sanitize ctest took $((SECONDS - start)) s"
else
  BUILD_DIR=${BUILD_DIR:-build}
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$BUILD_DIR" -j "$JOBS"
  ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure
fi
