#!/usr/bin/python3
"""Table I's Figure 8 (full pose) from Python, and a plot of its path (the y-z plane).

  PYTHONPATH=build/python /usr/bin/python3 examples/python/figure8.py [out.png]
"""
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import mmsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
scenario = mmsim.load_scenario(str(ROOT / "scenarios/paper/table1/figure8_pose.yaml"))
result = mmsim.run(scenario)
print(f"{scenario.name}: {result.status}, {result.ticks} ticks in {result.wall_time_s:.2f} s")
for name in ("rms_pos_err_mm", "rms_ori_err_rad", "mean_effort"):
    if name in result.metrics:
        print(f"  {name} = {result.metrics[name]:.6g}")

ts = result.timeseries
fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(ts["ee_des_y_m"], ts["ee_des_z_m"], "--", color="0.6", label="desired")
ax.plot(ts["ee_y_m"], ts["ee_z_m"], color="C0", label="simulated")
ax.set_xlabel("y (m)")
ax.set_ylabel("z (m)")
ax.set_aspect("equal")
ax.legend()
ax.set_title("Table I: Figure 8, full pose")
out = sys.argv[1] if len(sys.argv) > 1 else "figure8_path.png"
fig.savefig(out, dpi=120, bbox_inches="tight")
print("wrote", out)
