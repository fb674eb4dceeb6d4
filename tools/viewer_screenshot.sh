#!/usr/bin/env bash
# The README's picture of `mmsim view` (tools/figures/viewer_slalom.png): the slalom at the
# first gate with the overlays on (footprint and its d_s / d_i rings, the damper rows, the
# manipulability bar, the live plots), under a virtual X server of its own.
#   tools/viewer_screenshot.sh [BUILD_DIR]     (default: build; needs xvfb-run, Debian's xvfb)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
build="${1:-$root/build}"
command -v xvfb-run >/dev/null || { echo "viewer_screenshot.sh: needs xvfb-run (apt-get install xvfb)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/script.txt" <<SCRIPT
4.4 pause
4.4 overlay footprint
4.4 overlay dampers
4.4 overlay manipulability
4.4 overlay plots
4.4 screenshot $root/tools/figures/viewer_slalom.png
4.4 quit
SCRIPT
xvfb-run -a -s "-screen 0 1280x720x24 -nolisten tcp" \
  "$build/mmsim" view "$root/scenarios/paper/fig8_slalom.yaml" --quality high --size 1280x720 \
  --script "$work/script.txt" --exit-after 300
