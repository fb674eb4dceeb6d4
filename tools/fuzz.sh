#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan + UBSan + LeakSanitizer) in
# ./build-fuzz and runs each for SECONDS (default 60) on a scratch copy of its corpus
# (tests/fuzz/corpus/<target>/ stays as committed). No input may take 1 s or more. Prints, per
# target, the executions, exec/s, corpus size, slowest input and findings; exits non-zero if
# any target crashed, leaked, timed out or ran out of memory (the inputs are kept in
# build-fuzz/fuzz-run/<target>/artifacts/: add each, once fixed, to the corpus as regress_*).
#   tools/fuzz.sh                      every target for 60 s
#   tools/fuzz.sh 600                  every target for 10 min
#   FUZZ_RUNS=1000000 tools/fuzz.sh 600   stop each at 10^6 executions (or 10 min)
#   FUZZ_TARGETS=urdf_loader_fuzz tools/fuzz.sh 30
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
[[ $seconds =~ ^[0-9]+$ ]] || { echo "usage: tools/fuzz.sh [SECONDS]" >&2; exit 2; }

bash tools/setup.sh

BUILD_DIR=${BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-2}
CXX_FUZZ=${CXX_FUZZ:-clang++-14}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
  -DMMSIM_BUILD_FUZZERS=ON -DMMSIM_BUILD_TESTS=OFF -DMMSIM_BUILD_BENCHMARKS=OFF >/dev/null
start=$SECONDS
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzzers
echo "fuzz.sh: fuzz build took $((SECONDS - start)) s"

targets=${FUZZ_TARGETS:-}
if [[ -z $targets ]]; then
  for src in tests/fuzz/*_fuzz.cc; do
    name=$(basename "${src%.cc}")
    [[ -x $BUILD_DIR/$name ]] && targets+=" $name"
  done
fi

# Leaks are findings; a report stops the run; symbolised stacks for the log.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1:strict_init_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# run_target TARGET: one fuzz run and its summary line (in $BUILD_DIR/fuzz-run/TARGET/summary);
# exits non-zero on a finding.
run_target() {
  local target=$1
  local run_dir=$BUILD_DIR/fuzz-run/$target
  rm -rf "$run_dir"
  mkdir -p "$run_dir/corpus" "$run_dir/artifacts"
  cp tests/fuzz/corpus/"$target"/* "$run_dir/corpus/"
  local dict=()
  [[ -f tests/fuzz/$target.dict ]] && dict=(-dict="tests/fuzz/$target.dict")
  echo "== $target: ${seconds} s${FUZZ_RUNS:+, at most $FUZZ_RUNS runs}, log in $run_dir/log"
  local status=0
  "$BUILD_DIR/$target" "$run_dir/corpus" "${dict[@]}" -max_total_time="$seconds" \
    -runs="${FUZZ_RUNS:--1}" -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -detect_leaks=1 -print_final_stats=1 -artifact_prefix="$run_dir/artifacts/" \
    >"$run_dir/log" 2>&1 || status=$?
  stat() { grep -m1 "^stat::$1:" "$run_dir/log" | awk '{print $2}'; }
  local execs rate slowest corpus findings
  execs=$(stat number_of_executed_units)
  rate=$(stat average_exec_per_sec)
  # libFuzzer's own slowest_unit_time_sec is in whole seconds: time every input of the final
  # corpus once instead (same instrumented binary, so the same clock as -timeout).
  slowest=$(find "$run_dir/corpus" -type f -print0 |
    xargs -0 "$BUILD_DIR/$target" -runs=1 2>&1 |
    awk '/^Executed .* in [0-9]+ ms$/ { ms = $(NF - 1) + 0; if (ms >= max) { max = ms; f = $2 } }
         END { if (f != "") printf "%d ms (%s)", max, f; else print "?" }' | sed "s|$run_dir/corpus/||")
  corpus=$(ls "$run_dir/corpus" | wc -l)
  findings=$(ls "$run_dir/artifacts" | wc -l)
  echo "$target: ${execs:-?} executions, ${rate:-?} exec/s, corpus $corpus inputs, slowest input ${slowest:-?}, findings $findings" |
    tee "$run_dir/summary"
  if ((status != 0 || findings != 0)); then
    echo "!! $target failed (exit $status); artifacts: $run_dir/artifacts/" >&2
    grep -E "ERROR: |SUMMARY: |fuzz invariant failed|ALARM|Test unit written" "$run_dir/log" | head -20 >&2
    return 1
  fi
}

# FUZZ_JOBS targets at a time (default JOBS, 2): each libFuzzer process is single-threaded, so
# on the 2-core machine two run side by side with a core each, and every target still gets its
# full SECONDS of wall time (-max_total_time) at the exec/s it has alone.
FUZZ_JOBS=${FUZZ_JOBS:-$JOBS}
[[ $FUZZ_JOBS =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: FUZZ_JOBS must be a positive number" >&2; exit 2; }
start=$SECONDS
mkdir -p "$BUILD_DIR/fuzz-run"
for target in $targets; do
  while (($(jobs -rp | wc -l) >= FUZZ_JOBS)); do
    wait -n || true
  done
  rm -f "$BUILD_DIR/fuzz-run/$target.status"
  { run_target "$target" && rc=0 || rc=$?; echo "$rc" >"$BUILD_DIR/fuzz-run/$target.status"; } &
done
wait
failed=0
for target in $targets; do
  [[ $(cat "$BUILD_DIR/fuzz-run/$target.status" 2>/dev/null) == 0 ]] || failed=1
done
summary=()
for target in $targets; do
  summary+=("$(cat "$BUILD_DIR/fuzz-run/$target/summary" 2>/dev/null || echo "$target: no summary")")
done
echo "fuzz.sh: fuzz runs took $((SECONDS - start)) s ($FUZZ_JOBS at a time)"

echo
echo "fuzz summary (${seconds} s per target${FUZZ_RUNS:+, at most $FUZZ_RUNS runs}):"
printf '  %s\n' "${summary[@]}"
exit "$failed"
