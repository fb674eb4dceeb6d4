#!/usr/bin/env python3
"""Unit checks of tools/mmsim_results.py (standard library only: unittest, no pytest).

Usage: /usr/bin/python3 tools/mmsim_results_test.py   (exit status 0 when every check passes)
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mmsim_results  # noqa: E402
from mmsim_results import ResultsError  # noqa: E402


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mmsim_results_test_")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, rel, text):
        path = os.path.join(self.dir, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", newline="") as f:
            f.write(text)
        return path


class ReadMetricsTest(TempDirTest):
    def test_reads_names_and_values_in_order(self):
        path = self.write("run/metrics.csv", "rms_pos_err_mm,ticks,x\n1.5,3750,nan\n")
        m = mmsim_results.read_metrics(path)
        self.assertEqual(list(m), ["rms_pos_err_mm", "ticks", "x"])
        self.assertEqual(m["rms_pos_err_mm"], 1.5)
        self.assertEqual(m["ticks"], 3750.0)
        self.assertTrue(math.isnan(m["x"]))

    def test_missing_file_is_none(self):
        self.assertIsNone(mmsim_results.read_metrics(os.path.join(self.dir, "no/metrics.csv")))

    def test_header_without_values_names_the_file(self):
        path = self.write("run/metrics.csv", "a,b\n")
        with self.assertRaisesRegex(ResultsError, "metrics.csv: expected a header row and one"):
            mmsim_results.read_metrics(path)

    def test_more_names_than_values_is_an_error(self):
        path = self.write("run/metrics.csv", "a,b\n1\n")
        with self.assertRaises(ResultsError):
            mmsim_results.read_metrics(path)

    def test_two_value_rows_is_an_error(self):
        path = self.write("run/metrics.csv", "a\n1\n2\n")
        with self.assertRaises(ResultsError):
            mmsim_results.read_metrics(path)

    def test_text_value_names_line_and_column(self):
        path = self.write("run/metrics.csv", "a,b\n1,oops\n")
        with self.assertRaisesRegex(ResultsError, r"metrics.csv:2: column 'b': expected a "
                                                  r"number, found 'oops'"):
            mmsim_results.read_metrics(path)


class ReadTimeseriesTest(TempDirTest):
    def test_reads_header_and_rows(self):
        path = self.write("run/timeseries.csv", "t_s,fz_N\n0,-1.5\n0.008,-2\n\n")
        header, rows = mmsim_results.read_timeseries(path)
        self.assertEqual(header, ["t_s", "fz_N"])
        self.assertEqual(rows, [[0.0, -1.5], [0.008, -2.0]])

    def test_header_only_gives_no_rows(self):
        path = self.write("run/timeseries.csv", "t_s,fz_N\n")
        self.assertEqual(mmsim_results.read_timeseries(path), (["t_s", "fz_N"], []))

    def test_missing_file_is_none(self):
        self.assertIsNone(mmsim_results.read_timeseries(os.path.join(self.dir, "t.csv")))

    def test_empty_file_is_an_error(self):
        path = self.write("run/timeseries.csv", "")
        with self.assertRaisesRegex(ResultsError, "timeseries.csv: empty"):
            mmsim_results.read_timeseries(path)

    def test_short_row_names_its_line(self):
        path = self.write("run/timeseries.csv", "t_s,fz_N\n0,1\n0.008\n")
        with self.assertRaisesRegex(ResultsError, r"timeseries.csv:3: 1 values for 2 columns"):
            mmsim_results.read_timeseries(path)

    def test_text_value_names_line_and_column(self):
        path = self.write("run/timeseries.csv", "t_s,fz_N\n0,1\n0.008,x\n")
        with self.assertRaisesRegex(ResultsError, r"timeseries.csv:3: column 'fz_N'"):
            mmsim_results.read_timeseries(path)


class ReadTableTest(TempDirTest):
    RUNS = ('name,group,status,error\n"a,b",figure,ok,""\nc,table,failed,"bad: x"\n')

    def test_rows_are_dicts_of_strings_with_quoted_cells(self):
        rows = mmsim_results.read_table(self.write("runs.csv", self.RUNS))
        self.assertEqual(rows, [
            {"name": "a,b", "group": "figure", "status": "ok", "error": ""},
            {"name": "c", "group": "table", "status": "failed", "error": "bad: x"},
        ])

    def test_required_columns_present(self):
        rows = mmsim_results.read_table(self.write("runs.csv", self.RUNS), ["name", "status"])
        self.assertEqual(len(rows), 2)

    def test_missing_required_column_names_it(self):
        path = self.write("runs.csv", self.RUNS)
        with self.assertRaisesRegex(ResultsError, r"runs.csv:1: no column seed, run_dir "
                                                  r"\(the header has name, group"):
            mmsim_results.read_table(path, ["name", "seed", "run_dir"])

    def test_row_with_extra_cell_names_its_line(self):
        path = self.write("sweep.csv", "a,b\n1,2\n3,4,5\n")
        with self.assertRaisesRegex(ResultsError, r"sweep.csv:3: 3 cells for 2 columns"):
            mmsim_results.read_table(path)

    def test_missing_file_is_none(self):
        self.assertIsNone(mmsim_results.read_table(os.path.join(self.dir, "runs.csv")))

    def test_empty_file_is_an_error(self):
        with self.assertRaisesRegex(ResultsError, "suite_summary.csv: empty"):
            mmsim_results.read_table(self.write("suite_summary.csv", ""))


class ResultsDirTest(TempDirTest):
    def test_runs_in_name_order_without_folders_lacking_metrics(self):
        self.write("seed1/b/metrics.csv", "m\n2\n")
        self.write("seed1/a/metrics.csv", "m\n1\n")
        self.write("seed1/c/timeseries.csv", "t_s\n0\n")
        got = mmsim_results.read_results_dir(os.path.join(self.dir, "seed1"))
        self.assertEqual(list(got.items()), [("a", {"m": 1.0}), ("b", {"m": 2.0})])

    def test_missing_folder_is_an_error(self):
        with self.assertRaisesRegex(ResultsError, "no such folder: .*nowhere"):
            mmsim_results.read_results_dir(os.path.join(self.dir, "nowhere"))

    def test_mean_over_the_folders_that_have_the_run(self):
        self.write("seed1/line/metrics.csv", "e,f\n1,10\n")
        self.write("seed2/line/metrics.csv", "e,f\n2,30\n")
        self.write("seed2/sine/metrics.csv", "e\n5\n")
        dirs = [os.path.join(self.dir, "seed1"), os.path.join(self.dir, "seed2")]
        means, counts = mmsim_results.mean_metrics(dirs)
        self.assertEqual(means, {"line": {"e": 1.5, "f": 20.0}, "sine": {"e": 5.0}})
        self.assertEqual(counts, {"line": 2, "sine": 1})

    def test_a_malformed_run_stops_the_mean(self):
        self.write("seed1/line/metrics.csv", "e\n")
        with self.assertRaisesRegex(ResultsError, "line/metrics.csv"):
            mmsim_results.mean_metrics([os.path.join(self.dir, "seed1")])


class InstalledLayoutTest(TempDirTest):
    """The tools find mmsim_results beside themselves, from any working folder (as when
    installed under a prefix)."""

    def test_paper_tables_runs_from_a_copied_tools_folder(self):
        tools = os.path.join(self.dir, "prefix", "share", "mmsim", "tools")
        os.makedirs(tools)
        for name in ("mmsim_results.py", "paper_tables.py"):
            shutil.copy(os.path.join(HERE, name), tools)
        self.write("results/line_position/metrics.csv",
                   "rms_pos_err_mm,rms_ori_err_rad,mean_effort\n1.25,0.5,0.1\n")
        p = subprocess.run([sys.executable, os.path.join(tools, "paper_tables.py"), "results"],
                           cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        line = next(s for s in p.stdout.splitlines() if s.startswith("line "))
        self.assertIn("1.25", line)
        self.assertIn("0.500", line)

    def test_paper_tables_reports_a_malformed_file(self):
        self.write("results/line_position/metrics.csv", "a,b\n1,x\n")
        p = subprocess.run([sys.executable, os.path.join(HERE, "paper_tables.py"), "results"],
                           cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn("paper_tables: results/line_position/metrics.csv:2: column 'b'", p.stderr)


if __name__ == "__main__":
    unittest.main()
