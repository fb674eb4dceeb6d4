#!/usr/bin/env python3
"""Unit checks of tools/fault_report.py (standard library only: unittest, no pytest). The
reproduce test (tests/cli/reproduce_test.cc) checks the section on real runs.

Usage: /usr/bin/python3 tools/fault_report_test.py   (exit status 0 when every check passes)
"""
import math
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fault_report  # noqa: E402


def run(name, scenario, group="faults", status="ok", metrics=None):
    return {"name": name, "group": group, "scenario": scenario, "status": status,
            "run_dir": f"faults/{name}", "metrics": metrics}


class PairsTest(unittest.TestCase):
    def test_each_fault_run_with_the_twin_of_its_file(self):
        runs = [run("a", "a.yaml"), run("fig8", "fig8.yaml", group="figure"),
                run("b_fault_free", "b.yaml"), run("b", "b.yaml"), run("a_fault_free", "a.yaml"),
                run("c", "c.yaml")]
        pairs = [(f["name"], t and t["name"]) for f, t in fault_report.pairs(runs)]
        self.assertEqual(pairs, [("a", "a_fault_free"), ("b", "b_fault_free"), ("c", None)])


class FakeReport:
    def __init__(self, out, runs):
        self.out, self.runs, self.lines = out, runs, []

    def w(self, text=""):
        self.lines.append(text)


class SeriesAndSectionTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="fault_report_test_")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, rel, text):
        path = os.path.join(self.dir, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)

    def test_twin_rms_over_the_window_and_max_contact_force(self):
        self.write("t/timeseries.csv", "t_s,ee_pos_err_m,f_table_true_N\n"
                                       "0,0.1,5\n1,0.003,7\n2,0.004,1\n")
        force, rms = fault_report.twin_series(os.path.join(self.dir, "t"), 1.0)
        self.assertEqual(force, 7.0)
        self.assertAlmostEqual(rms, math.sqrt((9 + 16) / 2))
        self.assertEqual(fault_report.twin_series(os.path.join(self.dir, "none"), 1.0),
                         (None, None))

    def test_no_fault_runs_no_section(self):
        report = FakeReport(self.dir, [run("fig8", "fig8.yaml", group="figure")])
        fault_report.section(report, str)
        self.assertEqual(report.lines, [])

    def test_one_row_per_fault_file(self):
        self.write("faults/a/scenario.yaml",
                   "faults:\n  - {type: ft_spike, t_s: 1, duration_s: 2}\n"
                   "  - {type: ft_freeze, t_s: 2, duration_s: 0.5}\n")
        self.write("faults/a_fault_free/timeseries.csv", "t_s,ee_pos_err_m\n4,0.002\n6,0.002\n")
        runs = [run("a", "a.yaml", metrics={"post_fault_pos_rms_mm": 3.0}),
                run("a_fault_free", "a.yaml", metrics={}), run("b", "b.yaml", status="FAILED")]
        report = FakeReport(self.dir, runs)
        fault_report.section(report, lambda v: "—" if v is None else f"{v:g}")
        rows = [line for line in report.lines if line.startswith("| `")]
        self.assertEqual(len(rows), 2)
        cells = [c.strip() for c in rows[0].split("|")[1:-1]]
        if fault_report.yaml is not None:
            self.assertEqual(cells[1:3], ["ft_spike, ft_freeze", "1–3"])
        self.assertEqual(cells[11], "3 / 2")  # the twin's RMS from t = 3 + 2 s on
        self.assertTrue(rows[1].startswith("| `b` (FAILED) |"))


if __name__ == "__main__":
    unittest.main()
