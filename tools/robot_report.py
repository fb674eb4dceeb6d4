"""The "Every robot" section of report.md (tools/report.py): the paper's experiments on each
shipped robot (scenarios/robots/<robot>/), one row per robot beside the UR10's.

`mmsim reproduce` runs every file of scenarios/robots/ once (scenarios/robots/reproduce.yaml);
the runs are in runs.csv with group `robots` and `scenario` = <robot>/<file>.yaml. Standard
library only.
"""
import math
import os

GROUP = "robots"
# The columns: (file stem, metric, header), in the table's order.
COLUMNS = [
    ("line_position", "rms_pos_err_mm", "Line pos.-only (mm)"),
    ("line_pose", "rms_pos_err_mm", "Line full pose (mm)"),
    ("figure8_position", "rms_pos_err_mm", "Fig. 8 pos.-only (mm)"),
    ("figure8_pose", "rms_pos_err_mm", "Fig. 8 full pose (mm)"),
    ("fig8_slalom_wide_gates", "rms_pos_err_mm", "Slalom RMS (mm)"),
    ("fig8_slalom_wide_gates", "min_clearance_m", "Slalom min clearance (m)"),
    ("fig6_force_regulation", "force_ss_err", "Fig. 6 mean \\|ss error\\| (N)"),
]


def robot_and_stem(scenario_rel):
    """("ur5e_husky", "line_position") of "ur5e_husky/line_position.yaml"."""
    head, tail = os.path.split(scenario_rel.replace("\\", "/"))
    return os.path.basename(head), os.path.splitext(tail)[0]


def mean_steady_error(metrics):
    """The mean |stepN_ss_err_N| over the force steps of a run, or None."""
    errors = [abs(v) for k, v in metrics.items()
              if k.startswith("step") and k.endswith("_ss_err_N") and v is not None
              and not math.isnan(v)]
    return sum(errors) / len(errors) if errors else None


def rows(runs):
    """{robot: {(stem, metric): value}} of the runs of group `robots` that finished."""
    table = {}
    for r in runs:
        if r["group"] != GROUP or not r["metrics"]:
            continue
        robot, stem = robot_and_stem(r["scenario"])
        cells = table.setdefault(robot, {})
        for key, value in r["metrics"].items():
            cells[(stem, key)] = value
        cells[(stem, "force_ss_err")] = mean_steady_error(r["metrics"])
    return table


def section(report, fmt):
    """Writes the section through report.w when there are robot runs; fmt(value) formats a
    number ("—" for None/NaN)."""
    table = rows(report.runs)
    if not table:
        return
    w = report.w
    w("## Every robot")
    w()
    w("The paper's experiments on each shipped robot (`scenarios/robots/<robot>/`, seed 1): "
      "Table I's RMS EE position error, the Fig. 8 slalom with passable gates and the Fig. 6 "
      "force steps (robots with an FT sensor; — without). `ur10_ridgeback` is the paper's "
      "robot named in the file: its numbers are the default's. docs/robots.md explains the "
      "differences (the smaller arms' full-pose figure 8 meets the 0.25 rad/s arm bound; the "
      "differential-drive base stops safely at the slalom's first gate).")
    w()
    w("| Robot | " + " | ".join(h for _, _, h in COLUMNS) + " |")
    w("|---|" + "---:|" * len(COLUMNS))
    order = sorted(table, key=lambda r: (r != "ur10_ridgeback", r))
    for robot in order:
        cells = table[robot]
        w(f"| `{robot}` | " + " | ".join(fmt(cells.get((stem, key))) for stem, key, _ in COLUMNS)
          + " |")
    w()
