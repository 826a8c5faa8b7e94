"""hex-evolve (ros2 run hex_evolver evolve): the paper's evolution, over worker graphs or in process."""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from hex_common.contract import HORIZON, MAX_HORIZON, check_horizon, check_namespace
from hex_controller.gait import GenomeError
from hex_controller.genome_io import load_gait
from hex_sim.course import CourseError
from hex_sim.dynamics import load_profile
from hex_sim.world import ENGINES

from hex_evolver.cli import check_applies
from hex_evolver.cli.progress import Progress, duration_text
from hex_evolver.evolution.genes import GENE_SPACES
from hex_evolver.evolution.optimizer import OPTIMIZERS
from hex_evolver.evolution.paper_ea import EAConfig
from hex_evolver.evolution.repertoire import load_repertoire
from hex_evolver.evolution.run import PRESETS, Run, RunConfig
from hex_evolver.evolution.runfiles import measured_time, new_run_folder
from hex_evolver.trials.evaluator import MAX_LOCAL_WORKERS


_RUN_OPTIONS = ("preset", "population", "generations", "duration", "course", "course_seed", "train_seeds",
                "resample_seeds", "aggregate", "test_seeds", "validation_seeds", "randomize", "engine", "seed",
                "seed_gait", "optimizer", "genes", "seed_from", "mutation_sigma", "max_body_contact", "no_record",
                "record_rate", "out", "name")  # what config.json holds: a resumed run keeps its own
_GRAPH_OPTIONS = ("worker", "robot", "horizon", "process_per_node")


def _parse(argv):
    p = _parser()
    opts = p.parse_args(argv)
    try:  # an option that would be silently ignored is refused
        check_applies(p, opts, _RUN_OPTIONS, opts.resume is not None,
                      "--resume continues the run with the settings in its config.json")
        check_applies(p, opts, _GRAPH_OPTIONS, opts.inproc, "it is for worker graphs, and --inproc runs trials "
                                                            "in process")
    except ValueError as err:
        p.error(str(err))
    return opts


_FLAGS = {"population": "--population", "generations": "--generations", "duration": "--duration",
          "mutation_sigma": "--mutation-sigma", "initial_sigma": "--mutation-sigma", "record_rate": "--record-rate",
          "max_body_contact": "--max-body-contact", "course seed": "--course-seed"}


def _flagged(text: str) -> str:
    """`text`, led by the option its first words name (a RunConfig field), if they name one."""
    for field, flag in _FLAGS.items():
        if text.startswith(field + " "):
            return f"{flag}: {text}"
    return text


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="hex-evolve", description=__doc__)
    p.add_argument("--preset", choices=PRESETS, default="small",
                   help="small (default: 10 x 3 generations of 20 s trials, minutes) or paper (200 x 23 of 90 s)")
    p.add_argument("--population", type=int, help="individuals per generation")
    p.add_argument("--generations", type=int, help="generations, the first included")
    p.add_argument("--duration", type=float, help="trial time limit [s]")
    p.add_argument("--course", help="course name or YAML (default paper)")
    p.add_argument("--course-seed", type=int, default=0, help="the course instance (default 0)")
    p.add_argument("--train-seeds", type=int, default=1, metavar="N",
                   help="score every genome on N course seeds, course-seed .. course-seed+N-1 (default 1, the paper's)")
    p.add_argument("--resample-seeds", action="store_true",
                   help="train each generation on N fresh course seeds (never a held-out one) instead of the same N")
    p.add_argument("--aggregate", default="mean", metavar="HOW",
                   help="a genome's fitness over its training seeds: mean (default), min or quantile:Q")
    p.add_argument("--test-seeds", type=int, metavar="K",
                   help="held-out seeds the chosen genome is scored on when the run completes (default: 3 small, "
                        "10 paper; 0: none)")
    p.add_argument("--validation-seeds", type=int, metavar="V",
                   help="held-out seeds that choose the genome among the 3 fittest (default: 2 small, 5 paper; "
                        "0: the fittest)")
    p.add_argument("--randomize", nargs="?", const="phantomx-1", metavar="PROFILE",
                   help="draw each trial's friction, masses, servo strength and command latency from PROFILE (a "
                        "shipped profile, default phantomx-1, or a YAML file; docs/randomization.md), with the "
                        "trial's course seed")
    p.add_argument("--engine", choices=ENGINES, default="pybullet",
                   help="the physics engine of every trial: pybullet (default) or mujoco (docs/seams/world.md)")
    p.add_argument("--seed", type=int, default=0, help="the EA's random seed (default 0)")
    p.add_argument("--seed-gait", default="all_terrain", help="gait generation 0 mutates (default all_terrain)")
    p.add_argument("--optimizer", choices=OPTIMIZERS, default="paper",
                   help="the optimizer (default paper: the paper's EA, two parents per generation; cmaes; map-elites, "
                        "which also writes RUN_DIR/repertoire, one gait per obstacle class)")
    p.add_argument("--genes", choices=GENE_SPACES, default="paper",
                   help="what evolves: paper (the 24 femur and tibia genes, default) or extended (those and the gait's "
                        "frequency and coxa amplitude, bounded so an AX-12A follows the coxa)")
    p.add_argument("--seed-from", metavar="REPERTOIRE",
                   help="start generation 0 from a repertoire's genomes too (a MAP-Elites run's RUN_DIR/repertoire)")
    p.add_argument("--mutation-sigma", type=float, default=0.1, help="Gaussian sigma, fraction of each gene's range")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                   help="local worker graphs started by this run (default: one per core; 0 with --worker)")
    p.add_argument("--worker", action="append", default=[], metavar="NAMESPACE",
                   help="also use the worker graph running under NAMESPACE on this ROS_DOMAIN_ID (repeatable)")
    p.add_argument("--robot", action="append", default=[], metavar="NAMESPACE",
                   help="also run trials on the real PhantomX graph under NAMESPACE (driver, wall-clock "
                        "controller, listener, motion-capture odom); repeatable")
    p.add_argument("--inproc", action="store_true", help="run trials in worker processes without ROS")
    p.add_argument("--cluster", metavar="ADDRESS",
                   help="run the trials on a Dask cluster: tcp://HOST:8786 (`dask scheduler`, then "
                        "`dask worker tcp://HOST:8786 --nthreads 1` on each machine) or local:N (N processes here), "
                        "each cluster worker on a worker graph of its own (with --inproc: in process); "
                        "recordings come back to the run folder")
    p.add_argument("--shared-storage", action="store_true",
                   help="with --cluster: the workers write recordings straight into the run folder, which every "
                        "machine mounts at the same path")
    p.add_argument("--horizon", type=int, default=HORIZON, metavar="TICKS",
                   help=f"worker graphs: control ticks per controller command, 1..{MAX_HORIZON} (default {HORIZON}; "
                        "the same run for every value)")
    p.add_argument("--process-per-node", action="store_true",
                   help="start each local worker as three processes (sim, controller, listener) instead of one")
    p.add_argument("--max-body-contact", type=float, metavar="SECONDS",
                   help="end a trial (body_contact) when the thorax drags this long without a break (default: off, "
                        "as in the paper)")
    p.add_argument("--no-record", action="store_true", help="do not write an MCAP per trial")
    p.add_argument("--live", metavar="[HOST:]PORT", help="serve the best trial so far to the Foxglove app, played "
                   "over and over at real time as the run goes on (ws://127.0.0.1:PORT; 8765: the app's default)")
    p.add_argument("--record-rate", type=float, default=10.0, help="MCAP ticks per second (default 10 of 40)")
    p.add_argument("--out", default="runs", help="parent folder of the run folder (default runs/)")
    p.add_argument("--name", help="run folder name (default evolve-<time>)")
    p.add_argument("--no-report", action="store_true",
                   help="do not write the report (hex-report: figures, report.md) when the run completes")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue an interrupted run with the settings it was started "
                   "with (only how and where trials run may be given: --workers, --inproc, --cluster, --live, ...)")
    return p


def _config(opts) -> RunConfig:
    preset = PRESETS[opts.preset]
    seeds = None
    if opts.seed_from:
        seeds = [g.tolist() for _, g in load_repertoire(opts.seed_from, load_gait(opts.seed_gait)[1])]
    pick = lambda value, key: preset[key] if value is None else value  # noqa: E731  (0 is refused, not defaulted)
    ea = EAConfig(population=pick(opts.population, "population"), generations=pick(opts.generations, "generations"),
                  mutation_sigma=opts.mutation_sigma, initial_sigma=opts.mutation_sigma, seed=opts.seed,
                  genes=opts.genes)
    return RunConfig(ea=ea, seed_gait=opts.seed_gait, course=pick(opts.course, "course"),
                     course_seed=opts.course_seed, duration=pick(opts.duration, "duration"),
                     record=not opts.no_record, record_rate=opts.record_rate,
                     max_body_contact=opts.max_body_contact, optimizer=opts.optimizer, train_seeds=opts.train_seeds,
                     resample_seeds=opts.resample_seeds, aggregate=opts.aggregate, test_seeds=pick(opts.test_seeds, "test_seeds"),
                     validation_seeds=pick(opts.validation_seeds, "validation_seeds"),
                     randomize=load_profile(opts.randomize).as_dict() if opts.randomize else None,
                     seed_from=opts.seed_from, seed_genomes=seeds, engine=opts.engine)


def _showcase(address: str | None):
    if address is None:
        return None
    from hex_evolver.recording.live import LiveView, Showcase, parse_address

    view = LiveView(*parse_address(address))
    print(f"live: {view.url}, the best trial so far (the Foxglove app: Open connection, Foxglove WebSocket; "
          "layout docs/foxglove/hex_trial.json)", flush=True)
    return Showcase(view)


def _watched(progress, showcase, folder: Path):
    """The progress display, and with --live each new best trial offered to the showcase."""
    if showcase is None:
        return progress
    best = [-np.inf]

    def report(generation, done, total, have, elapsed, done_now):
        progress(generation, done, total, have, elapsed, done_now)
        top = max(have.values(), key=lambda r: r["result"]["fitness"])
        trial_file = top.get("trial_file") or (top.get("trials") or [{}])[0].get("trial_file")
        if trial_file and top["result"]["fitness"] > best[0]:
            best[0] = top["result"]["fitness"]
            showcase.offer(folder / trial_file, {"generation": top["generation"], "individual": top["individual"],
                                                 "fitness": top["result"]["fitness"]})
    return report


def _evaluator(opts, decimation: int, cluster=None, record: bool = True):
    if cluster is not None:
        from hex_evolver.trials.dask_cluster import DaskEvaluator, GraphOptions

        graphs = None if opts.inproc else GraphOptions(not opts.process_per_node, opts.horizon, record=record)
        return DaskEvaluator(cluster, decimation, opts.shared_storage, graphs)
    if opts.inproc:
        from hex_evolver.trials.inproc import InprocEvaluator

        return InprocEvaluator(opts.workers, decimation, log=lambda m: print(m, file=sys.stderr))
    from hex_evolver.trials.graph import GraphEvaluator

    return GraphEvaluator(opts.workers, not opts.process_per_node, decimation, remote=tuple(opts.worker),
                          robots=tuple(opts.robot), horizon=opts.horizon, record=record,
                          log=lambda m: print(m, file=sys.stderr))


def _workers(opts, cluster) -> str:
    if cluster is not None:
        return (f"{len(cluster.scheduler_info()['workers'])} Dask worker(s) at {cluster.scheduler.address}"
                + (", in process" if opts.inproc else ", each on a worker graph"))
    return f"{opts.workers + len(opts.worker) + len(opts.robot)} {'process' if opts.inproc else 'graph'} worker(s)"


def _connect(address: str):
    from hex_evolver.trials.dask_cluster import connect

    return connect(address)


def main(argv: list[str] | None = None) -> int:
    opts = _parse(argv)
    cluster = showcase = None
    try:
        if not opts.cluster and (opts.workers < 0 or (opts.workers == 0 and not (opts.worker or opts.robot))
                                 or (opts.inproc and opts.workers < 1)):
            raise ValueError(f"--workers must be at least 1 (or 0 with --worker NAMESPACE), got {opts.workers}")
        if opts.workers > MAX_LOCAL_WORKERS:
            raise ValueError(f"--workers {opts.workers}: at most {MAX_LOCAL_WORKERS} on one machine; for more, "
                             f"--cluster spreads them over machines")
        check_horizon(opts.horizon)
        for option, names in (("--worker", opts.worker), ("--robot", opts.robot)):
            for name in names:
                check_namespace(name, option)
        if opts.resume is not None and not opts.resume.strip():
            raise ValueError("--resume needs the run folder to continue, e.g. --resume runs/evolve-20261216-120000")
        if opts.cluster and (opts.worker or opts.robot):
            raise ValueError("--cluster runs every trial on the cluster: leave out --worker and --robot")
        if opts.shared_storage and not opts.cluster:
            raise ValueError("--shared-storage is for --cluster")
        # every option and file checked before a cluster is contacted (or local:N starts its processes)
        resumed = Run.open(Path(opts.resume)) if opts.resume is not None else None
        if resumed:
            resumed.check_resumable()
        else:
            try:
                (config := _config(opts)).validate()
            except ValueError as err:  # the settings' checks name fields: say which option set it
                raise ValueError(_flagged(str(err))) from None
            new_run_folder(Path(opts.out), opts.name)
        if opts.live is not None and (resumed.config if resumed else config).record is False:
            raise ValueError("--live plays the best trial's recording: leave out --no-record")
        showcase = _showcase(opts.live)
        cluster = _connect(opts.cluster) if opts.cluster else None
        run = resumed or Run.create(Path(opts.out), config, opts.name)
    except (ValueError, GenomeError, CourseError, OSError) as err:
        if cluster is not None:
            cluster.close()
        if showcase is not None:
            showcase.close()
        print(f"hex-evolve: {err}", file=sys.stderr)
        return 2
    c = run.config
    print(f"run {run.folder}: {c.optimizer} optimizer" + (f" over the {c.ea.genes} genes" if c.ea.genes != "paper" else "")
          + f", population {c.ea.population} x {c.ea.generations} generations, "
          f"{c.duration:g} s trials "
          f"on {c.course} (seed {c.course_seed})"
          + (f", dynamics drawn from {c.randomize['name']}" if c.randomize else "") + ", " + _workers(opts, cluster)
          + (" [resumed]" if opts.resume else ""), flush=True)
    t0 = time.monotonic()
    evaluator = None
    try:
        evaluator = _evaluator(opts, c.decimation(), cluster, c.record)
        best = run.execute(evaluator, _watched(Progress(), showcase, run.folder))
    except KeyboardInterrupt:
        print(f"\ninterrupted; finished trials are kept. Continue with: hex-evolve --resume {run.folder}", file=sys.stderr)
        return 130
    except Exception as err:
        print(f"\nhex-evolve: {err}. Finished trials are kept; continue with: hex-evolve --resume {run.folder}",
              file=sys.stderr)
        return 1
    finally:
        if evaluator is not None:
            evaluator.close()
        if showcase is not None:
            showcase.close()
    r, whole = best["result"], ""
    if opts.resume:  # this invocation's time is not the run's
        measured, resumed = measured_time(run.folder)
        whole = f" (the whole run: {duration_text(measured)}, timing.csv" + (
            f"; {resumed} stage(s) counted from their resume)" if resumed else ")")
    print(f"done in {duration_text(time.monotonic() - t0)}{whole}. Best: generation {best['generation']} individual "
          f"{best['individual']}, fitness {r['fitness']:.3f}, distance {r['distance']:.2f} m ({r['end_reason']})")
    if (run.folder / "heldout.json").exists():
        held = json.loads((run.folder / "heldout.json").read_text())
        t, seeds = held["test_summary"], held["seeds"]["test"]
        print(f"held out: the chosen genome ({held['chosen_by']}) walks {t['distance_mean']:.2f} +- "
              f"{t['distance_sd']:.2f} m on test seeds {seeds[0]}-{seeds[-1]}, never used for selection (chosen.yaml)")
    code = 0 if opts.no_report else _report(run.folder, max(1, opts.workers))
    print(f"results in {run.folder}/ (best.yaml, chosen.yaml, heldout.json, generations.csv, timing.csv, individuals.jsonl, "
          "trials/*.mcap" + (", report.md)" if (run.folder / "report.md").exists() else ")"))
    if (run.folder / "repertoire" / "repertoire.json").exists():
        rep = json.loads((run.folder / "repertoire" / "repertoire.json").read_text())
        print(f"repertoire: {run.folder}/repertoire/ ({', '.join(rep['classes'])}; archive {100 * rep['coverage']:.0f} % "
              f"covered); breed from it with --seed-from {run.folder}/repertoire")
    if best.get("trial_file"):
        print(f"watch the best: hex-replay --render {run.folder}/{best['trial_file']} --out best.gif")
    return code


def _report(folder: Path, workers: int) -> int:
    """The run's hex-report; a failure is reported, and the finished run stays as it is."""
    from hex_evolver.report.document import write_report

    try:
        write_report(folder, workers=workers, progress=lambda text: print(f"report: {text}", flush=True))
    except (ValueError, RuntimeError) as err:
        print(f"hex-evolve: the run is complete but its report failed: {err}; retry with hex-report {folder}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
