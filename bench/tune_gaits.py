"""How the shipped gaits were hand-tuned: random search over feasible symmetric tripods.

    python bench/tune_gaits.py flat [--seed 1] [--candidates 80]        # fast flat gait
    python bench/tune_gaits.py step_field [--seed 2] [--candidates 80]  # all-terrain seed

Every leg gets the same femur/tibia genes (period 1); frequency and coxa amplitude vary too.
Only gaits the AX-12A can follow with margin (peak demanded speed <= 90 % of no-load speed,
no joint range left) are tried. Prints the six best with their genes.
"""
from __future__ import annotations

import argparse
import math
import multiprocessing

import numpy as np

from hex_controller.feasibility import feasibility
from hex_controller.gait import GaitConfig
from hex_evolver.trials.inproc import run_inproc
from hex_evolver.spec import TrialSpec
from _cli import count  # bench/_cli.py

TASKS = {"flat": ("flat", (0,), 34.8), "step_field": ("step_field", (0, 1), 45.0)}


def candidate(rng: np.random.Generator) -> tuple[GaitConfig, np.ndarray]:
    config = GaitConfig(frequency=rng.uniform(0.6, 1.6), coxa_amplitude=rng.uniform(0.2, 0.6))
    femur = [1.0, rng.uniform(-0.6, 0.6) % (2 * math.pi), rng.uniform(0.1, 0.7), rng.uniform(0.2, 0.9)]
    tibia = [1.0, rng.uniform(0, 2 * math.pi), rng.uniform(0.0, 0.5), rng.uniform(-0.2, 0.6)]
    return config, np.array((femur + tibia) * 3)


def score(job) -> float:
    config, genome, course, seeds, duration = job
    return float(np.mean([run_inproc(TrialSpec(genome=tuple(genome), gait=config, course=course, seed=s,
                                               duration=duration)).distance for s in seeds]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("task", choices=TASKS)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--candidates", type=count, default=80)
    opts = parser.parse_args()
    course, seeds, duration = TASKS[opts.task]
    rng = np.random.default_rng(opts.seed)
    pool = []
    for _ in range(opts.candidates):
        config, genome = candidate(rng)
        f = feasibility(genome, config)
        if f.feasible and f.peak_speed_ratio <= 0.9:
            pool.append((config, genome, course, seeds, duration))
    with multiprocessing.Pool(2) as workers:
        scores = workers.map(score, pool)
    for s, (config, genome, *_) in sorted(zip(scores, pool), key=lambda x: -x[0])[:6]:
        print(f"{s:6.2f} m  frequency {config.frequency:.3f} Hz, coxa {config.coxa_amplitude:.3f} rad, "
              f"femur/tibia (period, phase, range, shift) {np.round(genome[:8], 3).tolist()}")


if __name__ == "__main__":
    main()
