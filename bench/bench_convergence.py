"""Does the default physics step converge? Distances and rankings at a setting against a 4x finer reference.

    python bench/bench_convergence.py [--settings 240:10,480:10] [--seeds 10] [--ranked 50]
                                      [--workers 2] [--json OUT.json]

Part 1: the two shipped gaits and the two paper-preset bests (docs/runs/*/best.yaml), 90 s
trials on `paper` over course seeds 0..N-1, at each setting and at the reference (4x the
default physics rate, 5x its solver iterations): mean distance and its ratio to the reference.
Part 2: the first K genomes of one generation of the committed paper-preset run, scored at each
setting and at the reference: Spearman's rank correlation of their fitness.
Goal (issue: a step size that converges): every mean within 10 % of the reference, Spearman >= 0.9.
Part 3 (--chaos-only, or with the rest): the chaos floor. The same K genomes at the default setting,
once as they are and once with every continuous gene moved by 1e-6 of its unit (a millionth of a
radian): Spearman's rho between the two. No step size can rank better than the model agrees with
itself under a perturbation that small.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
from scipy.stats import spearmanr

from hex_controller.genome_io import load_gait
from hex_evolver.trials.evaluator import Job
from hex_evolver.trials.inproc import InprocEvaluator
from hex_evolver.spec import TrialSpec
from hex_sim.world import PhysicsConfig
from hex_evolver.report.transfer import generation_genomes
from _cli import count  # bench/_cli.py

ROOT = Path(__file__).resolve().parents[1]
GAITS = {"all_terrain": "all_terrain", "flat_tripod": "flat_tripod",
         "paper-preset best": str(ROOT / "docs/runs/paper-preset/best.yaml"),
         "paper-preset-2 best": str(ROOT / "docs/runs/paper-preset-2/best.yaml")}
REFERENCE = PhysicsConfig(physics_rate=960.0, solver_iterations=50)


def spearman(a, b) -> float:
    """Spearman's rho with average ranks for ties."""
    return float(spearmanr(a, b).statistic)


def _physics(text: str) -> PhysicsConfig:
    rate, _, iterations = text.partition(":")
    try:
        return PhysicsConfig(physics_rate=float(rate), solver_iterations=int(iterations))
    except (TypeError, ValueError) as err:
        raise ValueError(f"--settings {text!r}: give physics_rate:solver_iterations such as 240:10 ({err})") from None


def _score(specs: dict, workers: int) -> dict:
    evaluator = InprocEvaluator(workers=workers, decimation=4)
    try:
        jobs = [Job(key, spec) for key, spec in specs.items()]
        return {o.key: o.result for o in evaluator.run(jobs)}
    finally:
        evaluator.close()


def _generation_genomes(run: Path, generation: int, k: int) -> list[tuple]:
    return [genome for genome, _ in generation_genomes(run, generation, k)]


def chaos_floor(run: Path, generation: int, k: int, workers: int) -> dict:
    """Spearman's rho of K genomes' fitness against the same genomes moved by 1e-6, at the default physics."""
    from hex_controller.gait import GENES

    _, seed_config = load_gait("all_terrain")
    genomes = _generation_genomes(run, generation, k)
    nudge = np.array([0.0 if g.discrete else 1e-6 for g in GENES])
    specs = {}
    for j, genome in enumerate(genomes):
        moved = np.clip(np.array(genome) + nudge, [g.low for g in GENES], [g.high for g in GENES])
        specs[("as is", j)] = TrialSpec(genome=genome, gait=seed_config, course="paper", seed=0)
        specs[("moved", j)] = TrialSpec(genome=tuple(moved), gait=seed_config, course="paper", seed=0)
    results = _score(specs, workers)
    a = [results[("as is", j)].fitness for j in range(len(genomes))]
    b = [results[("moved", j)].fitness for j in range(len(genomes))]
    changed = sum(results[("as is", j)].end_reason != results[("moved", j)].end_reason for j in range(len(genomes)))
    return {"genomes": len(genomes), "spearman": spearman(a, b), "end_reason_changed": changed,
            "mean_abs_distance_change": float(np.mean([abs(results[("as is", j)].distance - results[("moved", j)].distance)
                                                        for j in range(len(genomes))]))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--settings", default="240:10", help="physics_rate:solver_iterations, comma separated")
    ap.add_argument("--seeds", type=count, default=10)
    ap.add_argument("--ranked", type=int, default=50, help="genomes of one generation to rank (0: none)")
    ap.add_argument("--generation", type=int, default=5)
    ap.add_argument("--run", default=str(ROOT / "docs/runs/paper-preset-2"))
    ap.add_argument("--workers", type=count, default=os.cpu_count() or 1)
    ap.add_argument("--json", help="write the figures to this file")
    ap.add_argument("--chaos-only", action="store_true", help="part 3 only: the chaos floor at the default")
    opts = ap.parse_args()
    try:
        settings = [_physics(s) for s in opts.settings.split(",")]
        if opts.ranked or opts.chaos_only:
            _generation_genomes(Path(opts.run), opts.generation, opts.ranked)  # a bad --run refused before any trial
    except (ValueError, OSError) as err:
        ap.error(str(err))
    if opts.chaos_only:
        out = {"chaos_floor": chaos_floor(Path(opts.run), opts.generation, opts.ranked, opts.workers)}
        print(json.dumps(out, indent=2))
        if opts.json:
            Path(opts.json).write_text(json.dumps(out, indent=2) + "\n")
        return
    everything = [*settings, REFERENCE]
    specs = {}
    for gait_name, gait in GAITS.items():
        genome, config = load_gait(gait)
        for seed in range(opts.seeds):
            for i, physics in enumerate(everything):
                specs[("gait", gait_name, seed, i)] = TrialSpec(genome=tuple(genome), gait=config, course="paper",
                                                                 seed=seed, physics=physics)
    _, seed_config = load_gait("all_terrain")
    genomes = _generation_genomes(Path(opts.run), opts.generation, opts.ranked) if opts.ranked else []
    for j, genome in enumerate(genomes):
        for i, physics in enumerate(everything):
            specs[("rank", j, i)] = TrialSpec(genome=genome, gait=seed_config, course="paper", seed=0, physics=physics)
    t0 = time.time()
    results = _score(specs, opts.workers)
    wall = time.time() - t0
    out = {"machine": f"{platform.machine()} {os.cpu_count()} cores, Python {platform.python_version()}",
           "workers": opts.workers, "wall_time": wall, "reference": f"{REFERENCE.physics_rate:g} Hz, "
           f"{REFERENCE.solver_iterations} iterations", "settings": {}}
    for i, physics in enumerate(settings):
        name = f"{physics.physics_rate:g} Hz, {physics.solver_iterations} it"
        rows = {}
        for gait_name in GAITS:
            here = [results[("gait", gait_name, s, i)].distance for s in range(opts.seeds)]
            ref = [results[("gait", gait_name, s, len(settings))].distance for s in range(opts.seeds)]
            rows[gait_name] = {"mean": float(np.mean(here)), "sd": float(np.std(here)),
                               "reference_mean": float(np.mean(ref)), "reference_sd": float(np.std(ref)),
                               "ratio": float(np.mean(here) / np.mean(ref)) if np.mean(ref) else float("nan")}
        entry = {"gaits": rows}
        if genomes:
            here = [results[("rank", j, i)].fitness for j in range(len(genomes))]
            ref = [results[("rank", j, len(settings))].fitness for j in range(len(genomes))]
            entry["spearman"] = spearman(here, ref)
            entry["ranked"] = len(genomes)
        out["settings"][name] = entry
    text = json.dumps(out, indent=2)
    print(text)
    if opts.json:
        Path(opts.json).write_text(text + "\n")


if __name__ == "__main__":
    main()
