"""What the driver sends to the servos each tick: limits, speed limit, stale-command stop (pure)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hex_sim.commands import CommandFilter
from hex_sim.robot_model import JOINT_NAMES, PhantomXModel

from .calibration import Calibration


@dataclass(frozen=True)
class DriverLimits:
    max_speed: float = 4.0  # [rad/s] goals move no faster; below the AX-12A's 6.18 rad/s no-load speed
    command_timeout: float = 0.5  # [s] no new command for this long: hold where the servos are


class DriverCore:
    """Commands in, per-tick goal ticks out; every goal within the joint limits and the speed limit."""

    def __init__(self, calibration: Calibration, limits: DriverLimits = DriverLimits(),
                 model: PhantomXModel | None = None):
        self.calibration, self.limits = calibration, limits
        joint_limits = (model or PhantomXModel()).joint_limits()
        ranges = [calibration.angle_range(n) for n in JOINT_NAMES]
        self.lower = np.array([max(joint_limits[n][0], r[0]) for n, r in zip(JOINT_NAMES, ranges)])
        self.upper = np.array([min(joint_limits[n][1], r[1]) for n, r in zip(JOINT_NAMES, ranges)])
        self.commands: CommandFilter | None = None
        self.goal: np.ndarray | None = None  # [rad] last goal sent
        self.last_command = -np.inf
        self.stopped = True  # holding in place (no fresh command)

    def start(self, present: np.ndarray) -> None:
        """Begin from where the servos are: nothing moves until a command arrives."""
        self.goal = np.clip(present, self.lower, self.upper)
        self.commands = CommandFilter(goals=self.goal.copy())

    def command(self, names, positions, now: float) -> None:
        """Take a joint command (CommandRejected if malformed; the previous one stays)."""
        self.commands.apply(names, positions)
        self.last_command = now

    def step(self, dt: float, now: float, present: np.ndarray) -> dict[int, int]:
        """The goal ticks {servo id: tick} for this tick."""
        stale = now - self.last_command > self.limits.command_timeout
        if stale and not self.stopped:
            self.goal = np.clip(present, self.lower, self.upper)  # stop in place
            self.commands.goals = self.goal.copy()
        self.stopped = stale
        if not stale:
            target = np.clip(self.commands.goals, self.lower, self.upper)
            max_move = self.limits.max_speed * dt
            self.goal = self.goal + np.clip(target - self.goal, -max_move, max_move)
        cal = self.calibration
        return {cal.joints[n].servo_id: cal.to_ticks(n, a) for n, a in zip(JOINT_NAMES, self.goal)}
