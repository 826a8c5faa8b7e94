"""Evaluating many trials at once: in worker processes, or on worker graphs over ROS 2.

Both evaluators take jobs and yield outcomes as trials finish (in any order). A trial's
result does not depend on which worker ran it, so a run is the same with 1 or N workers.
The graph evaluator survives workers that die or stop answering: the trial goes back in
the queue, the worker graph is restarted, and after `max_attempts` failures of the same
trial the outcome carries the error instead.
"""
from __future__ import annotations

import multiprocessing
import queue
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from hex_listener.fitness import TrialResult

from .trial import TrialFailed, TrialSpec, run_inproc


@dataclass
class Job:
    key: tuple  # (generation, individual)
    spec: TrialSpec
    record_path: Path | None = None
    metadata: dict = field(default_factory=dict)
    attempts: int = 0


@dataclass
class Outcome:
    key: tuple
    result: TrialResult | None
    error: str = ""
    worker: str = ""
    wall_time: float = 0.0
    record_path: Path | None = None


_WORLDS: dict = {}


def _inproc_job(args) -> Outcome:
    job, decimation = args
    from hex_sim.world import World

    from .inproc_recording import InprocRecording

    world = _WORLDS.get(job.spec.physics)
    if world is None:
        world = _WORLDS[job.spec.physics] = World(physics=job.spec.physics)
    t0 = time.perf_counter()
    recording = InprocRecording(job.record_path, decimation, job.spec) if job.record_path else None
    try:
        result = run_inproc(job.spec, world, recording.observe if recording else None)
    except Exception as err:  # a physics blow-up, a bad course: reported per trial, the run goes on
        if recording:
            recording.abort()
        return Outcome(job.key, None, f"{type(err).__name__}: {err}", multiprocessing.current_process().name)
    if recording:
        recording.finish(result, job.metadata)
    return Outcome(job.key, result, worker=multiprocessing.current_process().name,
                   wall_time=time.perf_counter() - t0, record_path=job.record_path)


class InprocEvaluator:
    """Trials in `workers` processes, the cores composed in each (no ROS)."""

    def __init__(self, workers: int = 1, decimation: int = 4):
        self.workers, self.decimation = workers, decimation
        self._pool = multiprocessing.get_context("spawn").Pool(workers) if workers > 1 else None

    def run(self, jobs):
        args = [(job, self.decimation) for job in jobs]
        if self._pool is None:
            yield from map(_inproc_job, args)
        else:
            yield from self._pool.imap_unordered(_inproc_job, args)

    def close(self):
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()


class _GraphWorker:
    """One worker graph and the client that drives it, owned by one thread.

    A local worker is a graph this process starts on a domain of its own; a remote one
    (`namespace` given) is a graph already running on this ROS_DOMAIN_ID under that
    namespace: another process, another machine, or a real robot.
    """

    def __init__(self, index: int, single_process: bool, decimation: int, namespace: str | None = None,
                 wait: float = 30.0, robot: bool = False):
        self.name = namespace or f"worker{index}"
        self.namespace, self.single_process, self.decimation, self.wait = namespace, single_process, decimation, wait
        self.robot = robot  # the real PhantomX: no course to set, poses from motion capture, not recorded
        self.restarts = 0
        self._start()

    def _start(self):
        import rclpy
        from rclpy.executors import SingleThreadedExecutor

        from .graph_recording import GraphRecording
        from .launcher import Graph
        from .trial_client import TrialClient

        self.graph = None
        if self.namespace is None:
            self.graph = Graph(single_process=self.single_process)
            self.graph.start()
        self.context = rclpy.Context()
        domain = {"domain_id": self.graph.domain_id} if self.graph else {}
        rclpy.init(context=self.context, **domain)
        node_name = "hex_evolver_" + "".join(c if c.isalnum() else "_" for c in self.name.strip("/"))
        self.node = rclpy.create_node(node_name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        ns = self.namespace or ""
        self.client = TrialClient(self.node, self.executor, namespace=ns, health=self._health, robot=self.robot)
        self.recording = GraphRecording(self.node, ns)
        self.client.wait_for_graph(self.wait)

    def _health(self):
        if self.graph is not None and (dead := self.graph.dead()):
            name, code = next(iter(dead.items()))
            tail = " / ".join(self.graph.log(name).strip().splitlines()[-3:])
            raise TrialFailed(f"{self.name}: the {name} node exited with code {code}: {tail}")

    def run(self, job: Job) -> Outcome:
        t0 = time.perf_counter()
        if self.robot:
            job = Job(job.key, job.spec, None, job.metadata, job.attempts)
        if job.record_path:
            self.recording.begin(job.record_path, self.decimation, job.spec)
        try:
            result = self.client.run(job.spec)
            if result.end_reason == "timeout":  # the graph stalled: not a property of the genome
                raise TrialFailed(f"{self.name}: {result.detail}")
        except TrialFailed:
            self.recording.abort()
            raise
        if job.record_path:
            self.recording.finish(self.client, result, job.metadata)
        return Outcome(job.key, result, worker=self.name, wall_time=time.perf_counter() - t0,
                       record_path=job.record_path)

    def restart(self):
        self.stop()
        self.restarts += 1
        self._start()

    def stop(self):
        try:
            self.executor.shutdown()
            self.node.destroy_node()
            self.context.try_shutdown()
        finally:
            if self.graph is not None:
                self.graph.stop()


class GraphEvaluator:
    """Trials on worker graphs, dispatched as workers free up.

    `workers` local graphs are started, each on its own ROS domain; `remote` names the
    namespaces of graphs already running on this process's ROS_DOMAIN_ID, used as well;
    `robots` the namespaces of real robots (hex_phantomx_driver in the sim's place).
    """

    def __init__(self, workers: int = 1, single_process: bool = False, decimation: int = 4,
                 max_attempts: int = 3, log=print, remote: tuple[str, ...] = (), robots: tuple[str, ...] = ()):
        self.max_attempts, self.log = max_attempts, log
        self.workers = [_GraphWorker(i, single_process, decimation) for i in range(workers)]
        self.workers += [_GraphWorker(len(self.workers) + i, single_process, decimation, namespace=ns)
                         for i, ns in enumerate(remote)]
        self.workers += [_GraphWorker(len(self.workers) + i, single_process, decimation, namespace=ns, robot=True)
                         for i, ns in enumerate(robots)]
        if not self.workers:
            raise ValueError("no workers: give --workers N (N >= 1) or --worker NAMESPACE")

    def run(self, jobs):
        todo: queue.Queue = queue.Queue()
        done: queue.Queue = queue.Queue()
        for job in jobs:
            todo.put(job)
        pending = todo.qsize()
        threads = [threading.Thread(target=self._serve, args=(w, todo, done), daemon=True) for w in self.workers]
        for t in threads:
            t.start()
        try:
            while pending:
                try:
                    outcome = done.get(timeout=1.0)
                except queue.Empty:
                    if not any(t.is_alive() for t in threads):
                        raise TrialFailed(f"every worker failed; {pending} trials were not run")
                    continue
                pending -= 1
                yield outcome
        finally:
            while True:  # on an early exit, the rest of the queue is not run
                try:
                    todo.get_nowait()
                except queue.Empty:
                    break
            for _ in threads:
                todo.put(None)
            for t in threads:
                t.join()

    def _serve(self, worker: _GraphWorker, todo: queue.Queue, done: queue.Queue):
        while (job := todo.get()) is not None:
            try:
                done.put(worker.run(job))
            except Exception as err:  # TrialFailed, or anything else: never lose the job
                job.attempts += 1
                self.log(f"{worker.name}: trial {job.key} failed ({err}); "
                         f"{'retrying' if job.attempts < self.max_attempts else 'giving up'}, restarting the worker")
                if job.attempts < self.max_attempts:
                    todo.put(job)
                else:
                    done.put(Outcome(job.key, None, str(err), worker.name))
                try:
                    worker.restart()
                except Exception as restart_error:  # the worker is gone for good; others go on
                    self.log(f"{worker.name}: could not restart ({restart_error}); it stops taking trials")
                    return

    def close(self):
        for w in self.workers:
            w.stop()
