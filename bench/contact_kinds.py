"""Where gaits touch the ground: the ground's normal impulse by link kind, one walk per gait and engine.

    python bench/contact_kinds.py GAIT ... [--course flat] [--seed 0] [--duration 90] [--engines mujoco,pybullet]

GAIT is a shipped gait's name (all_terrain, flat_tripod) or a genome YAML (a run's chosen.yaml).
Each walk is one deterministic in-process trial (nominal dynamics); the table gives where it
ended, its heading from the course direction there (+ turned left), the share of
the walk's normal impulse from the ground through each kind of link (hex_common.contacts:
foot, thorax, coxa, femur, tibia), the share of the walk with the thorax down, and the walk's
`peak_drag_share` (the most of the impulse over any 2 s through the thorax, coxae and femurs:
what `--max-drag-share` limits). A trial's `non_foot_load_share` is the sum of every column but
the foot's. On `flat` only the feet should
touch (the shipped gaits put 0.0-0.1 % elsewhere); on the step field a shin striking a step's
face is a real contact.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from hex_common.contacts import LINK_KINDS, ContactTotals
from hex_controller.gait import GenomeError
from hex_controller.genome_io import load_gait
from hex_evolver.spec import TrialSpec
from hex_listener.fitness import DRAG_WINDOW
from hex_evolver.trials.inproc import run_inproc
from hex_sim.course import CourseError, check_seed, load_course
from hex_sim.world import PhysicsConfig, check_engine
from _cli import trial_duration  # bench/_cli.py


def walk(genome, gait, course: str, seed: int, duration: float, engine: str) -> tuple[dict, object]:
    """(share of the normal impulse per link kind, the trial's result) of one walk."""
    totals = ContactTotals()
    spec = TrialSpec(tuple(genome), gait, course=course, seed=seed, duration=duration,
                     physics=PhysicsConfig(engine=engine))
    result = run_inproc(spec, observer=lambda tick, state, command: totals.add(state.report.contacts))
    return totals.by_kind(), result


def _label(name: str) -> str:
    """A run's chosen.yaml or best.yaml by its run folder, another YAML by its path, a shipped gait by name."""
    path = Path(name)
    return path.parent.name if path.stem in ("chosen", "best") and path.parent.name else name


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("gaits", nargs="+", metavar="GAIT")
    p.add_argument("--course", default="flat", help="course name or YAML (default flat)")
    p.add_argument("--seed", type=int, default=0, help="course seed (default 0)")
    p.add_argument("--duration", type=trial_duration, default=90.0)
    p.add_argument("--engines", default="mujoco,pybullet", help="comma-separated (default mujoco,pybullet)")
    opts = p.parse_args(argv)
    try:
        engines = [check_engine(e.strip()) for e in opts.engines.split(",") if e.strip()]
        if not engines or len(set(engines)) < len(engines):
            raise ValueError(f"--engines {opts.engines!r}: name each engine once, e.g. mujoco,pybullet")
        check_seed(opts.seed)
        load_course(opts.course)
        gaits = [(g, *load_gait(g)) for g in opts.gaits]
    except (ValueError, CourseError, GenomeError, OSError) as err:
        p.error(str(err))
    print(f"`python bench/contact_kinds.py {' '.join(argv if argv is not None else sys.argv[1:])}`\n")
    print("| gait | engine | distance [m] | end | heading at the end [deg] | "
          + " | ".join(f"{k} [% of the impulse]" for k in LINK_KINDS) + " | thorax down [% of the walk] | peak drag share over 2 s [%] |")
    print("|" + "---|" * (7 + len(LINK_KINDS)))
    for name, genome, gait in gaits:
        label = _label(name)
        for engine in engines:
            shares, r = walk(genome, gait, opts.course, opts.seed, opts.duration, engine)
            print(f"| {label} | {engine} | {r.distance:.2f} | {r.end_reason} | {math.degrees(r.heading):.1f} | "
                  + " | ".join(f"{100 * v:.1f}" for v in shares.values())
                  + f" | {100 * r.body_contact_time / r.elapsed if r.elapsed > 0 else 0.0:.1f}"
                  + f" | {f'{100 * r.peak_drag_share:.1f}' if r.elapsed >= DRAG_WINDOW else '-'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
