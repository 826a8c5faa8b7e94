"""What an AX-12A does with a goal position, one physics step at a time (pure numpy).

The servo clamps the goal to its angle limits and its 0.29 deg resolution,
then drives towards it no faster than its motor allows. The motor is a DC
motor: the torque it can deliver falls linearly from the stall torque at rest
to zero at the no-load speed, while it drives; braking it can deliver the
full stall torque. The physics engine's joint motor then tracks the slewing
setpoint under that torque limit, so neither the speed nor the torque limit
of the datasheet can be exceeded by the motor itself.
"""
from __future__ import annotations

import numpy as np

from .robot_model import ServoSpec


class ServoBank:
    """N identical servos with per-joint angle limits."""

    def __init__(self, spec: ServoSpec, lower: np.ndarray, upper: np.ndarray, dt: float):
        self.spec = spec
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.dt = dt  # [s] physics step
        self.goal = np.zeros_like(self.lower)
        self.setpoint = np.zeros_like(self.lower)
        self.clamped_goals = 0  # goals that asked for more than the angle limits
        self.holding = False  # at the goal, and the motor command that holds it has been issued

    def reset(self, positions: np.ndarray) -> None:
        self.setpoint = np.clip(np.asarray(positions, dtype=float), self.lower, self.upper)
        self.goal = self.setpoint.copy()
        self.holding = False

    def set_goal(self, goal: np.ndarray) -> None:
        goal = np.asarray(goal, dtype=float)
        limited = np.clip(goal, self.lower, self.upper)
        self.clamped_goals += int(np.count_nonzero(limited != goal))
        res = self.spec.resolution
        self.goal = np.clip(np.round(limited / res) * res, self.lower, self.upper)
        self.holding = False

    def step(self, velocity: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Advance one physics step: (setpoint [rad], setpoint rate [rad/s], torque limit [N*m]).

        Once a step has not moved the setpoint, every later step until the next goal returns
        the same command (setpoint = goal, rate 0, stall torque): `holding` says so, and a
        caller may skip re-issuing it.
        """
        w0, tau = self.spec.no_load_speed, self.spec.stall_torque
        max_move = w0 * self.dt
        move = np.clip(self.goal - self.setpoint, -max_move, max_move)
        self.holding = not move.any()
        self.setpoint = self.setpoint + move
        driving = move * velocity > 0
        speed_margin = np.clip(1.0 - np.abs(velocity) / w0, 0.0, 1.0)
        torque = np.where(driving, tau * speed_margin, tau)
        return self.setpoint, move / self.dt, torque
