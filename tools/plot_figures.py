#!/usr/bin/env python3
"""The paper's Figs. 6-11 from our runs (PNG), one function per figure.

Usage: tools/plot_figures.py FIG OUT.png RUN_DIR [RUN_DIR ...]
FIG is 6, 7, 8, 9, 10 or 11; each RUN_DIR is one run folder of `mmsim` (timeseries.csv,
metrics.csv, scenario.yaml). tools/report.py calls these functions for `mmsim reproduce`.
Needs Debian's python3-matplotlib, python3-numpy and python3-yaml (call /usr/bin/python3).

Columns used (timeseries.csv, as src/scenario/experiment/runner.cc writes them):
  t_s, q_base_x_m, q_base_y_m, ee_x_m, ee_y_m, ee_des_x_m, ee_des_y_m, fx_N, fz_N (the FT 300
  wrench the EE applies, world frame); with a table fd_press_N, f_table_true_N (pressing force,
  > 0 down); with a barrel barrel_x_m, barrel_y_m, perturbation_on; with a virtual human
  human_fx_N; with obstacle posts clearance_m (ground truth, base circle to the nearest post)
  and obstacles_seen. A plot whose columns are missing raises PlotError naming them.
"""
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

try:
    import yaml  # python3-yaml
except ImportError:  # the plots that need scenario.yaml say so
    yaml = None

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mmsim_results  # noqa: E402  (the timeseries.csv and metrics.csv readers)

DPI = 80  # small PNGs: the README's figures must stay under 300 KB


class PlotError(Exception):
    pass


class Run:
    """One run folder: its columns (numpy arrays), metrics and scenario."""

    def __init__(self, run_dir):
        self.dir = run_dir
        self.name = os.path.basename(os.path.normpath(run_dir))
        path = os.path.join(run_dir, "timeseries.csv")
        try:
            table = mmsim_results.read_timeseries(path)
        except mmsim_results.ResultsError as e:
            raise PlotError(str(e)) from None
        if table is None:
            raise PlotError(f"{path}: missing")
        header, rows = table
        data = np.array(rows)
        self.col = {n: data[:, i] for i, n in enumerate(header)} if data.size else {}
        self.metrics = read_metrics(os.path.join(run_dir, "metrics.csv"))
        self.scenario = {}
        spath = os.path.join(run_dir, "scenario.yaml")
        if yaml is not None and os.path.isfile(spath):
            with open(spath) as f:
                self.scenario = yaml.safe_load(f) or {}

    def has(self, *names):
        return all(n in self.col for n in names)

    def get(self, *names):
        missing = [n for n in names if n not in self.col]
        if missing:
            raise PlotError(f"{self.dir}/timeseries.csv has no column {', '.join(missing)}")
        return [self.col[n] for n in names]

    def setting(self, *keys, default=None):
        node = self.scenario
        for k in keys:
            if not isinstance(node, dict) or k not in node:
                return default
            node = node[k]
        return node


def read_metrics(path):
    """A run's metrics; {} when they are missing or malformed (Fig. 10 then shows gaps)."""
    try:
        return mmsim_results.read_metrics(path) or {}
    except mmsim_results.ResultsError:
        return {}


def obstacles(run):
    """Obstacle circles (x, y, r) of a run's scene: cylinders in sim.scene_xml, and any
    environment list entry with a position and a radius."""
    out = []
    xml = run.setting("sim", "scene_xml", default="") or ""
    for geom in re.findall(r"<geom\b[^>]*>", xml):
        if 'type="cylinder"' not in geom:
            continue
        pos = re.search(r'pos="([^"]+)"', geom)
        size = re.search(r'size="([^"]+)"', geom)
        if pos and size:
            p, s = [float(v) for v in pos.group(1).split()], [float(v) for v in size.group(1).split()]
            out.append((p[0], p[1], s[0]))
    env = run.setting("environment", default={}) or {}
    for value in env.values() if isinstance(env, dict) else []:
        items = value if isinstance(value, list) else []
        for o in items:
            if isinstance(o, dict):
                p = o.get("position_m") or o.get("center_m")
                r = o.get("radius_m")
                if p is not None and r is not None:
                    out.append((float(p[0]), float(p[1]), float(r)))
    return out


def save(fig, out):
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=DPI)
    plt.close(fig)
    os.replace(tmp, out)
    return out


def press_forces(run):
    """(t, desired, measured by the FT 300, true contact) pressing forces, N, > 0 down."""
    t, fz = run.get("t_s", "fz_N")
    desired, true = run.get("fd_press_N", "f_table_true_N")
    return t, desired, -fz, true


def plot_force(ax, run):
    t, desired, measured, true = press_forces(run)
    ax.plot(t, measured, color="tab:blue", lw=0.8, label="actual (FT 300)")
    ax.plot(t, true, color="tab:green", lw=0.8, alpha=0.7, label="true contact")
    ax.plot(t, desired, color="k", lw=1.2, ls="--", label="desired")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("force in z (N)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)


def fig6(runs, out):
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 3.2 * len(runs)), squeeze=False)
    for ax, run in zip(axes[:, 0], runs):
        plot_force(ax, run)
        ax.set_title(f"Fig. 6: force regulation ({run.name})")
    return save(fig, out)


def plot_xy(ax, run, desired=True):
    x, y = run.get("ee_x_m", "ee_y_m")
    if desired and run.has("ee_des_x_m", "ee_des_y_m"):
        xd, yd = run.get("ee_des_x_m", "ee_des_y_m")
        ax.plot(xd, yd, color="0.6", lw=3, label="desired")
    ax.plot(x, y, color="tab:orange", lw=1, label="actual EE")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)


def fig7(runs, out):
    fig, axes = plt.subplots(2, len(runs), figsize=(8 * len(runs), 7), squeeze=False)
    for k, run in enumerate(runs):
        plot_force(axes[0, k], run)
        axes[0, k].set_title(f"Fig. 7: surface tracking ({run.name})")
        plot_xy(axes[1, k], run)
        axes[1, k].legend(loc="upper right", fontsize=8)
    return save(fig, out)


def plot_course(ax, run):
    """Base path with the swept circle of the base, EE path, obstacles (Fig. 8's top view)."""
    bx, by = run.get("q_base_x_m", "q_base_y_m")
    r_b = float(run.setting("controller", "obstacles", "base_radius_m", default=0.5))
    step = max(1, len(bx) // 150)
    for x, y in zip(bx[::step], by[::step]):
        ax.add_patch(plt.Circle((x, y), r_b, color="lightblue", alpha=0.08, lw=0))
    ax.plot(bx, by, color="tab:blue", lw=1.5, label="base")
    plot_xy(ax, run)
    for x, y, r in obstacles(run):
        ax.add_patch(plt.Circle((x, y), r, color="k"))
    ax.legend(loc="upper right", fontsize=8)


def fig8(runs, out):
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 3.6 * len(runs)), squeeze=False)
    for ax, run in zip(axes[:, 0], runs):
        plot_course(ax, run)
        ax.set_title(f"Fig. 8: slalom ({run.name})")
    return save(fig, out)


def fig9(runs, out):
    fig, axes = plt.subplots(2, len(runs), figsize=(9 * len(runs), 7), squeeze=False)
    for k, run in enumerate(runs):
        t = run.get("t_s")[0]
        fx = run.get("human_fx_N")[0] if run.has("human_fx_N") else run.get("fx_N")[0]
        axes[0, k].plot(t, fx, color="tab:blue", lw=0.8)
        axes[0, k].set_xlabel("time (s)")
        axes[0, k].set_ylabel("applied force in x (N)")
        axes[0, k].grid(alpha=0.3)
        axes[0, k].set_title(f"Fig. 9: driven by a human ({run.name})")
        plot_course(axes[1, k], run)
    return save(fig, out)


def fig10(runs, out):
    """Normalised bars: MI, RMS position and orientation error against the weight w, one group
    per formulation (Objective, Constraint), each divided by its w = 0 value."""
    series = {}
    for run in runs:
        mode = str(run.setting("controller", "manipulability", "mode", default="off"))
        w = float(run.setting("controller", "manipulability", "weight", default=0.0))
        series.setdefault(mode, []).append((w, run.metrics))
    zero = [m for rows in series.values() for w, m in rows if w == 0.0]
    keys = [("mean_manipulability", "MI"), ("rms_pos_err_mm", "RMS pos. error"),
            ("rms_ori_err_rad", "RMS ori. error")]
    modes = [m for m in ("objective", "constraint") if m in series]
    if not modes or not zero:
        raise PlotError("Fig. 10 needs objective/constraint runs and a run with weight 0")
    fig, axes = plt.subplots(1, len(modes), figsize=(6 * len(modes), 3.8), squeeze=False)
    for ax, mode in zip(axes[0], modes):
        rows = sorted(series[mode], key=lambda r: r[0])
        base = next((m for w, m in rows if w == 0.0), zero[0])
        weights = [w for w, _ in rows]
        width = 0.8 / len(keys)
        for j, (key, label) in enumerate(keys):
            values = [m.get(key, math.nan) / base[key] if base.get(key) else math.nan
                      for _, m in rows]
            ax.bar(np.arange(len(rows)) + (j - 1) * width, values, width, label=label)
        ax.set_xticks(np.arange(len(rows)))
        ax.set_xticklabels([f"{w:g}" for w in weights])
        ax.set_xlabel("weight w")
        ax.set_ylabel("normalised (w = 0 is 1)")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.set_title(f"Fig. 10: {mode.capitalize()} formulation")
        ax.legend(fontsize=8)
    return save(fig, out)


def fig11(runs, out):
    fig, axes = plt.subplots(2, len(runs), figsize=(8 * len(runs), 7), squeeze=False)
    for k, run in enumerate(runs):
        t, ex, ey, bx, by = run.get("t_s", "ee_x_m", "ee_y_m", "barrel_x_m", "barrel_y_m")
        ax = axes[0, k]
        ax.plot(ex, ey, color="tab:orange", lw=1.2, label="EE")
        ax.plot(bx, by, color="tab:blue", lw=1.2, label="barrel centre")
        goal = run.setting("controller", "push", "goal", default=[3.0, 0.0])
        ax.plot([goal[0]], [goal[1]], "r*", ms=12, label="goal")
        if run.has("perturbation_on"):
            on = run.get("perturbation_on")[0] > 0.5
            if on.any():
                i = int(np.argmax(on))
                ax.plot([bx[i]], [by[i]], "kx", ms=8, label=f"perturbed (t = {t[i]:.1f} s)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"Fig. 11: pushing ({run.name})")
        ax = axes[1, k]
        ax.plot(t, ey, color="tab:orange", lw=1.2, label="EE y")
        ax.plot(t, by, color="tab:blue", lw=1.2, label="barrel y")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("y (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save(fig, out)


PLOTS = {6: fig6, 7: fig7, 8: fig8, 9: fig9, 10: fig10, 11: fig11}


def main():
    if len(sys.argv) < 4 or not sys.argv[1].isdigit() or int(sys.argv[1]) not in PLOTS:
        sys.exit(__doc__)
    try:
        PLOTS[int(sys.argv[1])]([Run(d) for d in sys.argv[3:]], sys.argv[2])
    except PlotError as e:
        sys.exit(f"plot_figures: {e}")


if __name__ == "__main__":
    main()
