import numpy as np
import pytest
import yaml

from hex_phantomx_driver.calibration import DEFAULT_CALIBRATION, CalibrationError, load_calibration
from hex_phantomx_driver.driver import DriverCore, DriverLimits
from hex_common.robot_model import JOINT_NAMES


def _write(tmp_path, joints):
    path = tmp_path / "cal.yaml"
    path.write_text(yaml.safe_dump({"joints": joints}))
    return path


def test_the_shipped_calibration_maps_18_joints_to_18_ids():
    cal = load_calibration()
    assert sorted(cal.ids) == list(range(1, 19))


@pytest.mark.parametrize("edit, message", [
    (lambda j: j.pop("j_tibia_lm"), r"missing joint\(s\) \['j_tibia_lm'\]"),
    (lambda j: j["j_c1_lf"].update(id=7), r"servo id\(s\) \[7\] used for more than one joint"),
    (lambda j: j["j_c1_lf"].update(direction=2), r"joints.j_c1_lf: 'direction' must be 1 or -1"),
    (lambda j: j["j_thigh_rm"].update(id=300), r"joints.j_thigh_rm: 'id' must be a whole number 1-253"),
    (lambda j: j["j_thigh_rm"].update(gain=2), r"unknown field\(s\) \['gain'\]"),
])
def test_a_bad_calibration_names_the_joint_or_field(tmp_path, edit, message):
    joints = yaml.safe_load(open(load_calibration.__globals__["DEFAULT_CALIBRATION"]))["joints"]
    edit(joints)
    with pytest.raises(CalibrationError, match=message):
        load_calibration(_write(tmp_path, joints))


def make_core(**kw):
    core = DriverCore(load_calibration(), DriverLimits(**kw))
    core.start(np.zeros(18), now=0.0)
    return core


def test_goals_respect_joint_limits_and_the_speed_limit():
    core = make_core(max_speed=2.0, command_timeout=1.0)
    core.command(list(JOINT_NAMES), [[3.0] * 18], now=0.0)  # beyond every joint's range
    core.step(0.05, 0.0, np.zeros(18))
    assert np.allclose(core.goal, 2.0 * 0.05)  # 0.1 rad per 50 ms tick at 2 rad/s
    for k in range(1, 200):
        core.last_command = k * 0.05
        core.step(0.05, k * 0.05, np.zeros(18))
    assert np.allclose(core.goal, core.upper) and core.upper[0] == pytest.approx(np.radians(81))  # NUKE coxa limit


@pytest.mark.parametrize("beyond", [3.0, -3.0])
def test_the_servos_angle_limits_are_the_ticks_the_goals_reach_at_each_end_of_the_range(beyond):
    """Driven past either end of every joint's range, each goal lands on the servo's CW or CCW Angle Limit
    (which one depends on how the servo is mounted: mirrored servos count ticks the other way) and not past it."""
    core = make_core(max_speed=6.0)
    core.command(list(JOINT_NAMES), [[beyond] * 18], now=0.0)
    for k in range(200):
        core.last_command = k * 0.05  # kept fresh
        ticks = core.step(0.05, k * 0.05, np.zeros(18))
    cal, limits = load_calibration(), core.servo_limits()
    for name in JOINT_NAMES:
        j = cal.joints[name]
        cw, ccw = limits[j.servo_id]
        assert 0 < cw < ccw < 1023  # the joint's range, narrower than the servo's 300 deg
        assert ticks[j.servo_id] == (ccw if (beyond > 0) == (j.direction > 0) else cw)
    assert {cal.joints[n].direction for n in JOINT_NAMES} == {1, -1}  # both mountings are checked


def test_a_stale_command_stops_the_robot_where_it_is():
    core = make_core(max_speed=4.0, command_timeout=0.5)
    core.command(list(JOINT_NAMES), [[0.5] * 18], now=0.0)
    core.step(0.05, 0.1, np.zeros(18))
    present = np.full(18, 0.13)
    ticks = core.step(0.05, 0.7, present)  # no command for 0.7 s
    assert core.stopped and np.allclose(core.goal, 0.13)
    assert ticks[load_calibration().joints["j_c1_lf"].servo_id] == load_calibration().to_ticks("j_c1_lf", 0.13)
    core.step(0.05, 0.8, np.zeros(18))
    assert np.allclose(core.goal, 0.13)  # holds, does not drift to new readings
    core.command(list(JOINT_NAMES), [[0.5] * 18], now=0.9)
    core.step(0.05, 0.9, present)
    assert not core.stopped and np.allclose(core.goal, 0.13 + 0.2)


def test_a_malformed_command_is_refused_and_the_previous_one_held():
    from hex_common.commands import CommandRejected

    core = make_core()
    core.command(["j_c1_lf"], [[0.2]], now=0.0)
    with pytest.raises(CommandRejected):
        core.command(["j_c1_lf"], [[float("nan")]], now=0.1)
    assert core.commands.goals[0] == 0.2 and core.commands.rejected == 1
    for points in ([], [[0.1], [0.2]]):  # the robot runs one tick per command
        with pytest.raises(CommandRejected, match="a command for the robot has one trajectory point"):
            core.command(["j_c1_lf"], points, now=0.2)
    core.start(np.zeros(18), now=0.3)  # a torque-on
    assert core.commands.rejected == 3 and "one trajectory point" in core.commands.last_reason


def test_parking_walks_to_the_pose_at_the_speed_limit_tick_by_tick_and_ignores_commands():
    from hex_common.robot_model import STANCE_CLEARANCE, STANCE_FEMUR, PhantomXModel, neutral_stance

    core = make_core(max_speed=2.0, command_timeout=0.5)
    stance = neutral_stance(PhantomXModel(), STANCE_FEMUR, STANCE_CLEARANCE)
    core.park(stance, now=0.0, timeout=5.0)
    assert core.command(list(JOINT_NAMES), [[0.3] * 18], now=0.0) == "the robot is parking for a reset"
    goals, t = [core.goal.copy()], 0.0
    while core.parking is not None:
        t += 0.05
        core.step(0.05, t, goals[-1])  # present = last goal: servos that follow
        goals.append(core.goal.copy())
    steps = np.abs(np.diff(goals, axis=0)).max(axis=1)
    assert steps.max() <= 2.0 * 0.05 + 1e-12  # never faster than the limit, though no command came
    assert core.park_outcome == "parked" and np.abs(goals[-2] - stance).max() <= 1e-3
    assert t == pytest.approx(0.05 * (np.ceil(np.abs(stance).max() / 0.1) + 1))
    assert core.command(list(JOINT_NAMES), [[0.3] * 18], now=t) == ""  # commands count again


def test_commands_are_followed_only_for_the_trial_time_after_torque_on_or_a_reset():
    """A controller left publishing by an evolver that died cannot walk the robot away."""
    core = make_core(max_speed=4.0, command_timeout=0.5, trial_timeout=2.0)
    t = 0.0
    while t < 2.0:  # a controller that keeps publishing every tick
        assert core.command(list(JOINT_NAMES), [[0.4 * np.sin(t)] * 18], now=t) == ""
        core.step(0.05, t, core.goal)
        t = round(t + 0.05, 10)
    t += 0.05  # past the 2 s
    reason = core.command(list(JOINT_NAMES), [[0.6] * 18], now=t)
    assert "the trial time (2 s) is over" in reason and core.ignored == 1
    held = core.goal.copy()
    for k in range(20):  # commands go on arriving; the robot holds where it is
        core.command(list(JOINT_NAMES), [[0.6] * 18], now=t + 0.05 * k)
        core.step(0.05, t + 0.05 * k, held)
    assert core.stopped and core.trial_over and np.array_equal(core.goal, held) and core.ignored == 21
    core.arm(now=t + 1.0)  # the next trial's reset
    assert core.command(list(JOINT_NAMES), [[0.6] * 18], now=t + 1.0) == ""
    core.step(0.05, t + 1.0, held)
    assert not core.stopped and not np.array_equal(core.goal, held)


def test_a_calibration_that_leaves_a_joint_no_range_is_refused_before_anything_moves(tmp_path):
    joints = yaml.safe_load(DEFAULT_CALIBRATION.read_text())["joints"]
    joints["j_c1_lf"]["offset"] = 30.0  # degrees where radians belong
    with pytest.raises(ValueError, match=r"calibration of j_c1_lf: the servo's range .* leaves nothing of the joint's"):
        DriverCore(load_calibration(_write(tmp_path, joints)), DriverLimits())


@pytest.mark.parametrize("trial", [0.0, -1.0, float("nan"), 3601.0, True])
def test_a_trial_timeout_outside_0_to_an_hour_is_refused(trial):
    with pytest.raises(ValueError, match="trial_timeout must be in"):
        DriverLimits(trial_timeout=trial)


def test_parking_that_cannot_finish_in_time_ends_as_timed_out():
    core = make_core(max_speed=0.1)
    core.park(np.full(18, 1.0), now=0.0, timeout=0.2)
    for k in range(1, 10):
        core.step(0.05, 0.05 * k, core.goal)
    assert core.parking is None and core.park_outcome == "timed out"


from hypothesis import given, settings, strategies as st  # noqa: E402

_ANY = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10, 10), st.booleans(), st.none(),
                 st.text(max_size=3))


@settings(max_examples=1500, deadline=None)
@given(speed=_ANY, timeout=_ANY)
def test_limits_are_within_what_the_servo_can_do_or_refused(speed, timeout):
    """max_speed:=-1 drove servos to their end stops, NaN failed at the first tick, 1e308 removed the limit."""
    try:
        limits = DriverLimits(speed, timeout)
    except ValueError as err:
        assert "max_speed" in str(err) or "command_timeout" in str(err)
        return
    assert 0 < limits.max_speed <= 6.18 + 1e-2 and 0 < limits.command_timeout <= 10.0


@pytest.mark.parametrize("speed", [-1.0, 0.0, float("nan"), 1e308, 7.0])
def test_no_goal_ever_moves_faster_than_the_servo_whatever_the_speed_parameter(speed):
    with pytest.raises(ValueError, match=r"max_speed must be a speed in \(0, 6.18\] rad/s"):
        DriverLimits(max_speed=speed)
