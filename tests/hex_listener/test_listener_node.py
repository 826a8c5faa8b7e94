"""The listener node over DDS: armed by parameters, fed odometry, publishes the trial result."""
import math

import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from hex_listener.messages import result_from_status
from hex_sim.sim_node import TICK_QOS

LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
PERIOD_NS = 25_000_000


@pytest.fixture
def listener(start_node, probe):
    start_node("hex_listener.listener_node", "--ros-args", "-p", "tick_timeout:=3.0")
    results, statuses = [], []
    probe.node.create_subscription(DiagnosticStatus, "listener/result", results.append, LATCHED)
    probe.node.create_subscription(DiagnosticStatus, "listener/status", statuses.append, 10)
    odom = probe.node.create_publisher(Odometry, "odom", TICK_QOS)
    set_params = probe.parameter_setter("hex_listener")
    probe.spin_until(lambda: odom.get_subscription_count() > 0, 10)

    def pose(tick: int, x: float, start_ns: int = 2_000_000_000, roll: float = 0.0):
        msg = Odometry()
        ns = start_ns + tick * PERIOD_NS
        msg.header.stamp.sec, msg.header.stamp.nanosec = ns // 10**9, ns % 10**9
        msg.pose.pose.position.x = x
        msg.pose.pose.orientation.x, msg.pose.pose.orientation.w = math.sin(roll / 2), math.cos(roll / 2)
        odom.publish(msg)

    def first_pose(x: float = 0.0):
        """Send tick 0 until the listener has it (its first tick publishes a status): no discovery race."""
        assert probe.spin_until(lambda: (pose(0, x), statuses)[1] or results, 10)

    pose.first = first_pose
    return probe, results, set_params, pose


def test_an_armed_listener_ends_the_trial_at_its_duration_with_the_named_parts(listener):
    probe, results, set_params, pose = listener
    assert all(r.successful for r in set_params(duration=1.0, trial_start=2.0))
    pose.first()
    for k in range(1, 41):
        pose(k, 0.01 * k)
    assert probe.spin_until(lambda: results, 5)
    start, result, missed = result_from_status(results[-1])
    assert start == 2.0 and missed == 0 and results[-1].level == DiagnosticStatus.OK
    assert result.end_reason == "time_limit" and result.elapsed == pytest.approx(1.0)
    assert result.distance == pytest.approx(0.4) and result.fitness == pytest.approx(0.95 * 0.4 + 0.05)


def test_poses_before_the_trial_start_are_ignored_and_tipping_ends_it(listener):
    probe, results, set_params, pose = listener
    set_params(trial_start=2.0)
    pose(-3, 5.0)  # the previous trial
    pose.first()
    pose(1, 0.01, roll=math.radians(50))
    assert probe.spin_until(lambda: results, 5)
    _, result, _ = result_from_status(results[-1])
    assert result.end_reason == "roll" and result.distance == pytest.approx(0.01)


def test_a_missed_pose_is_reported_so_the_result_is_not_trusted(listener):
    probe, results, set_params, pose = listener
    set_params(duration=0.2, trial_start=2.0)
    pose.first()
    for k in (1, 2, 4, 5, 6, 7, 8):
        pose(k, 0.0)
    assert probe.spin_until(lambda: results, 5)
    _, _, missed = result_from_status(results[-1])
    assert missed == 1 and results[-1].level == DiagnosticStatus.ERROR


def test_no_new_pose_ends_the_trial_with_a_timeout(listener):
    probe, results, set_params, pose = listener
    set_params(trial_start=2.0)
    pose.first()
    assert probe.spin_until(lambda: results, 10)
    _, result, _ = result_from_status(results[-1])
    assert result.end_reason == "timeout" and "no new pose" in result.detail


def test_bad_limits_are_refused_with_the_reason(listener):
    _, _, set_params, _ = listener
    (result,) = set_params(duration=-5.0)
    assert not result.successful and "'duration' must be a positive number" in result.reason


def test_a_physics_blow_up_reported_by_the_sim_ends_the_trial_at_the_last_good_pose(listener):
    from diagnostic_msgs.msg import KeyValue

    probe, results, set_params, pose = listener
    status = probe.node.create_publisher(DiagnosticStatus, "sim/status", LATCHED)
    set_params(trial_start=2.0)
    pose.first()
    blow_up = DiagnosticStatus(level=DiagnosticStatus.ERROR, name="hex_sim", message="physics blew up: ...",
                               values=[KeyValue(key="sim_time", value="2.075000000"),
                                       KeyValue(key="trial_start", value="2.000000000"),
                                       KeyValue(key="blow_up", value="physics diverged at t=0.100 s")])
    status.publish(blow_up)  # before the last good pose has arrived: the listener waits for it
    probe.spin_until(lambda: False, 0.3)
    assert not results
    for k in (1, 2, 3):
        pose(k, 0.01 * k)
    assert probe.spin_until(lambda: results, 5)
    _, result, _ = result_from_status(results[-1])
    assert result.end_reason == "blow_up" and result.detail == "physics diverged at t=0.100 s"
    assert result.elapsed == pytest.approx(0.075) and result.distance == pytest.approx(0.03)
