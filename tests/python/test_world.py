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
        assert out.qp_status == "optimal" and out.fallback == "none"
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


def test_unsupported_scenario_parts_are_refused(figure8):
    with pytest.raises(ValueError, match="virtual human"):
        mmsim.World(mmsim.load_scenario(str(figure8), overrides=["human.enabled=true"]))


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
    with pytest.raises(TypeError):
        controller.update("input")


def test_observer_errors_propagate(figure8):
    def observer(t, q, u):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        mmsim.run(mmsim.load_scenario(str(figure8), overrides=["duration_s=0.08"]), observer=observer)
