#!/usr/bin/env bash
# Installs what is missing, configures, builds (2 jobs) and runs every test.
#   tools/test.sh               build in ./build and run ctest
#   tools/test.sh --sanitize    the same with AddressSanitizer (+ LeakSanitizer) and
#                               UndefinedBehaviorSanitizer, no recovery, in ./build-sanitize
#   tools/test.sh --tsan        ThreadSanitizer, in ./build-tsan: builds and runs only the
#                               tests that start threads (ctest label *threads)
#   BUILD_DIR=out tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

mode=plain
for arg in "$@"; do
  case "$arg" in
    --sanitize) mode=sanitize ;;
    --tsan) mode=tsan ;;
    *) echo "usage: tools/test.sh [--sanitize | --tsan]" >&2; exit 2 ;;
  esac
done

# timed STAGE CMD...: runs CMD, then prints its wall time and the CPU time of every process it
# started (bash's `time`), so that a CI log shows where its budget goes.
timed() {
  local TIMEFORMAT="test.sh: $mode $1 took %0R s wall, %0U s user + %0S s system CPU"
  shift
  time "$@"
}

timed setup bash tools/setup.sh

JOBS=${JOBS:-2}
case "$mode" in
  sanitize)
    BUILD_DIR=${BUILD_DIR:-build-sanitize}
    # Any report fails its test: halt on the first one, leaks included, with a stack.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=0}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    # Leaks in system libraries that cannot be fixed here, each explained in the file.
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp:print_suppressions=0}
    # Benchmarks are not tests: leaving them out saves build time. The ROS nodes stay out as
    # well: a sanitized mmsim linking Debian's unsanitized roscpp has never been checked under
    # LeakSanitizer, and the normal stage runs every ROS test.
    timed configure cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMMSIM_SANITIZE=ON \
      -DMMSIM_BUILD_BENCHMARKS=OFF -DMMSIM_BUILD_ROS=OFF
    timed build cmake --build "$BUILD_DIR" -j "$JOBS"
    timed ctest ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure --label-exclude no_sanitize
    ;;
  tsan)
    BUILD_DIR=${BUILD_DIR:-build-tsan}
    # Any report fails: the process that finds a race stops with exit code 66. The tests also
    # start mmsim processes, whose exit codes a test may not look at (an interrupted run is
    # expected to fail): every report is also written to $reports/report.<pid>, and one such
    # file fails this stage after ctest, printed in full.
    reports=$PWD/$BUILD_DIR/tsan-reports
    rm -rf "$reports"
    mkdir -p "$reports"
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp:log_path=$reports/report}
    # Only the libraries, mmsim, the Python module and the tests labelled *threads (target
    # thread_tests): no benchmarks, no fuzzers, no other tests.
    timed configure cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMMSIM_TSAN=ON \
      -DMMSIM_BUILD_BENCHMARKS=OFF -DMMSIM_BUILD_ROS=OFF
    timed build cmake --build "$BUILD_DIR" -j "$JOBS" --target thread_tests
    status=0
    timed ctest ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure --label-regex threads \
      --no-tests=error || status=$?
    if compgen -G "$reports/report.*" >/dev/null; then
      for report in "$reports"/report.*; do
        echo "---- $report"
        cat "$report"
      done
      echo "test.sh: ThreadSanitizer reports above ($reports)" >&2
      status=1
    fi
    exit "$status"
    ;;
  plain)
    BUILD_DIR=${BUILD_DIR:-build}
    timed configure cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
    timed build cmake --build "$BUILD_DIR" -j "$JOBS"
    timed ctest ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure
    ;;
esac
