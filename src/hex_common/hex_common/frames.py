"""Every link's frame from the joint angles: the transforms /tf carries (pure; no rclpy).

The tree is read from the robot's own URDF (hex_common.urdf), so the frames are exactly the
links a URDF viewer (Foxglove's 3D panel, RViz's RobotModel) draws from /robot_description:
each joint gives parent -> child = its origin (xyz, rpy) followed by a rotation about its axis
by the joint's angle (fixed joints: the origin alone). `odom -> base_link` is the robot's pose.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .robot_model import JOINT_NAMES, PhantomXModel


@dataclass(frozen=True)
class JointFrame:
    name: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    axis: tuple[float, float, float] | None  # None: a fixed joint
    index: int | None  # into JOINT_NAMES (the angle that moves it), None for fixed joints


def quaternion_multiply(a, b) -> np.ndarray:
    """Hamilton product of quaternions (x, y, z, w)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def quaternion_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = (f(v / 2) for v in (roll, pitch, yaw) for f in (math.cos, math.sin))
    return np.array([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                     cr * cp * cy + sr * sp * sy])


def roll_pitch_yaw(q_xyzw) -> tuple[float, float, float]:
    """ZYX Euler angles [rad] of a quaternion (x, y, z, w)."""
    x, y, z, w = q_xyzw
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def rotate(q, v) -> np.ndarray:
    """v rotated by the unit quaternion q (x, y, z, w)."""
    u, w = np.asarray(q[:3], dtype=float), float(q[3])
    v = np.asarray(v, dtype=float)
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


@lru_cache(maxsize=4)
def joint_frames(urdf_text: str | None = None) -> tuple[JointFrame, ...]:
    """The URDF's joints, parents before children (default: the nominal PhantomX's URDF)."""
    if urdf_text is None:
        from .urdf import urdf

        urdf_text = urdf(PhantomXModel())
    out = []
    for joint in ET.fromstring(urdf_text).iter("joint"):
        origin = joint.find("origin")
        xyz = tuple(float(v) for v in origin.get("xyz", "0 0 0").split())
        rpy = tuple(float(v) for v in origin.get("rpy", "0 0 0").split())
        axis = joint.find("axis")
        moving = joint.get("type") != "fixed"
        out.append(JointFrame(joint.get("name"), joint.find("parent").get("link"), joint.find("child").get("link"),
                              xyz, rpy, tuple(float(v) for v in axis.get("xyz").split()) if moving else None,
                              JOINT_NAMES.index(joint.get("name")) if moving else None))
    return tuple(out)


def link_transforms(joint_positions, frames: tuple[JointFrame, ...] | None = None) -> list[tuple[str, str, np.ndarray, np.ndarray]]:
    """(parent, child, translation [m], rotation quaternion x y z w) of every joint at these angles."""
    out = []
    for f, origin, axis in _fixed_parts(frames or joint_frames()):
        q = origin
        if axis is not None:
            half = float(joint_positions[f.index]) / 2
            q = quaternion_multiply(q, np.concatenate([axis * math.sin(half), [math.cos(half)]]))
        out.append((f.parent, f.child, np.array(f.xyz), q.copy() if q is origin else q))
    return out


@lru_cache(maxsize=4)
def _fixed_parts(frames: tuple[JointFrame, ...]) -> tuple:
    """(frame, origin rotation, unit axis or None) per joint: what does not change with the angles,
    worked out once (a recording's /tf calls link_transforms at every recorded tick)."""
    return tuple((f, quaternion_from_rpy(*f.rpy), None if f.axis is None else np.asarray(f.axis) / np.linalg.norm(f.axis))
                 for f in frames)


def link_poses(base_position, base_orientation, joint_positions) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Every link's pose in odom (position, quaternion): the transforms composed from the base."""
    poses = {"base_link": (np.asarray(base_position, dtype=float), np.asarray(base_orientation, dtype=float))}
    for parent, child, t, q in link_transforms(joint_positions):
        p_pos, p_q = poses[parent]
        poses[child] = (p_pos + rotate(p_q, t), quaternion_multiply(p_q, q))
    return poses
