# The examples in examples/python run (they are short) and say what they should.
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples/python"


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_figure8_plots_its_path(tmp_path):
    out = run_example("figure8.py", tmp_path / "path.png")
    assert "figure8_pose: ok" in out and (tmp_path / "path.png").stat().st_size > 0


def test_resolved_rate_against_ours():
    out = run_example("resolved_rate.py")
    rows = {line.split("  ")[1].strip(): float(line.split("mm")[0].split()[-1])
            for line in out.splitlines()[1:]}
    assert set(rows) == {"ours (QP (4), bounds)", "Python resolved-rate"}
    # Both follow the slow figure 8 within 5 mm (about 1.2 mm and 0.4 mm here).
    assert all(0 < rms < 5 for rms in rows.values()), rows


def test_parameter_scan():
    out = run_example("parameter_scan.py")
    assert len(out.strip().splitlines()) == 5
