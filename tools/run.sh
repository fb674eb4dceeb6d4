#!/usr/bin/env bash
# The main job: installs what is missing, builds mmsim, and runs `mmsim reproduce`: every paper
# scenario (Tables I and II for three noise seeds, as the paper averages three runs; each
# figure experiment in scenarios/paper/fig*.yaml once), in parallel on the cores. It writes
# OUT/report.md (both tables beside the paper's numbers, the figure metrics beside the paper's
# statements, plots in OUT/plots/, the run time and the machine) and prints the two tables.
#   tools/run.sh                 results in ./results/{seed1,seed2,seed3,figures}/<scenario>/
#   OUT=/tmp/r tools/run.sh
#   tools/run.sh --video         also renders an MP4 of every figure run and of seed 1's Table runs
#                                (--quality standard, the default; draft is quicker, high is the
#                                look of `mmsim run --video`)
# Extra arguments go to `mmsim reproduce` (see `mmsim reproduce --help`). The plots use Debian's
# /usr/bin/python3 with python3-matplotlib (a pyenv python3 on PATH may lack it).
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-results}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j 2 --target mmsim

"$BUILD_DIR/mmsim" reproduce --out "$OUT" --seeds 1,2,3 "$@"
echo
/usr/bin/python3 tools/paper_tables.py "$OUT/seed1" "$OUT/seed2" "$OUT/seed3"
echo
echo "Report: $OUT/report.md"
