"""The simulated half of a gait's feasibility: how hard each AX-12A works, from a real trial.

`hex_controller.feasibility` checks what the gait demands of speed and range from the gait
equations alone. Torque and heat depend on the robot's weight, the ground and the contacts,
so they need the physics: `servo_load` walks the gait in process and reads, per servo, the
share of the trial spent at its torque limit, its peak temperature and any Alarm Shutdown.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hex_common.robot_model import JOINT_NAMES
from hex_sim.world import make_world

from hex_evolver.trials.inproc import run_inproc
from hex_evolver.spec import TrialSpec


@dataclass(frozen=True)
class ServoLoad:
    joints: tuple[str, ...]
    share_at_limit: np.ndarray  # [0..1] of the trial's physics steps at the torque limit, per joint
    peak_temperature: np.ndarray  # [deg C] per joint
    shutdown: str  # the first Alarm Shutdown, described; "" if none
    seconds: float  # [s] of trial simulated
    result: object  # the trial's TrialResult

    def worst(self, n: int = 3) -> list[tuple[str, float, float]]:
        """The n joints most at their torque limit: (joint, share, peak temperature)."""
        order = np.argsort(-self.share_at_limit, kind="stable")[:n]
        return [(self.joints[i], float(self.share_at_limit[i]), float(self.peak_temperature[i])) for i in order]

    def summary(self) -> str:
        j, share, _ = self.worst(1)[0]
        hot = int(np.argmax(self.peak_temperature))
        text = (f"most at its torque limit: {j} {100 * share:.0f} % of {self.seconds:g} s; hottest "
                f"{self.joints[hot]} {self.peak_temperature[hot]:.1f} C")
        return text + (f"; {self.shutdown}" if self.shutdown else "")


def servo_load(spec: TrialSpec, seconds: float | None = None) -> ServoLoad:
    """Walk `spec` (for `seconds` of trial time, default its duration) and read the servos."""
    if seconds is not None:
        spec = replace(spec, duration=seconds)
    with make_world(physics=spec.physics) as world:
        result = run_inproc(spec, world)
        servos = world.servos
        return ServoLoad(JOINT_NAMES, servos.share_at_limit(), servos.peak_temperature.copy(),
                         world.state().report.shutdown, result.elapsed, result)
