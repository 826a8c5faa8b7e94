"""One trial: a genome walked on a course until the fitness monitor ends it (no rclpy).

`run_inproc` composes the cores in one process in exactly the order the node graph
runs them: the pose of tick k goes to the monitor, then the gait's command for tick k
steps the world. Trial time is the shared integer-nanosecond time base, so the graph
(hex_evolver.trials.client) and this function give the same result to the bit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from hex_common.contract import CONTROL_RATE, MAX_TRIAL_DURATION, TRIAL_DURATION
from hex_controller.gait import GaitConfig, validate_genome
from hex_listener.fitness import DRAG_WINDOW, TrialLimits
from hex_sim.course import Course, check_seed, load_course
from hex_sim.dynamics import Dynamics
from hex_sim.world import PhysicsConfig


def check_duration(seconds, what: str = "trial duration") -> float:
    """`seconds` as a float if it is a trial time limit from one control tick to a day; ValueError otherwise."""
    ok = isinstance(seconds, (int, float)) and not isinstance(seconds, bool) and math.isfinite(seconds)
    if not (ok and 1 / CONTROL_RATE <= seconds <= MAX_TRIAL_DURATION):
        raise ValueError(f"{what} must be a positive number of seconds, from one control tick ({1 / CONTROL_RATE:g}) "
                         f"to a day ({MAX_TRIAL_DURATION:g}), got {seconds}")
    return float(seconds)


def check_course_version(version) -> None:
    """ValueError unless `version` is None (this checkout's) or a course version: a whole number >= 1."""
    if version is not None and (isinstance(version, bool) or not isinstance(version, int) or version < 1):
        raise ValueError(f"course_version must be a whole number >= 1 or None (this checkout's), got {version!r:.40}")


def check_selection_limits(max_body_contact, max_drag_share, duration: float | None = None,
                           inf_is_off: bool = False) -> None:
    """ValueError unless each is None (off, the paper's; inf too if `inf_is_off`) or in range: `max_body_contact`
    a positive number of seconds, `max_drag_share` a share between 0 and 1, both exclusive (the listener also takes
    1 or more, which never ends a trial), and only on trials of `duration` [s] long enough to measure it."""
    for name, value, high, what in (("max_body_contact", max_body_contact, math.inf, "a positive number of seconds"),
                                    ("max_drag_share", max_drag_share, 1.0, "a share between 0 and 1, e.g. 0.3")):
        if value is None or (inf_is_off and value == math.inf):
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < high:
            raise ValueError(f"{name} must be {what}, got {value!r:.40} (leave it out for off, the paper's setting)")
        if name == "max_drag_share" and duration is not None and duration < DRAG_WINDOW:
            raise ValueError(f"max_drag_share is measured over the last {DRAG_WINDOW:g} s of a trial, which a "
                             f"{duration:g} s trial never has: give a duration of {DRAG_WINDOW:g} s or more, or leave "
                             f"the limit out")


class TrialFailed(RuntimeError):
    """The trial could not be run to an end (a node refused or did not answer); says why."""


@dataclass(frozen=True)
class TrialSpec:
    genome: tuple[float, ...]
    gait: GaitConfig = field(default_factory=GaitConfig)
    course: str = "paper"
    seed: int = 0
    duration: float = TRIAL_DURATION  # [s] trial time limit
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    max_body_contact: float = math.inf  # [s] unbroken thorax contact that ends the trial; inf = off (the paper's)
    max_drag_share: float = math.inf  # [0..1] drag share over a window that ends the trial (hex_listener.fitness);
    #   inf = off (the paper's)
    dynamics: Dynamics | None = None  # the trial's drawn physical properties (hex_sim.dynamics); None = nominal
    course_version: int | None = None  # the course version it must walk (a run's); None: this checkout's

    def __post_init__(self):
        object.__setattr__(self, "genome", tuple(float(g) for g in validate_genome(self.genome)))
        object.__setattr__(self, "duration", check_duration(self.duration))
        check_selection_limits(self.max_body_contact, self.max_drag_share, self.duration, inf_is_off=True)
        for name in ("max_body_contact", "max_drag_share"):  # None (a run's "off") is inf here
            object.__setattr__(self, name, math.inf if getattr(self, name) is None else float(getattr(self, name)))
        check_seed(self.seed)
        if self.dynamics is not None and not isinstance(self.dynamics, Dynamics):
            raise ValueError(f"dynamics must be a hex_sim.dynamics.Dynamics or None, got {self.dynamics!r}")
        check_course_version(self.course_version)

    def load_course(self) -> Course:
        """The course the trial walks, as this checkout has it; ValueError if that is not the version the trial
        asks for (a worker on another checkout would otherwise walk other terrain silently)."""
        course = load_course(self.course)
        if self.course_version is not None and course.version != self.course_version:
            raise ValueError(f"the trial asks for version {self.course_version} of course {self.course!r}, but this "
                             f"machine's hex_sim has version {course.version}: install the same checkout on every worker")
        return course

    def limits(self) -> TrialLimits:
        return TrialLimits(duration=self.duration, finish_x=self.load_course().length,
                           max_body_contact=self.max_body_contact, max_drag_share=self.max_drag_share)
