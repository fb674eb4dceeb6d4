#!/bin/bash
# Frames per second of `mmsim view` under Xvfb (llvmpipe), at 960x540 and 1280x720, for each
# render quality: the slalom at real time for SECONDS simulated seconds, rasterised on one core
# (LP_NUM_THREADS=0). Prints the wall frame rate and the CPU time a frame costs (draw_cpu_ms,
# the renderer's and the window's), whose inverse is the frame rate one free core would give.
#
#   tests/view/view_fps_bench.sh [MMSIM] [SECONDS]     # defaults: build/mmsim, 8
#   OVERLAYS=all tests/view/view_fps_bench.sh          # every overlay and the plots on
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
mmsim=${1:-$root/build/mmsim}
seconds=${2:-8}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "${OVERLAYS:-}" = all ]; then
  printf '0 overlay %s\n' footprint dampers manipulability plots > "$work/script.txt"
fi
printf 'end report\nend quit\n' >> "$work/script.txt"
printf '%-9s %-10s %8s %10s %14s\n' quality size frames wall_fps draw_cpu_ms
for quality in standard high; do
  for size in 960x540 1280x720; do
    line=$(LP_NUM_THREADS=0 xvfb-run -a -s "-nolisten tcp -screen 0 1920x1080x24" \
           "$mmsim" view "$root/scenarios/paper/fig8_slalom.yaml" --set duration_s="$seconds" \
           --quality "$quality" --size "$size" --script "$work/script.txt" --exit-after 600 |
           grep '^view: t=')
    frames=$(sed -E 's/.* frames=([0-9]+).*/\1/' <<<"$line")
    fps=$(sed -E 's/.* fps=([0-9.]+).*/\1/' <<<"$line")
    cpu=$(sed -E 's/.* draw_cpu_ms=([0-9.]+).*/\1/' <<<"$line")
    printf '%-9s %-10s %8s %10s %14s\n' "$quality" "$size" "$frames" "$fps" "$cpu"
  done
done
