#!/usr/bin/env python3
"""Unit checks of tools/compare_outputs.py's verdicts (standard library only).

Usage: /usr/bin/python3 tools/compare_outputs_test.py   (exit status 0 when every check passes)
"""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_outputs  # noqa: E402


class CompareFileTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="compare_outputs_test_")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_same_bytes_are_identical(self):
        a = self.write("a.csv", "t_s,x_m\n0,1.5\n")
        b = self.write("b.csv", "t_s,x_m\n0,1.5\n")
        self.assertEqual(compare_outputs.compare_file(a, b), ("identical", ""))

    def test_a_moved_number_differs_and_names_its_line(self):
        a = self.write("a.csv", "t_s,x_m\n0,1.5\n0.008,1.6\n")
        b = self.write("b.csv", "t_s,x_m\n0,1.5\n0.008,1.7\n")
        verdict, detail = compare_outputs.compare_file(a, b)
        self.assertEqual(verdict, "differs")
        self.assertIn("line 3", detail)

    def test_an_added_column_alone_is_told_apart(self):
        a = self.write("a.csv", "t_s,x_m\n0,1.5\n")
        b = self.write("b.csv", "t_s,x_m,y_m\n0,1.5,2\n")
        verdict, detail = compare_outputs.compare_file(a, b)
        self.assertEqual(verdict, "columns")
        self.assertIn("added ['y_m']", detail)

    def test_an_added_column_beside_a_moved_number_differs(self):
        a = self.write("a.csv", "t_s,x_m\n0,1.5\n")
        b = self.write("b.csv", "t_s,x_m,y_m\n0,1.4,2\n")
        verdict, detail = compare_outputs.compare_file(a, b)
        self.assertEqual(verdict, "differs")
        self.assertIn("column 'x_m': 1.5 against 1.4", detail)

    def test_a_file_on_one_side_only_is_missing(self):
        a = self.write("a.csv", "t_s\n0\n")
        verdict, detail = compare_outputs.compare_file(a, os.path.join(self.dir, "none.csv"))
        self.assertEqual((verdict, detail), ("missing", "only in the base run"))


class ScenarioFilesTest(unittest.TestCase):
    def test_studies_are_apart_and_plans_left_out(self):
        tree = tempfile.mkdtemp(prefix="compare_outputs_tree_")
        try:
            for rel in ("paper/a.yaml", "paper/reproduce.yaml", "studies/s.yaml",
                        "paper/notes.txt"):
                path = os.path.join(tree, "scenarios", rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                open(path, "w").close()
            self.assertEqual(compare_outputs.scenario_files(tree),
                             (["paper/a.yaml"], ["studies/s.yaml"]))
        finally:
            shutil.rmtree(tree)


if __name__ == "__main__":
    unittest.main()
