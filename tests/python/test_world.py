# World stepped by hand with Controller reproduces mmsim.run bit for bit; bad input is a
# ValueError, never a crash.
import numpy as np
import pytest

import mmsim

Q_COLUMNS = ["q_base_x_m", "q_base_y_m", "q_base_yaw_rad", "q_pan_rad", "q_lift_rad",
             "q_elbow_rad", "q_wrist1_rad", "q_wrist2_rad", "q_wrist3_rad"]
U_COLUMNS = ["u_base_vx_mps", "u_base_vy_mps", "u_base_wz_radps", "u_pan_radps", "u_lift_radps",
             "u_elbow_radps", "u_wrist1_radps", "u_wrist2_radps", "u_wrist3_radps"]


@pytest.fixture(scope="module")
def short(figure8):
    return mmsim.load_scenario(str(figure8), overrides=["duration_s=2"])


def step_by_hand(scenario):
    world = mmsim.World(scenario)
    controller = mmsim.Controller(mmsim.RobotModel.default(), scenario)
    qs, us = [], []
    while not world.done:
        m = world.measure()
        out = controller.update(mmsim.ControllerInput.from_measurement(m, world.reference()))
        assert out.qp_status == "optimal" and out.fallback == "none" and out.qp_solved
        qs.append(world.true_q())
        us.append(out.u)
        world.apply(out.u)
        world.step()
    return np.array(qs), np.array(us), world


def test_world_and_controller_reproduce_run_exactly(short):
    result = mmsim.run(short)
    qs, us, world = step_by_hand(short)
    assert world.tick == result.ticks == 250
    expected_q = np.column_stack([result.timeseries[c] for c in Q_COLUMNS])
    expected_u = np.column_stack([result.timeseries[c] for c in U_COLUMNS])
    assert np.array_equal(qs, expected_q)
    assert np.array_equal(us, expected_u)


def test_reset_repeats_the_run(short):
    world = mmsim.World(short)
    first = [world.measure().q.copy()]
    world.apply(np.full(9, 0.01))
    world.step()
    first.append(world.measure().q.copy())
    world.reset()
    assert world.tick == 0 and world.t == 0.0
    assert np.array_equal(world.measure().q, first[0])


def test_measurement_fields(short):
    m = mmsim.World(short).measure()
    assert m.q.shape == (9,) and m.q.dtype == np.float64
    assert m.wrench.shape == (6,)
    assert np.array_equal(m.base_pose, m.q[:3])


def test_bad_input_is_a_value_error(short):
    world = mmsim.World(short)
    with pytest.raises(ValueError, match=r"u: expected a float64 array of shape \(9,\), got shape \(3,\)"):
        world.apply(np.zeros(3))
    with pytest.raises(ValueError, match="u: .*got dtype int64"):
        world.apply(np.zeros(9, dtype=np.int64))
    with pytest.raises(ValueError, match="u: "):
        world.apply("fast")
    inp = mmsim.ControllerInput()
    with pytest.raises(ValueError, match=r"q: expected a float64 array of shape \(9,\)"):
        inp.q = np.zeros((3, 3))
    with pytest.raises(ValueError, match="desired_quat"):
        inp.desired_quat = np.zeros(4)


# Every part the runner puts between the world and the controller: lidar perception and
# faults on the scan, a mocap jump (the scan is placed at the controller's base estimate), the
# virtual human, the arm's solids (the barrel), moving posts.
EVERY_PART = {
    "lidar_ghosts": ("scenarios/faults/lidar_ghosts.yaml", ["duration_s=6"]),
    "mocap_jump_slalom": ("scenarios/faults/mocap_jump_slalom.yaml", ["duration_s=8"]),
    "command_drop": ("scenarios/faults/command_drop.yaml", ["duration_s=4"]),
    "human": ("scenarios/paper/fig9_admittance_slalom.yaml", ["duration_s=3"]),
    "arm_solids": ("scenarios/paper/fig11_pushing.yaml",
                   ["duration_s=9", "controller.arm_avoidance.enabled=true"]),
    "moving_posts": ("scenarios/moving/crossing.yaml", ["duration_s=5"]),
}


def drive(scenario, policy):
    """Steps a World with policy(world, measurement, reference) -> what apply() takes."""
    world = mmsim.World(scenario)
    while not world.done:
        world.apply(policy(world, world.measure(), world.reference()))
        world.step()
    return world.finish()


@pytest.mark.parametrize("part", sorted(EVERY_PART))
def test_every_scenario_part_reproduces_run_exactly(part):
    from conftest import SOURCE_DIR
    path, overrides = EVERY_PART[part]
    scenario = mmsim.load_scenario(str(SOURCE_DIR / path), overrides=overrides)
    expected = mmsim.run(scenario)
    controller = mmsim.Controller(scenario)

    def ours(world, m, ref):
        assert world.measure().t == m.t  # a second call: the same readings
        return controller.update(mmsim.ControllerInput.from_measurement(m, ref))

    got = drive(scenario, ours)
    assert got.metrics.keys() == expected.metrics.keys()
    for name, value in expected.metrics.items():
        assert got.metrics[name] == value or (np.isnan(value) and np.isnan(got.metrics[name])), name
    assert got.timeseries.keys() == expected.timeseries.keys()
    for column, values in expected.timeseries.items():
        assert np.array_equal(got.timeseries[column], values, equal_nan=True), column


def test_measurement_carries_the_scan_and_the_obstacles():
    from conftest import SOURCE_DIR
    scenario = mmsim.load_scenario(str(SOURCE_DIR / "scenarios/paper/fig8_slalom.yaml"))
    world = mmsim.World(scenario)
    controller = mmsim.Controller(scenario)
    seen = 0
    for _ in range(400):
        m = world.measure()
        seen = max(seen, m.obstacles.shape[0])
        world.apply(controller.update(mmsim.ControllerInput.from_measurement(m, world.reference())))
        world.step()
    scan = m.scan
    assert scan.ranges.shape == scan.angles.shape and scan.ranges.ndim == 1
    finite = scan.ranges[np.isfinite(scan.ranges)]
    assert finite.size > 0 and np.all((finite >= scan.range_min) & (finite <= scan.range_max))
    assert seen > 0 and m.obstacles.shape[1] == 5
    assert np.all(m.obstacles[:, 2] > 0)  # radii
    assert m.stamps[3] <= m.t  # the obstacles' stamp: the scan they came from


def test_a_python_controller_is_scored_like_ours(short):
    # A plain u is recorded as a tick without QP failures, so the metrics compare directly.
    result = drive(short, lambda world, m, ref: np.zeros(9))
    assert result.metrics["qp_failures"] == 0
    ours = mmsim.run(short).metrics["rms_pos_err_mm"]
    assert result.metrics["rms_pos_err_mm"] > 5 * ours  # standing still misses the figure 8
    assert result.ticks == 250
    world = mmsim.World(short)
    world.finish()
    with pytest.raises(ValueError, match="finish"):
        world.step()
    world.reset()
    world.step()
    assert world.tick == 1


def test_stepping_past_the_end_is_refused(figure8):
    world = mmsim.World(mmsim.load_scenario(str(figure8), overrides=["duration_s=0.016"]))
    world.step()
    world.step()
    assert world.done
    with pytest.raises(ValueError, match="ticks are done"):
        world.step()


def test_obstacles_set_from_python_bend_the_command(short):
    controller = mmsim.Controller(short)
    world = mmsim.World(short)
    m, ref = world.measure(), world.reference()
    free = controller.update(mmsim.ControllerInput.from_measurement(m, ref)).u
    inp = mmsim.ControllerInput.from_measurement(m, ref)
    x, y, yaw = m.base_pose
    c, s = np.cos(yaw), np.sin(yaw)
    direction = np.array([[c, -s], [s, c]]) @ free[:2]  # u's base velocity is in the base frame
    direction /= np.linalg.norm(direction)
    # A post ahead of the base, its gap (0.05 m) inside d_s = 0.1 m: the damper (8) must
    # turn the approach into a retreat.
    ahead = np.array([x, y]) + (0.5 + 0.1 + 0.05) * direction
    inp.obstacles = np.array([[ahead[0], ahead[1], 0.1]])
    assert inp.obstacles.shape == (1, 5)
    controller.reset()
    damped = controller.update(inp)
    speed = lambda u: (np.array([[c, -s], [s, c]]) @ u[:2]) @ direction
    assert speed(free) > 0 and speed(damped.u) < 0
    with pytest.raises(ValueError, match=r"obstacles: expected a float64 array of shape \(n, 3\)"):
        inp.obstacles = np.zeros((2, 4))
    with pytest.raises(ValueError, match="radius"):
        inp.obstacles = np.array([[0.0, 0.0, np.nan]])


@pytest.mark.skipif(not mmsim.HAVE_RENDERER, reason="built without the renderer")
def test_render(short):
    image = mmsim.World(short).render("fixed", 64, 48)
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert image.std() > 0
    with pytest.raises(ValueError, match="even"):
        mmsim.World(short).render("fixed", 63, 48)


def test_odd_input_never_crashes(short):
    world = mmsim.World(short)
    world.apply(np.full(9, np.nan))  # the drivers' rule: a non-finite axis stops
    world.step()
    assert np.all(np.isfinite(world.true_q()))
    with pytest.raises(ValueError, match="u: "):
        world.apply(None)
    controller = mmsim.Controller(short)
    out = controller.update(mmsim.ControllerInput())  # t = 0, q = 0, identity target
    assert out.u.shape == (9,) and np.all(np.isfinite(out.u))
    bad = mmsim.ControllerInput()
    bad.q = np.full(9, np.inf)
    out = controller.update(bad)  # a per-tick problem is a status, not an exception
    assert np.all(np.isfinite(out.u))
    assert out.fallback == "zero_command" and not out.qp_solved  # no QP without a finite q
    with pytest.raises(TypeError):
        controller.update("input")


def test_observer_errors_propagate(figure8):
    def observer(t, q, u):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        mmsim.run(mmsim.load_scenario(str(figure8), overrides=["duration_s=0.08"]), observer=observer)
