#!/usr/bin/python3
"""A parameter scan in a plain loop: the task weight Q of the Figure 8 against its errors.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/parameter_scan.py
"""
import pathlib

import mmsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
FILE = str(ROOT / "scenarios/paper/table1/figure8_pose.yaml")

print(f"{'Q':>6} {'pos RMS (mm)':>13} {'ori RMS (rad)':>14}")
for q in (1, 10, 100, 1000):
    result = mmsim.run(mmsim.load_scenario(FILE, overrides=[f"controller.Q={q}", "duration_s=10"]))
    m = result.metrics
    print(f"{q:>6} {m['rms_pos_err_mm']:>13.3f} {m['rms_ori_err_rad']:>14.5f}")
