# The library pieces: the model and its kinematics against finite differences, the QP solver
# against its KKT conditions, the trajectories; shapes and errors.
import numpy as np
import pytest

import mmsim

Q0 = np.array([0.1, -0.2, 0.3, 0.0, -0.75, -1.8, 0.0, -0.8, 1.57])


@pytest.fixture(scope="module")
def model():
    return mmsim.RobotModel.default()


def test_model(model):
    assert model.ee_frame == "tool_tip"
    assert len(model.joint_names) == 9
    assert model.lower_limits.shape == (9,) and np.all(model.lower_limits < model.upper_limits)
    with pytest.raises(Exception, match="frame"):
        mmsim.RobotModel.from_urdf(model.source, "no_such_frame")


def test_jacobian_against_finite_differences(model):
    J = mmsim.jacobian(model, Q0)
    assert J.shape == (6, 9) and J.dtype == np.float64
    h = 1e-6
    for i in range(9):
        dq = np.zeros(9)
        dq[i] = h
        p_plus, _ = mmsim.ee_pose(model, Q0 + dq)
        p_minus, _ = mmsim.ee_pose(model, Q0 - dq)
        np.testing.assert_allclose((p_plus - p_minus) / (2 * h), J[:3, i], atol=1e-7)


def test_manipulability_gradient_against_finite_differences(model):
    m, grad = mmsim.manipulability_gradient(model, Q0)
    assert m == pytest.approx(mmsim.manipulability(model, Q0), rel=1e-12)
    h = 1e-6
    for i in range(9):
        dq = np.zeros(9)
        dq[i] = h
        fd = (mmsim.manipulability(model, Q0 + dq) - mmsim.manipulability(model, Q0 - dq)) / (2 * h)
        assert grad[i] == pytest.approx(fd, abs=1e-7)


def test_pose_and_input_map(model):
    p, quat = mmsim.ee_pose(model, Q0)
    assert p.shape == (3,) and quat.shape == (4,)
    assert np.linalg.norm(quat) == pytest.approx(1.0)
    B = mmsim.input_map(0.3)
    assert B.shape == (9, 9)
    assert B[0, 0] == pytest.approx(np.cos(0.3))


def test_qp_kkt():
    rng = np.random.default_rng(3)
    n = 9
    M = rng.standard_normal((n, n))
    H = M @ M.T + n * np.eye(n)
    g = rng.standard_normal(n)
    A = rng.standard_normal((4, n))
    b = rng.standard_normal(4)
    C = rng.standard_normal((1, n))
    d = np.array([0.2])
    lo, hi = -0.5 * np.ones(n), 0.5 * np.ones(n)
    s = mmsim.solve(H, g, A, b, C, d, lo, hi)
    assert s.status == "optimal"
    x = s.x
    assert np.all(A @ x <= b + 1e-9) and np.allclose(C @ x, d)
    assert np.all(x >= lo - 1e-9) and np.all(x <= hi + 1e-9)
    assert s.y_in.shape == (4,) and s.y_eq.shape == (1,)
    # Unconstrained: the Newton step.
    free = mmsim.solve(H, g)
    np.testing.assert_allclose(free.x, np.linalg.solve(H, -g), atol=1e-10)


def test_qp_infeasible_is_a_status():
    s = mmsim.solve(np.eye(2), np.zeros(2), lo=np.array([1.0, 0.0]), hi=np.array([0.0, 1.0]))
    assert s.status in ("infeasible", "bad_input")


def test_qp_shapes():
    with pytest.raises(ValueError, match=r"H: expected a float64 array of shape \(3, 3\)"):
        mmsim.solve(np.eye(2), np.zeros(3))
    with pytest.raises(ValueError, match="A and b go together"):
        mmsim.solve(np.eye(2), np.zeros(2), A=np.eye(2))
    with pytest.raises(ValueError, match=r"b: expected a float64 array of shape \(2,\)"):
        mmsim.solve(np.eye(2), np.zeros(2), A=np.eye(2), b=np.zeros(3))
    with pytest.raises(ValueError, match="dtype"):
        mmsim.solve(np.eye(2, dtype=np.float32), np.zeros(2))


def test_trajectory(model, figure8):
    s = mmsim.load_scenario(str(figure8))
    traj = mmsim.Trajectory.from_scenario(s)
    assert traj.type == "figure8"
    start = traj.evaluate(0.0)
    world = mmsim.World(s)
    assert np.array_equal(start.p, world.reference().p)
    np.testing.assert_allclose(start.p, world.true_ee_pose()[0], atol=0.02)
    line = mmsim.Trajectory("line", 10.0, np.zeros(3))
    end = line.evaluate(10.0)
    np.testing.assert_allclose(end.p, [3.0, 0.0, 0.0], atol=1e-12)
    assert end.twist.shape == (6,) and end.quat.shape == (4,)
    with pytest.raises(ValueError, match="type"):
        mmsim.Trajectory("zigzag", 10.0, np.zeros(3))
    with pytest.raises(ValueError, match="start_p"):
        mmsim.Trajectory("line", 10.0, np.zeros(2))


def test_data_dir_is_the_source_tree_in_a_build():
    from conftest import SOURCE_DIR
    import pathlib
    assert pathlib.Path(mmsim.data_dir()).resolve() == SOURCE_DIR.resolve()
    assert mmsim.__version__.count(".") == 2
