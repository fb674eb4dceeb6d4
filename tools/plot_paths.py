#!/usr/bin/env python3
"""Fig. 5 of the paper from our runs: the six EE paths, desired and actual, one 3-D panel each.

Usage: tools/plot_paths.py RESULTS_DIR OUT.png
RESULTS_DIR holds the <trajectory>_position/timeseries.csv files that `mmsim suite` writes for
scenarios/paper/table1. Needs Debian's python3-matplotlib and python3-numpy.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mmsim_results  # noqa: E402  (the timeseries.csv reader the tools share)

PANELS = [("line", "Line"), ("sine", "Sine"), ("figure8", "Figure 8"),
          ("square", "Square"), ("ellipse", "Ellipse"), ("spiral", "Spiral")]


def load(path):
    """(desired, actual) EE positions, N x 3 each, from a run's timeseries.csv."""
    header, rows = mmsim_results.read_timeseries(path)
    names = ["ee_des_x_m", "ee_des_y_m", "ee_des_z_m", "ee_x_m", "ee_y_m", "ee_z_m"]
    missing = [n for n in names if n not in header]
    if missing:
        raise mmsim_results.ResultsError(f"{path}: no column {', '.join(missing)}")
    if not rows:
        raise mmsim_results.ResultsError(f"{path}: no rows after the header")
    data = np.array(rows)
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
    except mmsim_results.ResultsError as e:
        sys.exit(f"plot_paths: {e}")


if __name__ == "__main__":
    main()
