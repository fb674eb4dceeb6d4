#!/usr/bin/env python3
"""Prints Tables I and II of the paper beside ours, from the metrics.csv files of mmsim runs.

Usage: tools/paper_tables.py [--csv OUT.csv] RESULTS_DIR [RESULTS_DIR ...]
Each RESULTS_DIR holds one folder per scenario (as `mmsim suite` writes them); a scenario found
in several RESULTS_DIRs (one per noise seed) is averaged over them, as the paper averages three
runs. With --csv, the averaged Table metrics of every scenario are also written to OUT.csv
(how tests/scenario/golden/paper_tables.csv is recorded). Only the standard library is used.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mmsim_results  # noqa: E402  (the metrics.csv reader the tools share)

# Table I of the paper: RMS position error (mm) and orientation error (rad), hardware.
PAPER_TABLE1 = {  # name: (pos-only pos, pos-only ori, full pos, full ori)
    "line": (1.91, 0.16, 1.84, 0.0010),
    "sine": (5.58, 0.35, 5.60, 0.0036),
    "figure8": (3.76, 0.23, 4.51, 0.0030),
    "square": (4.81, 0.41, 5.24, 0.0023),
    "ellipse": (3.07, 0.27, 3.07, 0.0020),
    "spiral": (4.59, 0.22, 5.56, 0.0032),
    "rotate": (None, None, 3.27, 0.0074),
}
# Table II of the paper: mean control effort ||u||.
PAPER_TABLE2 = {  # name: (combined, arm-only, base-only)
    "line": (0.095, None, 0.099),
    "sine": (0.118, None, 0.132),
    "figure8": (0.063, 0.097, None),
    "square": (0.091, None, 0.103),
    "ellipse": (0.039, 0.095, 0.045),
    "spiral": (0.115, None, None),
}
ORDER = ["line", "sine", "figure8", "square", "ellipse", "spiral", "rotate"]


def read_metrics(dirs):
    """{scenario name: {metric: mean over the dirs that have it}}, {name: number of dirs}."""
    try:
        return mmsim_results.mean_metrics(dirs)
    except mmsim_results.ResultsError as e:
        sys.exit(f"paper_tables: {e}")


def fmt(value, digits):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return f"{value:.{digits}f}"


def get(metrics, name, key):
    return metrics.get(name, {}).get(key)


GOLDEN_COLUMNS = ["rms_pos_err_mm", "rms_ori_err_rad", "mean_effort"]


def write_csv(path, metrics):
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["scenario"] + GOLDEN_COLUMNS)
        for name in sorted(metrics):
            w.writerow([name] + [f"{metrics[name][c]:.6g}" for c in GOLDEN_COLUMNS])
    os.replace(path + ".tmp", path)


def main():
    args = sys.argv[1:]
    csv_out = None
    if len(args) >= 2 and args[0] == "--csv":
        csv_out, args = args[1], args[2:]
    if not args:
        sys.exit(__doc__)
    metrics, counts = read_metrics(args)
    if csv_out:
        write_csv(csv_out, metrics)
    runs = sorted(set(counts.values()))
    print(f"Table I: RMS EE position error (mm) and orientation error (rad); "
          f"ours = mean of {'/'.join(map(str, runs))} run(s), paper = hardware.")
    print(f"{'':10s} | {'position only':^35s} | {'full pose':^37s}")
    print(f"{'trajectory':10s} | {'pos ours':>8s} {'paper':>6s} {'ori ours':>9s} {'paper':>6s}"
          f"   | {'pos ours':>8s} {'paper':>6s} {'ori ours':>10s} {'paper':>7s}")
    for t in ORDER:
        p = PAPER_TABLE1[t]
        print(f"{t:10s} | {fmt(get(metrics, t + '_position', 'rms_pos_err_mm'), 2):>8s} "
              f"{fmt(p[0], 2):>6s} {fmt(get(metrics, t + '_position', 'rms_ori_err_rad'), 3):>9s} "
              f"{fmt(p[1], 2):>6s}   | {fmt(get(metrics, t + '_pose', 'rms_pos_err_mm'), 2):>8s} "
              f"{fmt(p[2], 2):>6s} {fmt(get(metrics, t + '_pose', 'rms_ori_err_rad'), 5):>10s} "
              f"{fmt(p[3], 4):>7s}")
    print()
    print("Table II: mean control effort ||u|| (position-only tracking); combined = Table I runs.")
    print(f"{'trajectory':10s} | {'combined':>8s} {'paper':>6s} | {'arm only':>8s} {'paper':>6s}"
          f" | {'base only':>9s} {'paper':>6s}")
    for t in ORDER[:-1]:
        p = PAPER_TABLE2[t]
        print(f"{t:10s} | {fmt(get(metrics, t + '_position', 'mean_effort'), 3):>8s} "
              f"{fmt(p[0], 3):>6s} | {fmt(get(metrics, t + '_arm_only', 'mean_effort'), 3):>8s} "
              f"{fmt(p[1], 3):>6s} | {fmt(get(metrics, t + '_base_only', 'mean_effort'), 3):>9s} "
              f"{fmt(p[2], 3):>6s}")


if __name__ == "__main__":
    main()
