#!/usr/bin/env python3
"""Writes OUT/report.md for `mmsim reproduce`: Tables I and II with the paper's numbers beside
ours, each figure's metrics beside the paper's statement, plots (OUT/plots/*.png), videos, the
run time and the machine. Every number of ours is read from the runs' metrics.csv and
timeseries.csv files; the paper's come from tools/paper_tables.py and the quoted text.

Usage (mmsim reproduce runs it; by hand after a reproduce):
  /usr/bin/python3 tools/report.py OUT [--scenarios DIR] [--wall-time S] [--jobs N]
      [--seeds 1,2,3] [--version V] [--mujoco V] [--cpu TEXT] [--command TEXT]
      [--readme-figures DIR]
OUT holds runs.csv (written by mmsim reproduce: name, group, seed, scenario, run_dir, status,
...). A figure section appears when scenarios for it exist: a scenario belongs to Fig. N when its
path under the scenarios folder starts with "figN" (fig6_force_regulation.yaml,
fig10/objective_w1.yaml); otherwise the section says it is not reproduced yet. With
--readme-figures DIR the slalom plot and a frame of the pushing video are copied to DIR (the
README's figures; each must stay under 300 KB). When runs.csv has fault runs (group `faults`:
each fault scenario and its fault-free twin), a section "Faults" follows the figures
(tools/fault_report.py); with robot runs (group `robots`: scenarios/robots/), a section "Every
robot" (tools/robot_report.py).

The tables need only the standard library; plots need python3-matplotlib/-numpy/-yaml (use
Debian's /usr/bin/python3), and are skipped with a note when they are missing.
"""
import argparse
import datetime
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fault_report  # noqa: E402  (the Faults section)
import robot_report  # noqa: E402  (the Every robot section)
import mmsim_results  # noqa: E402  (readers of runs.csv and metrics.csv)
import paper_tables  # noqa: E402  (the paper's Table I and II numbers)

try:
    import plot_figures  # noqa: E402
    import plot_paths  # noqa: E402
    PLOT_ERROR = None
except ImportError as e:  # no matplotlib/numpy: tables only
    plot_figures = plot_paths = None
    PLOT_ERROR = f"plots not drawn: {e} (install python3-matplotlib python3-numpy python3-yaml " \
                 f"and use /usr/bin/python3)"

README_FIGURE_LIMIT = 300 * 1024  # bytes
# The columns of runs.csv this script reads (mmsim reproduce writes them; "video" may be absent).
RUNS_COLUMNS = ["name", "group", "seed", "scenario", "run_dir", "status", "wall_time_s",
                "sim_time_s", "error"]

# What the paper says about each figure (quoted from Section IV), and its file names here.
FIGURES = {
    5: ("Pose tracking paths (Section IV-B)",
        "Six end effector paths used to test pose tracking. Each trajectory has a duration of "
        "30 seconds and a maximum linear speed between 0.13 m/s and 0.44 m/s.",
        "fig5_paths.png"),
    6: ("Force regulation (Section IV-D)",
        "the robot is able to successfully apply forces from 5 N to 40 N with high accuracy.",
        "fig6_force.png"),
    7: ("Force regulation while tracking a path (Section IV-D)",
        "There is a slight deviation from the desired force each time the EE reaches the far "
        "side of the elliptical path, but it is still able to track the desired force and the "
        "desired trajectory with reasonable accuracy.",
        "fig7_surface.png"),
    8: ("Slalom with a tracked EE line (Section IV-E)",
        "The robot is successfully able to navigate the course [...]. The EE is able to follow a "
        "fairly straight path with an RMS position error of 4.22 cm despite the high speed and "
        "lateral motion of the base to avoid obstacles.",
        "fig8_slalom.png"),
    9: ("Slalom driven by a human (Section IV-E)",
        "The robot is successfully pulled through the course while avoiding obstacles, but the "
        "EE path varies due to inconsistencies in the applied force.",
        "fig9_human.png"),
    10: ("Manipulability maximisation (Section IV-F)",
         "While the Objective formulation produces a slightly higher MI at large values of w, it "
         "comes at the cost of significant position and orientation error. In contrast, the "
         "Constraint formulation actually decreases tracking error slightly at higher values of "
         "w.",
         "fig10_manipulability.png"),
    11: ("Pushing a barrel (Section IV-G)",
         "Immediately following the perturbation, the EE slips before moving back toward the "
         "barrel and regaining contact. The barrel is now offset in the y-direction, but by "
         "t = 25 s the EE has moved across the barrel to push it back toward y = 0 m. Meanwhile, "
         "the EE consistently pushes the barrel forward in the x-direction for the entire "
         "duration of the experiment.",
         "fig11_pushing.png"),
}
# The per-tick health and tracking metrics every run has; figure tables show these last.
GENERIC = ["rms_pos_err_mm", "max_pos_err_mm", "rms_ori_err_rad", "max_ori_err_rad",
           "mean_effort", "mean_manipulability", "qp_failures", "fallback_ticks",
           "relaxed_obstacle_rows_ticks", "stop_toward_obstacles_ticks", "watchdog_stop_ticks",
           "back_away_ticks", "non_finite_q_ticks", "obstacle_row_ticks", "mean_qp_iterations", "max_qp_iterations", "ticks",
           "mujoco_warnings"]
GENERIC_SHOWN = ["rms_pos_err_mm", "rms_ori_err_rad", "mean_manipulability", "qp_failures"]


def read_metrics(path):
    """A run's metrics, or None when they are missing or malformed (its cells show "—")."""
    try:
        return mmsim_results.read_metrics(path)
    except mmsim_results.ResultsError:
        return None


def figure_number(scenario_rel):
    m = re.match(r"fig(\d+)", scenario_rel.split("/")[0])
    return int(m.group(1)) if m else None


def cell(value, digits):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return f"{value:.{digits}f}"


def mean(values):
    values = [v for v in values if v is not None and not math.isnan(v)]
    return sum(values) / len(values) if values else None


def metric_value(v):
    if v is None or math.isnan(v):
        return "—"
    if v == int(v) and abs(v) < 1e9:
        return str(int(v))
    return f"{v:.4g}"


def metric_value_or_dash(v):
    return "—" if v is None else metric_value(v)


class Report:
    def __init__(self, args):
        self.args = args
        self.out = args.out
        self.plots_dir = os.path.join(self.out, "plots")
        os.makedirs(self.plots_dir, exist_ok=True)
        manifest = os.path.join(self.out, "runs.csv")
        try:
            self.runs = mmsim_results.read_table(manifest, RUNS_COLUMNS)
        except mmsim_results.ResultsError as e:
            sys.exit(f"report: {e}")
        if self.runs is None:
            sys.exit(f"report: {manifest}: missing (run mmsim reproduce first)")
        for r in self.runs:
            r["metrics"] = read_metrics(os.path.join(self.out, r["run_dir"], "metrics.csv")) \
                if r["status"] == "ok" and r["run_dir"] else None
        self.lines = []
        self.notes = []

    # ---- helpers --------------------------------------------------------------------------
    def w(self, text=""):
        self.lines.append(text)

    def table_metric(self, name, key):
        """Mean over the seeds of metric `key` of Table scenario `name`, and how many runs."""
        values = [r["metrics"].get(key) for r in self.runs
                  if r["group"] == "table" and r["name"] == name and r["metrics"]]
        return mean(values), len(values)

    def link(self, path):
        return os.path.relpath(path, self.out).replace(os.sep, "/")

    def plot(self, filename, draw):
        """Draws a plot with draw(out_path); returns its link or None (reason noted)."""
        if PLOT_ERROR:
            self.w(f"_{PLOT_ERROR}_")
            return None
        out = os.path.join(self.plots_dir, filename)
        try:
            draw(out)
        except Exception as e:  # a missing column or file: say so, keep writing the report
            self.w(f"_Plot {filename} not drawn: {e}_")
            if os.environ.get("MMSIM_REPORT_DEBUG"):
                traceback.print_exc()
            return None
        self.w(f"![{filename}]({self.link(out)})")
        self.w()
        return out

    def frame(self, video_rel, filename):
        """A PNG frame from 60 % into a video (for the README), or None."""
        video = os.path.join(self.out, video_rel)
        ffmpeg = shutil.which("ffmpeg")
        if not ffmpeg or not os.path.isfile(video):
            return None
        duration = 0.0
        ffprobe = shutil.which("ffprobe")
        if ffprobe:
            p = subprocess.run([ffprobe, "-v", "error", "-show_entries", "format=duration", "-of",
                                "default=nw=1:nk=1", video], capture_output=True, text=True)
            try:
                duration = float(p.stdout.strip())
            except ValueError:
                duration = 0.0
        out = os.path.join(self.plots_dir, filename)
        subprocess.run([ffmpeg, "-v", "error", "-y", "-ss", f"{0.6 * duration:.2f}", "-i", video,
                        "-frames:v", "1", "-vf", "scale='min(640,iw)':-2", out], check=False)
        return out if os.path.isfile(out) else None

    # ---- sections -------------------------------------------------------------------------
    def header(self):
        a = self.args
        ok = sum(r["status"] == "ok" for r in self.runs)
        self.w("# mmsim: reproduction of Heins, Jakob and Schoellig (CRV 2021)")
        self.w()
        self.w(f"Made by `{a.command or 'mmsim reproduce'}` on "
               f"{datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}. Every number marked *ours* "
               f"is read from the runs' `metrics.csv` files; *paper* numbers are the paper's "
               f"(hardware experiments).")
        self.w()
        wall = f"{a.wall_time:.1f} s" if a.wall_time is not None else "unknown"
        sim = sum(float(r["sim_time_s"]) for r in self.runs if r["sim_time_s"])
        per_run = sum(float(r["wall_time_s"]) for r in self.runs if r["wall_time_s"])
        self.w(f"- Runs: {len(self.runs)} ({ok} ok), {sim:.0f} s simulated; run time {wall} wall "
               f"on {a.jobs or os.cpu_count()} worker threads ({per_run:.1f} s summed over runs).")
        self.w(f"- Machine: {a.cpu or platform.processor() or 'unknown CPU'}, "
               f"{os.cpu_count()} cores; {os_name()}, Linux {platform.release()}.")
        self.w(f"- Software: mmsim {a.version or '?'}, MuJoCo {a.mujoco or '?'}, "
               f"Python {platform.python_version()}.")
        self.w()

    def table1(self):
        seeds = sorted({r["seed"] for r in self.runs if r["group"] == "table"})
        self.w("## Table I: RMS tracking error")
        self.w()
        self.w(f"RMS EE position error (mm) and orientation error (rad); ours = mean over seeds "
               f"{', '.join(seeds) or '—'}; paper = hardware, mean of three runs.")
        self.w()
        self.w("| Trajectory | Pos.-only: pos. (ours) | (paper) | ori. (ours) | (paper) "
               "| Full pose: pos. (ours) | (paper) | ori. (ours) | (paper) |")
        self.w("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for t in paper_tables.ORDER:
            p = paper_tables.PAPER_TABLE1[t]
            pp, _ = self.table_metric(t + "_position", "rms_pos_err_mm")
            po, _ = self.table_metric(t + "_position", "rms_ori_err_rad")
            fp, _ = self.table_metric(t + "_pose", "rms_pos_err_mm")
            fo, _ = self.table_metric(t + "_pose", "rms_ori_err_rad")
            self.w(f"| {t} | {cell(pp, 2)} | {cell(p[0], 2)} | {cell(po, 3)} | {cell(p[1], 2)} "
                   f"| {cell(fp, 2)} | {cell(p[2], 2)} | {cell(fo, 5)} | {cell(p[3], 4)} |")
        self.w()

    def table2(self):
        self.w("## Table II: mean control effort")
        self.w()
        self.w("Mean ‖u‖ of position-only tracking; *combined* is the Table I run.")
        self.w()
        self.w("| Trajectory | Combined (ours) | (paper) | Arm only (ours) | (paper) "
               "| Base only (ours) | (paper) |")
        self.w("|---|---:|---:|---:|---:|---:|---:|")
        for t in paper_tables.ORDER[:-1]:
            p = paper_tables.PAPER_TABLE2[t]
            c, _ = self.table_metric(t + "_position", "mean_effort")
            a, _ = self.table_metric(t + "_arm_only", "mean_effort")
            b, _ = self.table_metric(t + "_base_only", "mean_effort")
            self.w(f"| {t} | {cell(c, 3)} | {cell(p[0], 3)} | {cell(a, 3)} | {cell(p[1], 3)} "
                   f"| {cell(b, 3)} | {cell(p[2], 3)} |")
        self.w()

    def videos_of(self, runs):
        out = []
        for r in runs:
            if r.get("video"):
                out.append(f"[{r['name']}]({r['video']})")
        return out

    def figures(self):
        figure_runs = {}
        for r in self.runs:
            n = figure_number(r["scenario"]) if r["group"] == "figure" else None
            if n is not None:
                figure_runs.setdefault(n, []).append(r)
        self.w("## Figures")
        self.w()
        for n in sorted(FIGURES):
            title, statement, plot_name = FIGURES[n]
            self.w(f"### Fig. {n}: {title}")
            self.w()
            self.w(f"> Paper: {statement}")
            self.w()
            if n == 5:
                self.figure5(plot_name)
                continue
            runs = figure_runs.get(n, [])
            if not runs:
                self.w(f"Not reproduced yet: no `fig{n}*` scenario in the scenarios folder.")
                self.w()
                continue
            if n == 10:
                self.figure10_table(runs)
            else:
                self.figure_metrics(runs)
            if n in (8, 9):
                self.slalom_note(runs, n)
            ok = [r for r in runs if r["status"] == "ok"]
            if ok:
                dirs = [os.path.join(self.out, r["run_dir"]) for r in ok]
                self.plot(plot_name, lambda out, dirs=dirs, n=n: plot_figures.PLOTS[n](
                    [plot_figures.Run(d) for d in dirs], out))
            videos = self.videos_of(runs)
            if videos:
                self.w("Videos: " + ", ".join(videos))
                self.w()
                frame = self.frame(next(r["video"] for r in runs if r.get("video")),
                                   f"fig{n}_frame.png")
                if frame:
                    self.w(f"![fig{n} frame]({self.link(frame)})")
                    self.w()

    def figure5(self, plot_name):
        runs = [r for r in self.runs if r["group"] == "table" and r["name"].endswith("_position")
                and r["status"] == "ok"]
        if not runs:
            self.w("Not reproduced: no Table I runs.")
            self.w()
            return
        seed_dir = os.path.dirname(runs[0]["run_dir"])
        self.w(f"Our RMS errors for these paths are Table I's; the plot shows the runs in "
               f"`{seed_dir}/`.")
        self.w()
        results = os.path.join(self.out, seed_dir)
        self.plot(plot_name, lambda out: plot_paths.plot(results, out))

    def slalom_note(self, runs, n):
        """The slalom's headline numbers beside the paper's (hardware) statement."""
        for r in runs:
            m = r["metrics"] or {}
            if "min_clearance_m" not in m:
                continue
            text = (f"`{r['name']}`: minimum ground-truth clearance of the base circle "
                    f"{m['min_clearance_m']:.3f} m (d_s = 0.1 m), the base moved "
                    f"{m.get('base_dx_m', math.nan):.2f} m in x")
            if n == 8:
                text += (f"; EE RMS position error {m.get('rms_pos_err_mm', math.nan) / 10:.2f} cm "
                         f"(paper: 4.22 cm on hardware)")
            else:
                text += f"; mean hand force {m.get('mean_human_force_N', math.nan):.1f} N"
            self.w(text + ".")
            self.w()

    def figure10_table(self, runs):
        """Fig. 10's sweep: per formulation and weight, the MI and RMS errors divided by the
        formulation's w = 0 value (the paper's normalisation), and the raw values."""
        rows = {}
        for r in runs:
            m = re.search(r"_mode-([a-z]+)_weight-([0-9.eE+-]+)$", r["name"])
            if m and r["metrics"]:
                rows.setdefault(m.group(1), []).append((float(m.group(2)), r["metrics"]))
        if not rows:
            self.figure_metrics(runs)
            return
        keys = [("mean_manipulability", "MI"), ("rms_pos_err_mm", "RMS pos."),
                ("rms_ori_err_rad", "RMS ori.")]
        self.w("Normalised by the value at w = 0 (= 1), as in the paper; raw values in brackets "
               "(MI, mm, rad).")
        self.w()
        self.w("| Formulation | w | " + " | ".join(label for _, label in keys) + " | QP failures |")
        self.w("|---|---:|" + "---:|" * (len(keys) + 1))
        for mode in ("objective", "constraint"):
            series = sorted(rows.get(mode, []), key=lambda x: x[0])
            base = next((mt for w, mt in series if w == 0.0), None)
            for w, mt in series:
                cells = []
                for key, _ in keys:
                    v = mt.get(key)
                    b = base.get(key) if base else None
                    norm = v / b if v is not None and b else None
                    cells.append(f"{cell(norm, 3)} ({metric_value(v) if v is not None else '—'})")
                self.w(f"| {mode} | {w:g} | " + " | ".join(cells) +
                       f" | {metric_value(mt.get('qp_failures'))} |")
        self.w()

    def figure_metrics(self, runs):
        """A metric x run table: the experiment's own metrics first, then the generic ones."""
        names = []
        for r in runs:
            for k in (r["metrics"] or {}):
                if k not in GENERIC and k not in names:
                    names.append(k)
        names += [k for k in GENERIC_SHOWN if any(r["metrics"] and k in r["metrics"] for r in runs)]
        self.w("| Metric (ours) | " + " | ".join(f"`{r['name']}`" for r in runs) + " |")
        self.w("|---|" + "---:|" * len(runs))
        self.w("| status | " + " | ".join(r["status"] for r in runs) + " |")
        for k in names:
            self.w(f"| {k} | " + " | ".join(
                metric_value((r["metrics"] or {}).get(k)) for r in runs) + " |")
        self.w()

    def contacts(self):
        """Every run in which a robot geom touched an obstacle (MuJoCo's contacts: the posts,
        and the table or barrel touched by anything but the tool), so that no collision hides
        in a table of averages."""
        runs = [r for r in self.runs if r["metrics"] and "contacts_with_obstacles" in r["metrics"]]
        if not runs:
            return
        self.w("## Contacts with obstacles")
        self.w()
        touched = [r for r in runs if (r["metrics"]["contacts_with_obstacles"] or 0) > 0]
        if not touched:
            self.w(f"No run touched an obstacle ({len(runs)} runs with obstacles).")
            self.w()
            return
        self.w(f"**{len(touched)} of {len(runs)} runs with obstacles touched one:**")
        self.w()
        for r in touched:
            m = r["metrics"]
            text = (f"- `{r['run_dir']}`: {m['contacts_with_obstacles']:.0f} contacts over "
                    f"{m.get('obstacle_contact_ticks', math.nan):.0f} ticks")
            if "min_arm_clearance_m" in m:
                text += f", min arm clearance {m['min_arm_clearance_m']:.4f} m"
            if "min_chassis_clearance_m" in m:
                text += f", min chassis clearance {m['min_chassis_clearance_m']:.4f} m"
            self.w(text)
        self.w()

    def failures(self):
        bad = [r for r in self.runs if r["status"] != "ok"]
        if not bad:
            return
        self.w("## Runs that did not finish")
        self.w()
        for r in bad:
            self.w(f"- `{r['scenario']}` ({r['status']}): {r['error']}")
        self.w()

    def video_list(self):
        videos = [r for r in self.runs if r.get("video")]
        self.w("## Videos")
        self.w()
        if not videos:
            self.w("None (run `mmsim reproduce --video` to render them off-screen).")
        for r in videos:
            self.w(f"- [{r['run_dir']}]({r['video']})")
        self.w()

    def write(self):
        self.header()
        self.table1()
        self.table2()
        self.figures()
        fault_report.section(self, metric_value_or_dash)
        robot_report.section(self, metric_value_or_dash)
        self.contacts()
        self.video_list()
        self.failures()
        path = os.path.join(self.out, "report.md")
        with open(path + ".tmp", "w") as f:
            f.write("\n".join(self.lines).rstrip() + "\n")
        os.replace(path + ".tmp", path)
        return path


def os_name():
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return platform.system()


def copy_readme_figures(out, dest):
    """The README's figures: the slalom plot and a frame of the pushing video."""
    os.makedirs(dest, exist_ok=True)
    for src, name in (("fig8_slalom.png", "fig8_slalom.png"),
                      ("fig11_frame.png", "fig11_pushing_frame.png")):
        path = os.path.join(out, "plots", src)
        if not os.path.isfile(path):
            print(f"report: {path} not made (its experiment or video is missing); not copied")
            continue
        size = os.path.getsize(path)
        if size > README_FIGURE_LIMIT:
            print(f"report: warning: {path} is {size // 1024} KB (> 300 KB)")
        shutil.copyfile(path, os.path.join(dest, name))
        print(f"report: {os.path.join(dest, name)} ({size // 1024} KB)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--scenarios", default="")
    ap.add_argument("--wall-time", type=float, default=None)
    ap.add_argument("--jobs", type=int, default=0)
    ap.add_argument("--seeds", default="")
    ap.add_argument("--version", default="")
    ap.add_argument("--mujoco", default="")
    ap.add_argument("--cpu", default="")
    ap.add_argument("--command", default="")
    ap.add_argument("--readme-figures", default="")
    args = ap.parse_args()
    path = Report(args).write()
    if args.readme_figures:
        copy_readme_figures(args.out, args.readme_figures)
    print(f"report: {path}")


if __name__ == "__main__":
    main()
