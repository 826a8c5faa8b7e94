"""Dask's overhead per trial against the local process pool, on the same machine and the same trials.

    python bench/bench_dask.py [--trials 12] [--duration 20] [--workers 2] [--repeats 2]

The same trials (the all-terrain gait on `paper`, course seeds 0..N-1) through InprocEvaluator(W)
and DaskEvaluator on a LocalCluster of W worker processes (the scheduler in this process, as
`dask scheduler` would be on the evolver's machine). Recorded as a run records (MCAP per trial,
shipped back as bytes). Interleaved, best of N; the cluster's start-up is not counted.
"""
from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

from hex_controller.genome_io import load_gait
from hex_evolver.recording.metadata import trial_metadata
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.dask_cluster import DaskEvaluator, connect
from hex_evolver.trials.evaluator import Job
from hex_evolver.trials.inproc import InprocEvaluator
from _cli import count, trial_duration  # bench/_cli.py


def jobs(n: int, duration: float, folder: Path) -> list[Job]:
    genome, gait = load_gait("all_terrain")
    out = []
    for s in range(n):
        spec = TrialSpec(genome=tuple(genome), gait=gait, course="paper", seed=s, duration=duration)
        meta = trial_metadata(spec, run="bench", generation=0, individual=s, record_rate=10.0)
        out.append(Job((0, s), spec, folder / f"t{s}.mcap", meta))
    return out


def timed(evaluator, batch) -> tuple[float, dict]:
    t0 = time.perf_counter()
    results = {o.key: o.result for o in evaluator.run(batch)}
    return time.perf_counter() - t0, results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trials", type=count, default=12)
    ap.add_argument("--duration", type=trial_duration, default=20.0)
    ap.add_argument("--workers", type=count, default=2)
    ap.add_argument("--repeats", type=count, default=2)
    opts = ap.parse_args()
    local, dask = InprocEvaluator(opts.workers), DaskEvaluator(connect(f"local:{opts.workers}"))
    times = {"local pool": [], "dask": []}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for r in range(opts.repeats):
                for name, ev in (("local pool", local), ("dask", dask)):
                    folder = Path(tmp) / f"{name}-{r}"
                    folder.mkdir()
                    wall, results = timed(ev, jobs(opts.trials, opts.duration, folder))
                    times[name].append(wall)
                    if name == "local pool":
                        reference = results
                    elif results != reference:
                        raise SystemExit("the cluster's results differ from the local pool's")
    finally:
        local.close()
        dask.close()
    best = {k: min(v) for k, v in times.items()}
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}; "
          f"{opts.trials} trials of {opts.duration:g} s on paper, {opts.workers} workers, recorded, best of {opts.repeats}")
    print("| evaluator | wall | per trial | / local pool |\n|---|---|---|---|")
    for name, wall in best.items():
        print(f"| {name} | {wall:.2f} s | {wall / opts.trials:.3f} s | {wall / best['local pool']:.3f} |")
    print(f"Dask overhead per trial: {100 * (best['dask'] / best['local pool'] - 1):+.1f} % (same results: yes)")


if __name__ == "__main__":
    main()
