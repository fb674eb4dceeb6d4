# RobotModel.from_robot: the controller's model of a shipped robot from its robot file, and
# the kinematics' arrays at that robot's sizes (n_q, n_u), not the default robot's 9.
import numpy as np
import pytest

import mmsim


def random_q(model, seed):
    """A configuration inside the arm's joint limits, the base within 1 m of the origin (its
    limits are +-1000 m: a point that far would cost the finite differences 3 digits)."""
    rng = np.random.default_rng(seed)
    lo, hi = model.lower_limits.copy(), model.upper_limits.copy()
    lo[:3], hi[:3] = [-1.0, -1.0, -np.pi], [1.0, 1.0, np.pi]
    return lo + (hi - lo) * rng.uniform(0.1, 0.9, model.n_q)


def check_jacobian(model, q):
    J = mmsim.jacobian(model, q)
    assert J.shape == (6, model.n_q) and J.dtype == np.float64
    h = 1e-6
    for i in range(model.n_q):
        dq = np.zeros(model.n_q)
        dq[i] = h
        p_plus, _ = mmsim.ee_pose(model, q + dq)
        p_minus, _ = mmsim.ee_pose(model, q - dq)
        np.testing.assert_allclose((p_plus - p_minus) / (2 * h), J[:3, i], atol=1e-7)


def check_manipulability_gradient(model, q):
    m, grad = mmsim.manipulability_gradient(model, q)
    assert grad.shape == (model.n_q,)
    assert m == pytest.approx(mmsim.manipulability(model, q), rel=1e-12)
    h = 1e-6
    for i in range(model.n_q):
        dq = np.zeros(model.n_q)
        dq[i] = h
        fd = (mmsim.manipulability(model, q + dq) - mmsim.manipulability(model, q - dq)) / (2 * h)
        assert grad[i] == pytest.approx(fd, abs=1e-7)


def test_panda_has_seven_joints_on_an_omni_base():
    model = mmsim.RobotModel.from_robot("panda_ridgeback")
    assert (model.n_q, model.n_u, model.n_arm) == (10, 10, 7)
    assert model.ee_frame == "tool_tip"
    assert len(model.joint_names) == 10
    assert model.joint_names[3:] == [f"panda_joint{i}" for i in range(1, 8)]
    assert model.lower_limits.shape == (10,) and model.upper_limits.shape == (10,)
    assert np.all(model.lower_limits[3:] < model.upper_limits[3:])
    for seed in range(3):
        q = random_q(model, seed)
        check_jacobian(model, q)
        check_manipulability_gradient(model, q)
    yaw = 0.4
    B = mmsim.input_map(model, yaw)
    assert B.shape == (10, 10)
    # (1): the base's inputs in the base frame rotate into the world's; the arm's pass through.
    c, s = np.cos(yaw), np.sin(yaw)
    np.testing.assert_allclose(B[:3, :3], [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-15)
    np.testing.assert_array_equal(B[3:, 3:], np.eye(7))
    with pytest.raises(ValueError, match=r"q: expected a float64 array of shape \(10,\)"):
        mmsim.ee_pose(model, np.zeros(9))


def test_husky_is_a_differential_drive():
    model = mmsim.RobotModel.from_robot("ur5e_husky")
    assert (model.n_q, model.n_u, model.n_arm) == (9, 8, 6)
    for seed in range(3):
        q = random_q(model, seed)
        check_jacobian(model, q)
        check_manipulability_gradient(model, q)
    yaw = -0.7
    B = mmsim.input_map(model, yaw)
    assert B.shape == (9, 8)
    # (v, omega): no sideways input, so the base moves along its heading only.
    np.testing.assert_allclose(B[:3, :2], [[np.cos(yaw), 0], [np.sin(yaw), 0], [0, 1]],
                               atol=1e-15)
    np.testing.assert_array_equal(B[3:, 2:], np.eye(6))


def test_the_input_takes_the_robots_size():
    model = mmsim.RobotModel.from_robot("panda_ridgeback")
    x = mmsim.ControllerInput(model)
    assert x.q.shape == (10,)
    x.q = np.arange(10.0)
    np.testing.assert_array_equal(x.q, np.arange(10.0))
    with pytest.raises(ValueError, match=r"q: expected a float64 array of shape \(10,\)"):
        x.q = np.zeros(9)
    assert mmsim.ControllerInput().q.shape == (9,)


def test_the_default_robot_from_its_robot_file_is_the_default_model():
    model = mmsim.RobotModel.from_robot("ur10_ridgeback")
    default = mmsim.RobotModel.default()
    assert model.joint_names == default.joint_names
    q = random_q(model, 7)
    np.testing.assert_allclose(mmsim.ee_pose(model, q)[0], mmsim.ee_pose(default, q)[0],
                               atol=1e-12)
    np.testing.assert_allclose(mmsim.jacobian(model, q), mmsim.jacobian(default, q), atol=1e-12)


def test_an_unknown_robot_lists_the_shipped_ones():
    with pytest.raises(mmsim.ScenarioError, match="panda_ridgeback"):
        mmsim.RobotModel.from_robot("no_such_robot")


@pytest.mark.parametrize("name, home", [("panda_ridgeback", [0.0, 0.5, 0.0, -1.4, 0.0, 3.4708, 0.7854]),
                                        ("ur5e_husky", None)])
def test_the_controller_runs_at_the_robots_size(name, home):
    model = mmsim.RobotModel.from_robot(name)
    c = mmsim.Controller(model)
    x = mmsim.ControllerInput(model)
    q = np.zeros(model.n_q)
    q[3:] = home if home is not None else [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]
    x.q = q
    p, quat = mmsim.ee_pose(model, q)
    x.desired_p = p + np.array([0.02, 0.0, 0.0])
    x.desired_quat = quat
    out = c.update(x)
    assert out.qp_status == "optimal"
    assert out.u.shape == (model.n_u,)
    # The command moves the EE towards the target: qdot = B u, v = J qdot.
    v = mmsim.jacobian(model, q) @ mmsim.input_map(model, q[2]) @ out.u
    assert v[0] > 0 and abs(v[0]) > 10 * np.linalg.norm(v[1:3])
    other = mmsim.RobotModel.from_robot("ur5e_husky" if model.n_q == 10 else "panda_ridgeback")
    with pytest.raises(ValueError, match="n_q"):
        c.update(mmsim.ControllerInput(other))
