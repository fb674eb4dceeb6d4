#!/usr/bin/python3
"""A plain resolved-rate controller written in Python drives the World for 10 s, beside ours.

  u = pinv(J B) (V_d + K [p_d - p; orientation error]), clipped to the velocity bounds.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/resolved_rate.py
"""
import pathlib

import numpy as np

import mmsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
scenario = mmsim.load_scenario(str(ROOT / "scenarios/paper/table1/figure8_pose.yaml"),
                               overrides=["duration_s=10"])
model = mmsim.RobotModel.default()
U_MAX = np.array([1.0, 1.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0])  # rad/s, m/s: generous clip
K = 1.0  # 1/s, the same gain as the pose task's Kp = I6


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def resolved_rate(m, ref):
    p, quat = mmsim.ee_pose(model, m.q)
    dq = quat_mul(ref.quat, quat * np.array([1, -1, -1, -1]))  # q_d q^-1, as (5)
    ori = dq[1:] if dq[0] >= 0 else -dq[1:]
    V = ref.twist + K * np.concatenate([ref.p - p, ori])
    JB = mmsim.jacobian(model, m.q) @ mmsim.input_map(m.q[2])
    return np.clip(np.linalg.pinv(JB) @ V, -U_MAX, U_MAX)


def drive(policy):
    """Runs the scenario under policy(m, ref) -> u; scored by the metrics of `mmsim run`."""
    world = mmsim.World(scenario)
    effort = []
    while not world.done:
        u = policy(world.measure(), world.reference())
        world.apply(u)
        effort.append(np.linalg.norm(u))
        world.step()
    metrics = world.finish().metrics
    return metrics["rms_pos_err_mm"], metrics["rms_ori_err_rad"], np.mean(effort)


ours = mmsim.Controller(model, scenario)
results = {
    "ours (QP (4), bounds)": drive(
        lambda m, ref: ours.update(mmsim.ControllerInput.from_measurement(m, ref)).u),
    "Python resolved-rate": drive(resolved_rate),
}
print("10 s of the Figure 8:    RMS EE position error   RMS orientation error   mean ||u||")
for name, (rms_mm, rms_rad, effort) in results.items():
    print(f"  {name:22s} {rms_mm:10.2f} mm {rms_rad:16.4f} rad {effort:16.3f}")
