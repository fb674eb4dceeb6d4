"""tools/robot_report.py on hand-written runs: one row per robot, the UR10 first, a robot
without force runs shows —."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import robot_report  # noqa: E402


def fmt(v):
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:g}"


class Report:
    def __init__(self, runs):
        self.runs = runs
        self.lines = []

    def w(self, text=""):
        self.lines.append(text)


def run(scenario, metrics, group="robots"):
    return {"group": group, "scenario": scenario, "metrics": metrics}


class RobotReportTest(unittest.TestCase):
    def test_rows_per_robot_with_the_ur10_first(self):
        report = Report([
            run("panda_ridgeback/line_position.yaml", {"rms_pos_err_mm": 1.2}),
            run("ur10_ridgeback/line_position.yaml", {"rms_pos_err_mm": 1.1}),
            run("ur10_ridgeback/fig6_force_regulation.yaml",
                {"step0_ss_err_N": -0.1, "step1_ss_err_N": 0.3}),
            run("table1/line_position.yaml", {"rms_pos_err_mm": 9.0}, group="table"),
        ])
        robot_report.section(report, fmt)
        rows = [l for l in report.lines if l.startswith("| `")]
        self.assertEqual(len(rows), 2)
        self.assertTrue(rows[0].startswith("| `ur10_ridgeback` | 1.1 |"))
        self.assertIn("| 0.2 |", rows[0])  # mean |ss error| of the two steps
        self.assertTrue(rows[1].startswith("| `panda_ridgeback` | 1.2 |"))
        self.assertTrue(rows[1].endswith("| — |"))

    def test_no_robot_runs_no_section(self):
        report = Report([run("table1/line_position.yaml", {"rms_pos_err_mm": 1.0}, "table")])
        robot_report.section(report, fmt)
        self.assertEqual(report.lines, [])


if __name__ == "__main__":
    unittest.main()
