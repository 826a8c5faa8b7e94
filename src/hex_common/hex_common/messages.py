"""WorldState -> the standard ROS 2 messages of the interface contract (message types only, no node)."""
from __future__ import annotations

from typing import Protocol

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from .contract import BASE_FRAME, ODOM_FRAME
from .contacts import LINK_KINDS, ContactSample, TickReport
from .robot_model import JOINT_NAMES
from .timebase import NS_PER_S, stamp_to_ns



class RobotState(Protocol):
    """What the state messages read from a state (hex_sim.world.WorldState is one)."""

    joint_positions: np.ndarray
    joint_velocities: np.ndarray
    joint_efforts: np.ndarray
    base_position: np.ndarray
    base_orientation: np.ndarray
    base_linear_velocity: np.ndarray
    base_angular_velocity: np.ndarray

_NAMES = list(JOINT_NAMES)


def time_msg(ns: int) -> Time:
    return Time(sec=ns // NS_PER_S, nanosec=ns % NS_PER_S)


def body_frame(quaternion_xyzw: np.ndarray, world_vector: np.ndarray) -> np.ndarray:
    """Express a course-frame vector in the base_link frame (Odometry twists are in child_frame_id)."""
    x, y, z, w = quaternion_xyzw
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return rot.T @ world_vector


def joint_state_msg(s: RobotState, stamp: Time, into: JointState | None = None) -> JointState:
    """`joint_states`; `into`: a message to fill again (a publisher's own, to spare building one per tick)."""
    msg = into if into is not None else JointState()
    if len(msg.name) != len(_NAMES):  # a new message; a refilled one keeps its names
        msg.name = _NAMES
    msg.position, msg.velocity, msg.effort = (s.joint_positions.tolist(), s.joint_velocities.tolist(),
                                              s.joint_efforts.tolist())
    msg.header.stamp = stamp
    return msg


def odometry_msg(s: RobotState, stamp: Time, into: Odometry | None = None) -> Odometry:
    """`odom`; `into`: a message to fill again (every field this sets is set each time; covariances stay 0)."""
    msg = into if into is not None else Odometry()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, ODOM_FRAME, BASE_FRAME
    pose = msg.pose.pose
    pose.position.x, pose.position.y, pose.position.z = s.base_position.tolist()
    o = pose.orientation
    o.x, o.y, o.z, o.w = s.base_orientation.tolist()
    lin = body_frame(s.base_orientation, s.base_linear_velocity)
    ang = body_frame(s.base_orientation, s.base_angular_velocity)
    t = msg.twist.twist
    t.linear.x, t.linear.y, t.linear.z = lin.tolist()
    t.angular.x, t.angular.y, t.angular.z = ang.tolist()
    return msg


def command_msg(angles: np.ndarray, stamp: Time) -> JointTrajectory:
    """The goals of one control tick, the tick `stamp` names."""
    msg = JointTrajectory(joint_names=_NAMES, points=[JointTrajectoryPoint(positions=angles.tolist())])
    msg.header.stamp = stamp
    return msg


def trajectory_msg(angles, stamp: Time, period_ns: int) -> JointTrajectory:
    """The goals of len(angles) consecutive control ticks from the tick `stamp` names: point j is for
    tick stamp + j periods, its time_from_start j periods (the horizon contract, docs/interfaces.md)."""
    points = []
    for j, goal in enumerate(angles):
        ns = j * period_ns
        point = JointTrajectoryPoint(positions=np.asarray(goal).tolist())
        point.time_from_start.sec, point.time_from_start.nanosec = ns // NS_PER_S, ns % NS_PER_S
        points.append(point)
    msg = JointTrajectory(joint_names=_NAMES, points=points)
    msg.header.stamp = stamp
    return msg


TICK_REPORT_STATUS = "hex_sim/tick_report"
IMPULSE_KEY, TEMPERATURE_KEY = "impulse", "servo_temperatures"


def _floats(values) -> str:
    return " ".join(map(repr, values))


def tick_report_msg(report: TickReport, stamp: Time) -> DiagnosticArray:
    """`sim/tick_report`: the tick's ground contacts and servo temperatures, floats as exact repr text,
    a vector per value in the contract's order (one status of five values: a tick report per control
    tick costs the graph a fifth of the 27 values it once had, docs/interfaces.md)."""
    c = report.contacts
    values = [KeyValue(key=IMPULSE_KEY, value=_floats(c.impulse.tolist())),
              KeyValue(key="thorax_time", value=repr(float(c.thorax_time))),
              KeyValue(key="self_contact_time", value=repr(float(c.self_contact_time))),
              KeyValue(key=TEMPERATURE_KEY, value=_floats(report.servo_temperatures.tolist())),
              KeyValue(key="shutdown", value=report.shutdown)]
    msg = DiagnosticArray(status=[DiagnosticStatus(
        level=DiagnosticStatus.ERROR if report.shutdown else DiagnosticStatus.OK, name=TICK_REPORT_STATUS,
        message=report.shutdown or "contacts and servo temperatures", values=values)])
    msg.header.stamp = stamp
    return msg


def tick_report_from_msg(msg: DiagnosticArray) -> tuple[int, TickReport]:
    """(stamp [ns], report) from a `sim/tick_report` message; the inverse of tick_report_msg."""
    try:
        status = next(s for s in msg.status if s.name == TICK_REPORT_STATUS)
        values = {kv.key: kv.value for kv in status.values}
        impulse = np.array(values[IMPULSE_KEY].split(), dtype=float)
        temps = np.array(values[TEMPERATURE_KEY].split(), dtype=float)
        if impulse.shape != (len(LINK_KINDS),) or temps.shape != (len(JOINT_NAMES),):
            raise ValueError(f"{len(impulse)} impulses and {len(temps)} temperatures, not {len(LINK_KINDS)} "
                             f"and {len(JOINT_NAMES)}")
        sample = ContactSample(impulse, float(values["thorax_time"]), float(values["self_contact_time"]))
        if not (np.isfinite(impulse).all() and np.isfinite(temps).all()
                and np.isfinite([sample.thorax_time, sample.self_contact_time]).all()):
            raise ValueError("a value is not finite (a World never publishes a state that is not)")
    except StopIteration:
        raise ValueError(f"malformed sim/tick_report message: no {TICK_REPORT_STATUS} status") from None
    except (KeyError, ValueError) as err:
        raise ValueError(f"malformed sim/tick_report message: {err}") from None
    return stamp_to_ns(msg.header.stamp), TickReport(sample, temps, values.get("shutdown", ""))
