"""What every recording (MCAP metadata "trial") stores to be re-run anywhere, and its format version."""
from __future__ import annotations

import math
from dataclasses import asdict

from hex_common.robot_model import MODEL_VERSION
from hex_sim.course import course_text
from hex_sim.world import engine_version

from hex_evolver.spec import TrialSpec

RECORDING_FORMAT = 6  # 1: before course_yaml and physics were stored; 2: before model and max_body_contact;
#   3: before dynamics (a trial's randomised physics); 4: before the engine (physics.engine; PyBullet until then);
#   5: before max_drag_share


def trial_metadata(spec: TrialSpec, **extra) -> dict:
    """What a recording needs to be re-run anywhere: genome, gait, course (and its YAML), seed, physics."""
    return {**extra, "format": RECORDING_FORMAT, "model": MODEL_VERSION, "genome": list(spec.genome),
            "gait": spec.gait.as_dict(), "course": spec.course, "course_yaml": course_text(spec.course), "seed": spec.seed,
            "duration": spec.duration, "physics": asdict(spec.physics),
            "engine_version": engine_version(spec.physics.engine),
            "max_body_contact": None if math.isinf(spec.max_body_contact) else spec.max_body_contact,
            "max_drag_share": None if math.isinf(spec.max_drag_share) else spec.max_drag_share,
            "dynamics": spec.dynamics.as_dict() if spec.dynamics else None}
