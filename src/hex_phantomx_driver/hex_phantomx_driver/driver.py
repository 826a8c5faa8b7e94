"""What the driver sends to the servos each tick: limits, speed limit, stale-command stop, parking (pure).

Parking walks the joints to a pose (the neutral stance) at the speed limit, one control tick at
a time, as a state of the core: the node's timer steps it like any other tick, so nothing ever
sleeps in a callback. Commands that arrive while parking are ignored (the trial is not armed).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hex_common.commands import CommandFilter
from hex_common.robot_model import JOINT_NAMES, PhantomXModel, ServoSpec

from .calibration import Calibration


MAX_COMMAND_TIMEOUT = 10.0  # [s] a robot left walking on a command older than this is not being controlled
MAX_TRIAL_TIMEOUT = 3600.0  # [s] the longest a driver follows commands after one torque-on or sim/reset


@dataclass(frozen=True)
class DriverLimits:
    max_speed: float = 4.0  # [rad/s] goals move no faster; below the AX-12A's 6.18 rad/s no-load speed
    command_timeout: float = 0.5  # [s] no new command for this long: hold where the servos are
    trial_timeout: float = 100.0  # [s] after torque-on or a sim/reset, commands are followed this long (a 90 s
    #   trial and a margin), then the robot holds: a controller left running by a dead evolver cannot walk it away

    def __post_init__(self):
        top = ServoSpec().no_load_speed
        speed, timeout, trial = self.max_speed, self.command_timeout, self.trial_timeout
        if isinstance(trial, bool) or not isinstance(trial, (int, float)) or not 0 < trial <= MAX_TRIAL_TIMEOUT:
            raise ValueError(f"trial_timeout must be in (0, {MAX_TRIAL_TIMEOUT:g}] s, got {trial!r}: after a torque-on "
                             f"or sim/reset the robot follows commands that long, then holds")
        if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not 0 < speed <= top:
            raise ValueError(f"max_speed must be a speed in (0, {top:.2f}] rad/s (the AX-12A's no-load speed), "
                             f"got {speed!r}")
        if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not 0 < timeout <= MAX_COMMAND_TIMEOUT:
            raise ValueError(f"command_timeout must be in (0, {MAX_COMMAND_TIMEOUT:g}] s, got {timeout!r}: without a "
                             f"fresh command for that long the robot holds where it is")


class DriverCore:
    """Commands in, per-tick goal ticks out; every goal within the joint limits and the speed limit."""

    def __init__(self, calibration: Calibration, limits: DriverLimits = DriverLimits(),
                 model: PhantomXModel | None = None):
        self.calibration, self.limits = calibration, limits
        model = model or PhantomXModel()
        joint_limits = model.joint_limits()
        self.servo_spec: ServoSpec = model.servo  # the AX-12A the simulated robot assumes (heat and alarm limits)
        ranges = [calibration.angle_range(n) for n in JOINT_NAMES]
        self.lower = np.array([max(joint_limits[n][0], r[0]) for n, r in zip(JOINT_NAMES, ranges)])
        self.upper = np.array([min(joint_limits[n][1], r[1]) for n, r in zip(JOINT_NAMES, ranges)])
        for name, (low, high), lo, hi in zip(JOINT_NAMES, ranges, self.lower, self.upper):
            if not lo < hi:  # e.g. an offset in degrees where radians belong: every goal would clip to one end
                raise ValueError(f"calibration of {name}: the servo's range [{low:.2f}, {high:.2f}] rad leaves nothing "
                                 f"of the joint's [{joint_limits[name][0]:.2f}, {joint_limits[name][1]:.2f}] rad; check "
                                 f"its zero tick, offset (radians) and direction")
        self.commands: CommandFilter | None = None
        self.goal: np.ndarray | None = None  # [rad] last goal sent
        self.last_command = -np.inf
        self.stopped = True  # holding in place (no fresh command)
        self.parking: np.ndarray | None = None  # [rad] the pose being walked to, None when not parking
        self.park_deadline = 0.0
        self.park_outcome = ""  # "parked" or "timed out", once the last parking ended
        self.trial_deadline = -np.inf  # commands are followed until then (arm)
        self.last_step = -np.inf  # [s] the time of the last step
        self.ignored = 0  # commands not followed: while parking or after the trial time

    def start(self, present: np.ndarray, now: float) -> None:
        """Begin from where the servos are: nothing moves until a command arrives; commands are followed
        for the trial time from now."""
        self.goal = np.clip(present, self.lower, self.upper)
        old = self.commands  # the counts of refused commands go on across torque-ons
        self.commands = CommandFilter(goals=self.goal.copy(), rejected=old.rejected if old else 0,
                                      last_reason=old.last_reason if old else "")
        self.arm(now)

    def servo_limits(self) -> dict[int, tuple[int, int]]:
        """{servo id: (CW, CCW Angle Limit) [ticks]}: the joint's range as the servo's own limits. Every goal
        `step` sends lies within them (it is clipped to the same range and converted the same way)."""
        cal = self.calibration
        out = {}
        for name, lo, hi in zip(JOINT_NAMES, self.lower, self.upper):
            a, b = cal.to_ticks(name, lo), cal.to_ticks(name, hi)
            out[cal.joints[name].servo_id] = (min(a, b), max(a, b))
        return out

    def outside(self, present: np.ndarray, tolerance: float = 0.05) -> list[str]:
        """The joints whose `present` angle [rad] is more than `tolerance` outside their range: torque on there
        would jump them to the nearest end at full speed."""
        return [n for n, a, lo, hi in zip(JOINT_NAMES, present, self.lower, self.upper)
                if a < lo - tolerance or a > hi + tolerance]

    def hold(self, present: np.ndarray) -> None:
        """Goals back where the servos are (after goals that were not written: the next moves from there)."""
        self.goal = np.clip(present, self.lower, self.upper)
        self.commands.goals = self.goal.copy()

    def arm(self, now: float) -> None:
        """Follow commands for `limits.trial_timeout` from `now` (a torque-on, a trial's start)."""
        self.trial_deadline = now + self.limits.trial_timeout

    def disarm(self) -> None:
        """The trial is over now: hold, and ignore commands until the next `arm` (a torque-on, a reset)."""
        self.trial_deadline = -np.inf

    @property
    def trial_over(self) -> bool:
        return self.last_step > self.trial_deadline

    def command(self, names, points: list, now: float) -> str:
        """Take a joint command of one point's positions (CommandRejected if malformed, or of more or fewer
        points: the driver runs one tick per command; the previous one stays); "" if taken, else why it
        was ignored (the robot is parking, or the trial time is over)."""
        if len(points) != 1:
            raise self.commands.refuse(f"a command for the robot has one trajectory point, this one {len(points)} "
                                       f"(run the controller with clock_source: wall, one tick per command)")
        positions = points[0]
        if self.parking is not None or now > self.trial_deadline:
            self.ignored += 1
            return ("the robot is parking for a reset" if self.parking is not None else
                    f"the trial time ({self.limits.trial_timeout:g} s) is over: sim/reset starts the next trial")
        self.commands.apply(names, positions)
        self.last_command = now
        return ""

    def park(self, pose: np.ndarray, now: float, timeout: float = 5.0) -> None:
        """Start walking to `pose` (clipped to the limits); `step` moves it, `parking` is None when done."""
        self.parking = np.clip(np.asarray(pose, dtype=float), self.lower, self.upper)
        self.commands.goals = self.parking.copy()
        self.park_deadline, self.park_outcome = now + timeout, ""
        self.last_command = now

    def _parking_step(self, now: float) -> None:
        if np.abs(self.goal - self.parking).max() <= 1e-3 or now > self.park_deadline:
            self.park_outcome = "parked" if now <= self.park_deadline else "timed out"
            self.parking = None
            self.last_command = -np.inf  # hold the last goal (not the lagging reading) until the gait's first command
            self.stopped = True
            self.commands.goals = self.goal.copy()
        else:
            self.last_command = now  # parking is its own fresh command

    def step(self, dt: float, now: float, present: np.ndarray) -> dict[int, int]:
        """The goal ticks {servo id: tick} for this tick."""
        self.last_step = now
        if self.parking is not None:
            self._parking_step(now)
        stale = now - self.last_command > self.limits.command_timeout or (self.parking is None and self.trial_over)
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
