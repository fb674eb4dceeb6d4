#!/usr/bin/env python3
"""Lock-step throughput of the ROS bridge over loopback: mmsim ros sim + mmsim ros controller
(the C++ node) on one scenario, against a rosmaster of its own on a free port.

Prints ticks per wall second, the real-time factor, the per-tick round trip (sim publishes ->
answer in), and with --bag the bag's size per simulated second; `mmsim run` of the same
scenario alongside, for the controller's own cost.

  python3 tests/ros/lockstep_bench.py [--mmsim build/mmsim] [--scenario FILE] [--repeat N]
"""
import argparse
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_port(port, proc, timeout_s=30.0):
    end = time.time() + timeout_s
    while time.time() < end and proc.poll() is None:
        try:
            socket.create_connection(("127.0.0.1", port), 0.2).close()
            return True
        except OSError:
            time.sleep(0.05)
    return False


def one_run(mmsim, scenario, env, tmp, bag):
    out = os.path.join(tmp, "out")
    sim_cmd = [mmsim, "ros", "sim", scenario, "--out", out]
    if bag:
        sim_cmd += ["--bag", os.path.join(tmp, "run.bag")]
    sim = subprocess.Popen(sim_cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
    ctl = subprocess.Popen([mmsim, "ros", "controller", scenario], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        sim_out, sim_err = sim.communicate(timeout=600)
        ctl.wait(timeout=60)
    finally:
        for p in (sim, ctl):
            if p.poll() is None:
                p.kill()
                p.wait()
    if sim.returncode != 0:
        sys.exit(f"mmsim ros sim failed ({sim.returncode}):\n{sim_out}\n{sim_err}")
    m = re.search(r"([\d.]+) s simulated in ([\d.]+) s wall.*?(\d+) ticks", sim_out)
    rt = re.search(r"round trip ([\d.]+) ms mean, ([\d.]+) ms max", sim_out)
    sim_s, wall_s, ticks = float(m.group(1)), float(m.group(2)), int(m.group(3))
    bag_bytes = os.path.getsize(os.path.join(tmp, "run.bag")) if bag else 0
    return sim_s, wall_s, ticks, float(rt.group(1)), float(rt.group(2)), bag_bytes


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mmsim", default=os.path.join(ROOT, "build", "mmsim"))
    ap.add_argument("--scenario",
                    default=os.path.join(ROOT, "scenarios/paper/table1/figure8_pose.yaml"))
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    mmsim = os.path.abspath(args.mmsim)
    tmp = tempfile.mkdtemp(prefix="mm_ros_bench_")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1",
               ROS_HOME=os.path.join(tmp, "home"), ROS_LOG_DIR=os.path.join(tmp, "log"))
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        if not wait_port(port, master):
            master.kill()
            sys.exit("rosmaster did not start:\n" + master.communicate()[0])
        print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
        t0 = time.time()
        subprocess.run([mmsim, "run", args.scenario, "--out", os.path.join(tmp, "run"),
                        "--no-progress"], check=True, stdout=subprocess.DEVNULL)
        print(f"mmsim run (no ROS): {time.time() - t0:.2f} s wall, process start included")
        for bag in [False] * args.repeat + [True]:
            sim_s, wall_s, ticks, rt_mean, rt_max, bag_bytes = one_run(mmsim, args.scenario, env,
                                                                       tmp, bag)
            line = (f"lock-step{' + bag' if bag else ''}: {ticks} ticks in {wall_s:.2f} s wall "
                    f"= {ticks / wall_s:.0f} ticks/s ({sim_s / wall_s:.1f}x real time); "
                    f"round trip {rt_mean:.3f} ms mean, {rt_max:.2f} ms max")
            if bag:
                line += f"; bag {bag_bytes / sim_s / 1e3:.1f} kB per simulated second"
            print(line)
        print(f"load average after: {os.getloadavg()[0]:.2f}")
    finally:
        master.kill()
        master.wait()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
