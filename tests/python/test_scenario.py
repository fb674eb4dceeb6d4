# mmsim.load_scenario / mmsim.run against the command line: the same metrics and timeseries to
# the last printed digit, the same error text.
import csv
import subprocess

import numpy as np
import pytest

import mmsim

SHORT = ["duration_s=4"]  # 500 ticks: enough to compare, quick enough for ctest


def cli_run(cli, path, overrides, out_dir):
    sets = [a for o in overrides for a in ("--set", o)]
    subprocess.run([str(cli), "run", str(path), "--out", str(out_dir), "--no-progress", *sets],
                   check=True, capture_output=True, text=True)
    (run_dir,) = [p for p in out_dir.iterdir() if p.is_dir()]
    return run_dir


def test_load_attributes_and_yaml_round_trip(figure8):
    s = mmsim.load_scenario(str(figure8), overrides=["seed=7"])
    assert s.name == "figure8_pose"
    assert s.seed == 7
    assert s.duration_s == 30.0
    again = mmsim.load_scenario_string(s.to_yaml(), "round_trip")
    def body(text):  # without the header comment, which names the source
        return [line for line in text.splitlines() if not line.startswith("#")]
    assert body(again.to_yaml()) == body(s.to_yaml())
    assert s.timeseries_columns()[0] == "t_s"


def test_run_matches_cli_to_the_last_digit(figure8, mmsim_cli, tmp_path):
    run_dir = cli_run(mmsim_cli, figure8, SHORT, tmp_path)
    result = mmsim.run(mmsim.load_scenario(str(figure8), overrides=SHORT))
    assert result.status == "ok"
    assert result.ticks == 500
    with open(run_dir / "metrics.csv") as f:
        rows = list(csv.reader(f))
    cli_metrics = dict(zip(rows[0], rows[1])) if len(rows) == 2 else dict(rows[1:])
    assert list(cli_metrics) == list(result.metrics)
    for name, value in result.metrics.items():
        assert "%.9g" % value == cli_metrics[name], name
    with open(run_dir / "timeseries.csv") as f:
        reader = csv.reader(f)
        header = next(reader)
        table = list(reader)
    assert header == list(result.timeseries)
    for j, name in enumerate(header):
        column = result.timeseries[name]
        assert column.dtype == np.float64 and column.shape == (len(table),)
        assert ["%.9g" % v for v in column] == [row[j] for row in table], name


def test_observer_sees_every_tick(figure8):
    seen = []
    result = mmsim.run(mmsim.load_scenario(str(figure8), overrides=["duration_s=0.08"]),
                       observer=lambda t, q, u: seen.append((t, q.shape, u.shape)))
    assert len(seen) == result.ticks == 10
    assert seen[0] == (0.0, (9,), (9,))


def test_scenario_error_has_the_cli_message(mmsim_cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("controller:\n  Q: 100\n  gian: 3\n")
    cli = subprocess.run([str(mmsim_cli), "run", str(bad), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert cli.returncode != 0
    with pytest.raises(mmsim.ScenarioError) as error:
        mmsim.load_scenario(str(bad))
    assert str(error.value) == cli.stderr.strip()
    assert f"{bad}:3" in str(error.value) and "gian" in str(error.value)
    assert isinstance(error.value, ValueError)


def test_bad_override_and_missing_file(figure8):
    with pytest.raises(mmsim.ScenarioError, match="duration_s"):
        mmsim.load_scenario(str(figure8), overrides=["duration_s=-1"])
    with pytest.raises(Exception):
        mmsim.load_scenario("/nonexistent/scenario.yaml")


def test_run_releases_the_gil(figure8):
    # While a run is under way in another thread, this thread keeps running Python. With the
    # GIL held, it would stand still for the whole run: its longest pause would be the run's
    # wall time. Released, its pauses are the scheduler's (milliseconds).
    import threading
    import time
    scenario = mmsim.load_scenario(str(figure8), overrides=["duration_s=120"])  # ~0.5 s wall
    results = []
    worker = threading.Thread(target=lambda: results.append(mmsim.run(scenario)))
    worker.start()
    last = time.perf_counter()
    longest = 0.0
    while worker.is_alive():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
    worker.join()
    assert results and results[0].ticks == 15000
    assert longest < 0.5 * results[0].wall_time_s, (longest, results[0].wall_time_s)


def test_status_tells_a_watchdog_stop_from_a_solver_failure():
    from conftest import SOURCE_DIR
    paper = SOURCE_DIR / "scenarios/paper"
    # A 3 s mocap dropout while pressing on the table: the watchdog brakes, no QP is asked.
    dropout = mmsim.run(mmsim.load_scenario(
        str(paper / "fig6_force_regulation.yaml"),
        overrides=["duration_s=16", "faults=[{type: mocap_dropout, t_s: 12, duration_s: 3}]"]))
    assert dropout.status == "watchdog_stop"
    assert dropout.qp_failures == 0 and dropout.metrics["qp_failures"] == 0
    assert dropout.watchdog_stops == dropout.metrics["watchdog_stop_ticks"]
    assert abs(dropout.watchdog_stops - (3.0 - 0.05) / 0.008) <= 1
    # One active-set change per solve cannot meet the slalom's obstacle rows: the solver fails.
    starved = mmsim.run(mmsim.load_scenario(
        str(paper / "fig8_slalom.yaml"),
        overrides=["duration_s=6", "controller.qp.max_iterations=1",
                   "controller.qp.warm_start=false"]))
    assert starved.status == "qp_failures"
    assert starved.qp_failures > 0 and starved.watchdog_stops == 0
