"""Can an AX-12A follow this gait? Peak demanded joint speed and range use over one cycle."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hex_common.robot_model import JOINT_NAMES, PhantomXModel

from .gait import GaitConfig, joint_angles, joint_speeds, validate_genome

_SAMPLES_PER_CYCLE = 400


@dataclass(frozen=True)
class JointDemand:
    joint: str
    peak_speed: float  # [rad/s] demanded by the gait
    speed_ratio: float  # peak_speed / servo no-load speed; > 1 cannot be followed
    low: float  # [rad] lowest demanded angle
    high: float  # [rad] highest demanded angle
    out_of_range: float  # [-] share of the cycle the demand lies outside the joint's range


@dataclass(frozen=True)
class Feasibility:
    joints: tuple[JointDemand, ...]
    speed_limit: float  # [rad/s]

    @property
    def peak_speed_ratio(self) -> float:
        return max(j.speed_ratio for j in self.joints)

    @property
    def feasible(self) -> bool:
        """Every joint's demand within the servo's speed and the joint's range."""
        return self.peak_speed_ratio <= 1.0 and all(j.out_of_range == 0 for j in self.joints)

    def summary(self) -> str:
        worst = max(self.joints, key=lambda j: j.speed_ratio)
        ranged = [j.joint for j in self.joints if j.out_of_range > 0]
        text = (f"peak demanded speed {worst.peak_speed:.2f} rad/s at {worst.joint} "
                f"({100 * worst.speed_ratio:.0f} % of the AX-12A's {self.speed_limit:.2f} rad/s)")
        if ranged:
            text += f"; leaves the joint range on {', '.join(ranged)}"
        return text


def feasibility(genome, config: GaitConfig = GaitConfig(), model: PhantomXModel | None = None) -> Feasibility:
    """Sample one slowest cycle of the gait (the coxa's) and compare with the servo and joint limits."""
    genome = validate_genome(genome)
    model = model or PhantomXModel()
    limits = model.joint_limits()
    times = np.linspace(0.0, 1.0 / config.frequency, _SAMPLES_PER_CYCLE, endpoint=False)
    angles = np.array([joint_angles(genome, t, config) for t in times])
    speeds = np.abs(np.array([joint_speeds(genome, t, config) for t in times]))
    w0 = model.servo.no_load_speed
    joints = []
    for i, name in enumerate(JOINT_NAMES):
        lo, hi = limits[name]
        outside = np.mean((angles[:, i] < lo - 1e-12) | (angles[:, i] > hi + 1e-12))
        joints.append(JointDemand(name, float(speeds[:, i].max()), float(speeds[:, i].max() / w0),
                                  float(angles[:, i].min()), float(angles[:, i].max()), float(outside)))
    return Feasibility(tuple(joints), w0)
