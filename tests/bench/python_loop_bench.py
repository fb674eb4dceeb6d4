#!/usr/bin/python3
"""The step-by-step loop from Python against the C++ runner, on Table I's Figure 8 (30 s).

Python: World.measure / Controller.update / World.apply / World.step each 8 ms tick.
C++:    mmsim.run (the scenario layer's Experiment loop, GIL released, no files written).
Prints wall time per simulated second for both, the median of REPEATS runs each.

  PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_loop_bench.py [REPEATS]
"""
import pathlib
import statistics
import sys
import time

import mmsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
REPEATS = int(sys.argv[1]) if len(sys.argv) > 1 else 3
scenario = mmsim.load_scenario(str(ROOT / "scenarios/paper/table1/figure8_pose.yaml"))
model = mmsim.RobotModel.default()


def python_loop():
    world = mmsim.World(scenario)
    controller = mmsim.Controller(model, scenario)
    from_measurement = mmsim.ControllerInput.from_measurement
    start = time.perf_counter()
    while not world.done:
        out = controller.update(from_measurement(world.measure(), world.reference()))
        world.apply(out.u)
        world.step()
    return time.perf_counter() - start


def cpp_runner():
    start = time.perf_counter()
    mmsim.run(scenario)
    return time.perf_counter() - start


py_s = statistics.median(python_loop() for _ in range(REPEATS))
cpp_s = statistics.median(cpp_runner() for _ in range(REPEATS))
sim_s = scenario.duration_s
print(f"Figure 8, {sim_s:.0f} s simulated, median of {REPEATS}:")
print(f"  C++ runner (mmsim.run): {1e3 * cpp_s / sim_s:7.2f} ms wall per simulated s")
print(f"  Python step loop:       {1e3 * py_s / sim_s:7.2f} ms wall per simulated s")
print(f"  ratio Python / C++:     {py_s / cpp_s:7.2f} (target <= 1.5)")
