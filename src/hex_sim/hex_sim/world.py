"""The World seam: what a physics engine must do to be the sim (docs/seams/world.md).

A World holds one PhantomX on one course. `reset(course, seed)` rebuilds everything, stands the
robot in its neutral stance over the start and lets it settle (t = 0 after settling);
`step(targets)` holds the 18 joint goals for one control period through the AX-12A servo
model and returns the new state. A reset may perturb the robot with a trial's drawn `Dynamics`
(hex_sim.dynamics): masses, servo strength, friction, command latency. Everything here is engine-neutral (no engine is imported):
the physics settings, the state, the protocol, and `make_world`, which picks an engine by name.
The PyBullet engine is `pybullet_world.PyBulletWorld`.
"""
from __future__ import annotations

import importlib
import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from hex_common.contacts import TickReport
from hex_common.contract import CONTROL_RATE
from hex_common.robot_model import STANCE_CLEARANCE, STANCE_FEMUR, PhantomXModel

from .course import Course, Terrain
from .dynamics import Dynamics


class PhysicsBlowUp(RuntimeError):
    """The simulation diverged (NaN or absurd speeds); the trial cannot go on."""


@dataclass(frozen=True)
class PhysicsConfig:
    physics_rate: float = 240.0  # [Hz] PyBullet fixed time step = 1 / physics_rate
    control_rate: float = CONTROL_RATE  # [Hz] goals held for 1 / control_rate; fits one AX-12 bus cycle
    solver_iterations: int = 10  # [-] see BENCHMARKS.md for its effect on a gait
    gravity: float = 9.81  # [m/s^2]
    servo_tracking_time: float = 1 / 48  # [s] time constant with which the engine's joint motor closes a
    #   position error (within the torque limit); the per-step gain follows from it, so the servo is the
    #   same servo at every physics rate (at 240 Hz it is the 0.2 per step of earlier versions)
    servo_velocity_gain: float = 1.0  # [-]
    settle_time: float = 2.0  # [s] standing still after a reset, before t = 0
    stance_femur: float = STANCE_FEMUR  # [rad] neutral stance femur lift
    stance_clearance: float = STANCE_CLEARANCE  # [m] neutral stance thorax-to-ground clearance
    max_base_speed: float = 20.0  # [m/s] above this the physics has blown up
    self_collision: bool = True  # legs collide with each other (links joined by a joint excepted)

    def __post_init__(self):
        for name in ("physics_rate", "control_rate", "gravity", "settle_time", "servo_tracking_time"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0) or (value == 0 and name.endswith("rate")):
                raise ValueError(f"physics '{name}' must be a positive number, got {value}")
        ratio = self.physics_rate / self.control_rate
        if abs(ratio - round(ratio)) > 1e-9 or ratio < 1:
            raise ValueError(f"physics_rate ({self.physics_rate} Hz) must be a whole multiple of "
                             f"control_rate ({self.control_rate} Hz)")
        if not 1 <= self.solver_iterations <= 1000:
            raise ValueError(f"solver_iterations must be in 1..1000, got {self.solver_iterations}")

    @property
    def servo_position_gain(self) -> float:
        """[-] the share of the position error the joint motor removes in one physics step."""
        return min(1.0, 1.0 / (self.physics_rate * self.servo_tracking_time))

    @property
    def substeps(self) -> int:
        return round(self.physics_rate / self.control_rate)


@dataclass(frozen=True)
class WorldState:
    time: float  # [s] since the end of settling
    joint_positions: np.ndarray  # [rad] in JOINT_NAMES order
    joint_velocities: np.ndarray  # [rad/s]
    joint_efforts: np.ndarray  # [N*m] motor torque applied in the last physics step
    base_position: np.ndarray  # [m] in the course (odom) frame
    base_orientation: np.ndarray  # quaternion x, y, z, w
    base_linear_velocity: np.ndarray  # [m/s] in the course frame
    base_angular_velocity: np.ndarray  # [rad/s] in the course frame
    foot_contacts: np.ndarray  # bool, one per leg in LEG_NAMES order, at the last physics step
    report: TickReport | None = None  # ground contacts over the last control period, servo heat


@runtime_checkable
class World(Protocol):
    """One robot on one course in one physics engine (docs/seams/world.md has the contract)."""

    model: PhantomXModel
    physics: PhysicsConfig
    stance: np.ndarray  # [rad] the neutral stance the robot settles in, JOINT_NAMES order
    course: Course | None  # the course of the last reset
    terrain: Terrain | None  # its terrain for the seed of the last reset

    def reset(self, course: Course, seed: int, dynamics: Dynamics | None = None) -> WorldState:
        """Rebuild the world for `course` drawn with `seed`, settle, return the state at t = 0
        (its report's contacts are zero: the settling is not part of any trial). `dynamics`: the
        trial's drawn masses, servo strength, friction and command latency (None: the nominal robot)."""

    def step(self, targets: np.ndarray) -> WorldState:
        """Hold the 18 joint goals [rad] for one control period; PhysicsBlowUp if it diverges,
        ValueError if `targets` are not 18 finite angles."""

    @property
    def clamped_goals(self) -> int:
        """Goals the servo model has clamped to the joint limits since the world was made."""

    def close(self) -> None:
        """Free the engine; safe to call twice."""

    def __enter__(self) -> "World": ...

    def __exit__(self, *exc) -> None: ...


ENGINES = {"pybullet": "hex_sim.pybullet_world:PyBulletWorld"}
"""Engine name -> the class that implements World (imported only when asked for)."""


def make_world(engine: str = "pybullet", *, model: PhantomXModel | None = None,
               physics: PhysicsConfig | None = None) -> World:
    """A World of the named engine."""
    if engine not in ENGINES:
        raise ValueError(f"unknown physics engine {engine!r}; engines: {', '.join(ENGINES)}")
    module, name = ENGINES[engine].split(":")
    return getattr(importlib.import_module(module), name)(model=model, physics=physics)
