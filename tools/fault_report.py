"""The "Faults" section of report.md (tools/report.py): one row per fault scenario, its fault
metrics beside the same file's fault-free twin.

`mmsim reproduce` runs each file of scenarios/faults/ twice (scenarios/faults/reproduce.yaml):
as it is, and with faults=[] under the name <name>_fault_free; both are in runs.csv with group
`faults` and the same `scenario`. The fault metrics (fault_detect_s ... post_fault_pos_rms_mm)
come from src/scenario/metrics/fault_metrics.cc; the twin has none, so what it is compared on is read
from its metrics.csv (RMS error, clearance) and its timeseries.csv (contact force, and the RMS
error over the fault run's post-fault window).

Standard library only, except the fault types and windows, which come from the run's effective
scenario.yaml through PyYAML (python3-yaml); without it those cells show "—".
"""
import math
import os

import mmsim_results

try:
    import yaml
except ImportError:  # the table still has every metric
    yaml = None

GROUP = "faults"
TWIN_SUFFIX = "_fault_free"  # kFaultFreeSuffix in src/cli/reproduce_plan.h
# post_fault_pos_rms_mm counts from the last fault's end plus this (kSettleAfterS in
# src/scenario/metrics/fault_metrics.cc): the twin's RMS is taken over the same window, from the
# latest end + recovery_s of the faults; its max force over [first start, that time).
RECOVERY_DEFAULT_S = 2.0  # FaultSpec::recovery_s
SLACK_S = 1e-9
# Contact forces of the timeseries, as fault_max_force_N takes them (table and barrel).
FORCE_COLUMNS = ("f_table_true_N", "f_barrel_true_N")


def pairs(runs):
    """[(fault run, twin run or None)] of the runs of group `faults`, in runs.csv's order."""
    faulted, twins = [], {}
    for r in runs:
        if r["group"] != GROUP:
            continue
        if r["name"].endswith(TWIN_SUFFIX):
            twins[r["scenario"]] = r
        else:
            faulted.append(r)
    return [(r, twins.get(r["scenario"])) for r in faulted]


def faults_of(run_dir):
    """[(type, t_s, duration_s, recovery_s)] of the run's effective scenario.yaml, or None."""
    path = os.path.join(run_dir, "scenario.yaml")
    if yaml is None or not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            doc = yaml.safe_load(f) or {}
        return [(f["type"], float(f.get("t_s", 0.0)), float(f.get("duration_s", 0.0)),
                 float(f.get("recovery_s", RECOVERY_DEFAULT_S)))
                for f in doc.get("faults") or []]
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError, AttributeError):
        return None


def twin_series(run_dir, t_from, force_from=None):
    """(max contact force in N from force_from to t_from, RMS position error in mm from t_from
    on) of a run's timeseries.csv; None for what it lacks. force_from None: the whole run."""
    try:
        read = mmsim_results.read_timeseries(os.path.join(run_dir, "timeseries.csv"))
    except mmsim_results.ResultsError:
        return None, None
    if read is None:
        return None, None
    header, rows = read
    forces = [header.index(c) for c in FORCE_COLUMNS if c in header]
    if force_from is not None and t_from is not None and "t_s" in header:
        t = header.index("t_s")
        rows_f = [row for row in rows if force_from - SLACK_S <= row[t] < t_from - SLACK_S]
    else:
        rows_f = rows
    force = max((row[i] for row in rows_f for i in forces), default=0.0)
    if t_from is None or "t_s" not in header or "ee_pos_err_m" not in header:
        return force, None
    t, e = header.index("t_s"), header.index("ee_pos_err_m")
    errors = [1e3 * row[e] for row in rows if row[t] >= t_from - SLACK_S]
    rms = math.sqrt(sum(x * x for x in errors) / len(errors)) if errors else None
    return force, rms


def section(report, fmt):
    """Writes the section through report.w when there are fault runs; fmt(value) formats a
    number ("—" for None/NaN)."""
    rows = pairs(report.runs)
    if not rows:
        return
    w = report.w
    w("## Faults")
    w()
    w("Each scenario of `scenarios/faults/` as it is and without its faults (its fault-free "
      "twin, same seed). Times are from the first fault's start (detect, safe) or the last "
      "one's end (resume); *post-fault RMS* is the EE position error from "
      "the last fault's end plus its recovery time (`recovery_s`, 2 s by default), over the "
      "same window for both runs; the max force is over the fault and its recovery. "
      "Pairs are *fault / fault-free*; — is a value the run does not have (a fault never "
      "detected, no obstacle to clear).")
    w()
    w("| Fault file | Fault(s) | Window (s) | Detect (s) | Safe (s) | Resume (s) | NaN ticks "
      "| Max \\|u\\|/bound | Max force (N) | RMS pos. (mm) | Min clearance (m) "
      "| Post-fault RMS (mm) |")
    w("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    def pair(a, b):
        return f"{fmt(a)} / {fmt(b)}"

    for fault, twin in rows:
        m = fault["metrics"] or {}
        tm = (twin or {}).get("metrics") or {}
        faults = faults_of(os.path.join(report.out, fault["run_dir"])) if fault["run_dir"] else None
        if faults:
            kinds = ", ".join(dict.fromkeys(k for k, _, _, _ in faults))
            t0 = min(t for _, t, _, _ in faults)
            t1 = max(t + d for _, t, d, _ in faults)
            settled = max(t + d + r for _, t, d, r in faults)
            window = f"{t0:g}–{t1:g}"
        else:
            kinds, window, t0, settled = "—", "—", None, None
        force, rms_after = None, None
        if twin and twin["status"] == "ok" and twin["run_dir"]:
            force, rms_after = twin_series(os.path.join(report.out, twin["run_dir"]), settled, t0)

        stem = os.path.splitext(os.path.basename(fault["scenario"]))[0]
        status = "" if fault["status"] == "ok" else f" ({fault['status']})"
        w(f"| `{stem}`{status} | {kinds} | {window} | {fmt(m.get('fault_detect_s'))} "
          f"| {fmt(m.get('fault_safe_s'))} | {fmt(m.get('fault_resume_s'))} "
          f"| {fmt(m.get('fault_nan_ticks'))} | {fmt(m.get('fault_max_command_ratio'))} "
          f"| {pair(m.get('fault_max_force_N'), force)} "
          f"| {pair(m.get('rms_pos_err_mm'), tm.get('rms_pos_err_mm'))} "
          f"| {pair(m.get('min_clearance_m'), tm.get('min_clearance_m'))} "
          f"| {pair(m.get('post_fault_pos_rms_mm'), rms_after)} |")
    w()
    if yaml is None:
        w("_Fault types and windows not shown: PyYAML missing (install python3-yaml and use "
          "/usr/bin/python3)._")
        w()
