#!/usr/bin/env bash
# Builds in Release and runs every benchmark in tests/bench, printing the medians of 10
# repetitions (one core; keep the machine otherwise idle for stable numbers).
#   tools/bench.sh                 all benchmarks
#   tools/bench.sh qp_bench        one program
#   BENCH_FILTER=QP1 tools/bench.sh qp_bench
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
programs=("$@")
if ((${#programs[@]} == 0)); then
  for src in tests/bench/*_bench.cc; do programs+=("$(basename "${src%.cc}")"); done
fi
cmake --build "$BUILD_DIR" -j 2 --target "${programs[@]}"
for program in "${programs[@]}"; do
  echo "== $program"
  "$BUILD_DIR/$program" --benchmark_repetitions="${BENCH_REPETITIONS:-10}" \
    --benchmark_report_aggregates_only=true --benchmark_filter="${BENCH_FILTER:-.}" 2>&1 |
    grep -E '^(Benchmark|-+$)|_median|Running|Run on|CPU Caches|Load Average|\*\*\*|^[|]|^(Warm solves|failures|worst|QP2 /|so on)'
done
