#!/usr/bin/env python3
"""Fig. 5 of the paper from our runs: the six EE paths, desired and actual, one 3-D panel each.

Usage: tools/plot_paths.py RESULTS_DIR OUT.png
RESULTS_DIR holds the <trajectory>_position/timeseries.csv files that `mmsim suite` writes for
scenarios/paper/table1. Needs Debian's python3-matplotlib and python3-numpy.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PANELS = [("line", "Line"), ("sine", "Sine"), ("figure8", "Figure 8"),
          ("square", "Square"), ("ellipse", "Ellipse"), ("spiral", "Spiral")]


def load(path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        data = np.array([[float(v) for v in row] for row in rows])
    col = {name: i for i, name in enumerate(header)}
    pick = lambda *names: data[:, [col[n] for n in names]]  # noqa: E731
    return pick("ee_des_x_m", "ee_des_y_m", "ee_des_z_m"), pick("ee_x_m", "ee_y_m", "ee_z_m")


def plot(results, out):
    """Draws Fig. 5 from RESULTS/<trajectory>_position/timeseries.csv into OUT (PNG)."""
    fig = plt.figure(figsize=(10, 6.2), dpi=80)
    for k, (name, title) in enumerate(PANELS):
        path = os.path.join(results, name + "_position", "timeseries.csv")
        if not os.path.isfile(path):
            plt.close(fig)
            raise FileNotFoundError(f"plot_paths: missing {path} (run tools/run.sh first)")
        desired, actual = load(path)
        ax = fig.add_subplot(2, 3, k + 1, projection="3d")
        ax.plot(*desired.T, color="0.6", lw=3, label="desired")
        ax.plot(*actual.T, color="tab:orange", lw=1.2, label="actual (sim)")
        ax.set_title(title)
        ax.set_xlabel("x (m)", labelpad=-4)
        ax.set_ylabel("y (m)", labelpad=-4)
        ax.set_zlabel("z (m)", labelpad=-4)
        ax.tick_params(labelsize=7, pad=-2)
        lo, hi = actual.min(axis=0), actual.max(axis=0)
        centre, half = (lo + hi) / 2, max((hi - lo).max() / 2, 0.05)
        for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
            setter(c - half, c + half)
        if k == 0:
            ax.legend(loc="upper left", fontsize=8)
    fig.suptitle("EE paths of Table I, position-only tracking (mmsim, MuJoCo)")
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, out)
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        plot(sys.argv[1], sys.argv[2])
    except FileNotFoundError as e:
        sys.exit(str(e))


if __name__ == "__main__":
    main()
