#!/usr/bin/env bash
# The main job: installs what is missing, builds mmsim, runs the paper's Table I and Table II
# experiments (Sections IV-B and IV-C) for three noise seeds each, as the paper averages three
# runs, and prints both tables beside the paper's numbers.
#   tools/run.sh                 results in ./results/seed{1,2,3}/<scenario>/
#   OUT=/tmp/r tools/run.sh
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-results}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j 2 --target mmsim

dirs=()
for seed in 1 2 3; do
  echo "== Tables I and II, seed $seed"
  "$BUILD_DIR/mmsim" suite scenarios/paper --recursive --out "$OUT/seed$seed" --set "seed=$seed"
  dirs+=("$OUT/seed$seed")
done
echo
python3 tools/paper_tables.py "${dirs[@]}"
