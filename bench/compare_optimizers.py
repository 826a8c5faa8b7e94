"""Which helps a gait generalise: optimizers and training settings at an equal budget of trials.

    python bench/compare_optimizers.py [--budget 4600] [--population 200] [--runs 3] [--duration 90]
                                       [--workers 2] [--configs paper,paper-train5,cmaes,map-elites-bred]
                                       [--out runs/compare] [--test-seeds 100-109]

Each configuration evolves on the `paper` course with the same number of trials (`--budget`,
the paper's 4,600 by default), once per optimizer seed (`--runs`, seeds 0, 1, ...):
    paper            the paper's EA, one training seed (the paper's setting)
    paper-train5     the paper's EA, 5 training seeds (mean fitness), population / 5
    paper-random5    the same with --randomize (the phantomx-1 dynamics profile)
    cmaes            CMA-ES, one training seed
    map-elites-bred  MAP-Elites for half the budget, then the paper's EA bred from its
                     repertoire (--seed-from) for the other half
Every run's chosen genome (best of its finalists on its validation seeds) is then walked on
the same test seeds (`--test-seeds`, disjoint from every run's training and validation seeds,
nominal dynamics), so the columns compare like with like: training distance, test distance
mean +- sd, how many test seeds reach the foot of the incline (x >= 5.9 m), wall time.
Writes OUT/comparison.json and OUT/comparison.md (the table) and prints the table.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

from hex_evolver.cli.evolve import main as evolve
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.evaluator import Job
from hex_evolver.trials.inproc import InprocEvaluator
from hex_controller.genome_io import load_gait

INCLINE_FOOT = 5.9  # [m] the foot of the paper course's incline (the goal line)
CONFIGS = ("paper", "paper-train5", "paper-random5", "cmaes", "map-elites-bred")


def _phases(name: str, budget: int, population: int):
    """[(run suffix, hex-evolve options)] of one configuration at `budget` trials."""
    if name == "paper":
        return [("", ["--optimizer", "paper", "--population", str(population)], budget // population)]
    if name in ("paper-train5", "paper-random5"):
        pop = max(2, population // 5)
        extra = ["--randomize"] if name == "paper-random5" else []
        return [("", ["--optimizer", "paper", "--population", str(pop), "--train-seeds", "5", *extra],
                 budget // (5 * pop))]
    if name == "cmaes":
        return [("", ["--optimizer", "cmaes", "--population", str(population)], budget // population)]
    if name == "map-elites-bred":
        half = max(1, budget // (2 * population))
        return [("-archive", ["--optimizer", "map-elites", "--population", str(population)], half),
                ("", ["--optimizer", "paper", "--population", str(population), "--seed-from", "{archive}/repertoire"],
                 max(1, budget // population - half))]
    raise SystemExit(f"unknown configuration {name!r}; use any of {', '.join(CONFIGS)}")


def run_config(name: str, seed: int, opts) -> dict:
    t0 = time.monotonic()
    trials, archive = 0, None
    for suffix, options, generations in _phases(name, opts.budget, opts.population):
        run = f"{name}-s{seed}{suffix}"
        options = [o.replace("{archive}", str(opts.out / archive)) if archive else o for o in options]
        args = ["--inproc", "--workers", str(opts.workers), "--seed", str(seed), "--generations", str(generations),
                "--duration", str(opts.duration), "--course", "paper", "--no-record", "--no-report",
                "--out", str(opts.out), "--name", run, *options]
        if (opts.out / run / "heldout.json").exists():
            pass  # done in an earlier invocation
        elif (opts.out / run / "config.json").exists():
            code = evolve(["--resume", str(opts.out / run), "--inproc", "--workers", str(opts.workers), "--no-report"])
            if code:
                raise SystemExit(f"{run}: hex-evolve --resume exited {code}")
        elif code := evolve(args):
            raise SystemExit(f"{run}: hex-evolve exited {code}")
        records = [json.loads(x) for x in (opts.out / run / "individuals.jsonl").read_text().splitlines()]
        trials += sum(len(r.get("trials", [r])) for r in records if "duplicate_of" not in r)  # walked, not repeats
        archive = run
    held = json.loads((opts.out / archive / "heldout.json").read_text())
    chosen = held["finalists"][held["chosen"]]
    return {"config": name, "seed": seed, "run": archive, "wall_time": time.monotonic() - t0,
            "trials": trials, "genome": chosen["genome"], "training_distance": chosen["training"]["distance"],
            "training_fitness": chosen["training"]["fitness"]}


def test_chosen(rows: list[dict], seeds: list[int], opts) -> None:
    _, gait = load_gait("all_terrain")
    jobs = [Job((r, k), TrialSpec(genome=tuple(row["genome"]), gait=gait, course="paper", seed=s, duration=opts.duration))
            for r, row in enumerate(rows) for k, s in enumerate(seeds)]
    evaluator = InprocEvaluator(opts.workers)
    try:
        for o in evaluator.run(jobs):
            if o.result is None:
                raise SystemExit(f"test trial {o.key} failed: {o.error}")
            rows[o.key[0]].setdefault("test", [None] * len(seeds))[o.key[1]] = o.result.as_dict()
    finally:
        evaluator.close()
    for row in rows:
        d = np.array([t["distance"] for t in row["test"]])
        row.update(test_mean=float(d.mean()), test_sd=float(d.std(ddof=1)) if len(d) > 1 else 0.0,
                   test_at_incline=int((d >= INCLINE_FOOT).sum()))


def table(rows: list[dict], seeds: list[int]) -> str:
    out = [f"| configuration | optimizer seed | training distance [m] | test distance (seeds {seeds[0]}-{seeds[-1]}) "
           f"mean +- sd [m] | test seeds at x >= {INCLINE_FOOT} m | wall time |", "|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['config']} | {r['seed']} | {r['training_distance']:.2f} | {r['test_mean']:.2f} +- "
                   f"{r['test_sd']:.2f} | {r['test_at_incline']} of {len(seeds)} | {r['wall_time'] / 60:.0f} min |")
    for name in dict.fromkeys(r["config"] for r in rows):
        mine = [r for r in rows if r["config"] == name]
        if len(mine) > 1:
            out.append(f"| **{name}**, all seeds | | {np.mean([r['training_distance'] for r in mine]):.2f} | "
                       f"{np.mean([r['test_mean'] for r in mine]):.2f} | "
                       f"{sum(r['test_at_incline'] for r in mine)} of {len(seeds) * len(mine)} | |")
    return "\n".join(out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--budget", type=int, default=4600, help="trials per run (default 4,600, the paper's)")
    p.add_argument("--population", type=int, default=200)
    p.add_argument("--runs", type=int, default=3, help="optimizer seeds per configuration")
    p.add_argument("--duration", type=float, default=90.0)
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--configs", default=",".join(c for c in CONFIGS if c != "paper-random5"))
    p.add_argument("--test-seeds", default="100-109", help="A-B: the common test seeds (default 100-109)")
    p.add_argument("--out", type=Path, default=Path("runs/compare"))
    opts = p.parse_args(argv)
    a, _, b = opts.test_seeds.partition("-")
    seeds = list(range(int(a), int(b or a) + 1))
    opts.out.mkdir(parents=True, exist_ok=True)
    rows = [run_config(name, seed, opts) for name in opts.configs.split(",") for seed in range(opts.runs)]
    test_chosen(rows, seeds, opts)
    text = table(rows, seeds)
    meta = {"command": " ".join([Path(sys.argv[0]).name, *(argv if argv is not None else sys.argv[1:])]),
            "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
            "budget": opts.budget, "population": opts.population, "duration": opts.duration, "test_seeds": seeds}
    (opts.out / "comparison.json").write_text(json.dumps({**meta, "rows": rows}, indent=1))
    (opts.out / "comparison.md").write_text(f"`python bench/{meta['command']}` on {meta['machine']}\n\n{text}\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
