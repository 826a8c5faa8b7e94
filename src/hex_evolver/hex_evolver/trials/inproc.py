"""Trials with the cores composed in this process (no ROS): one trial, and the in-process evaluator.

`run_inproc` composes the cores in exactly the order the node graph runs them: the pose of
tick k goes to the monitor, then the gait's command for tick k (with the heading correction, from
that pose's yaw) steps the world. Trial time
is the shared integer-nanosecond time base, so the graph (trials.graph) and this function
give the same result to the bit.
"""
from __future__ import annotations

import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool

import numpy as np

from hex_common.frames import roll_pitch_yaw
from hex_common.timebase import control_period_ns, trial_time
from hex_controller.gait import joint_angles
from hex_listener.fitness import FitnessMonitor, TrialResult
from hex_sim.world import PhysicsBlowUp, World, make_world

from .evaluator import Outcome
from hex_evolver.spec import TrialSpec


def run_inproc(spec: TrialSpec, world: World | None = None, observer=None) -> TrialResult:
    """Run the trial with the cores composed in this process (a World is made if none is given).

    `observer(tick, state, command)`, if given, sees every tick's state and the command that
    follows it (None on the last tick): the hook for recording.
    """
    if world is None:
        with make_world(physics=spec.physics) as own:
            return run_inproc(spec, own, observer)
    if world.physics != spec.physics:
        raise ValueError("the World's physics differ from the trial's; make the World with spec.physics")
    genome = np.array(spec.genome)
    monitor = FitnessMonitor(spec.limits())
    period_ns = control_period_ns(spec.physics.control_rate)
    state = world.reset(spec.load_course(), spec.seed, spec.dynamics)
    tick = 0
    while True:
        t = trial_time(tick * period_ns)
        result = monitor.update(t, state.base_position, state.base_orientation, state.report)
        if result is not None:
            if observer is not None:
                observer(tick, state, None)
            return result
        heading = roll_pitch_yaw(state.base_orientation)[2] if spec.gait.closed_loop else 0.0
        command = joint_angles(genome, t, spec.gait, heading)
        if observer is not None:
            observer(tick, state, command)
        try:
            state = world.step(command)
        except PhysicsBlowUp as err:  # the genome's outcome, as the graph's listener reports it too
            return monitor.end("blow_up", str(err))
        tick += 1


_WORLDS: dict = {}  # per worker process: one World per physics configuration, reused across trials


def _inproc_job(args) -> Outcome:
    job, decimation = args
    from hex_evolver.recording.inproc import InprocRecording

    world = _WORLDS.get(job.spec.physics)
    if world is None:
        world = _WORLDS[job.spec.physics] = make_world(physics=job.spec.physics)
    t0 = time.perf_counter()
    recording = InprocRecording(job.record_path, decimation, job.spec) if job.record_path else None
    try:
        result = run_inproc(job.spec, world, recording.observe if recording else None)
    except Exception as err:  # a bad course, an engine error: reported per trial, the run goes on
        if recording:
            recording.abort()
        return Outcome(job.key, None, f"{type(err).__name__}: {err}", multiprocessing.current_process().name)
    if recording:
        recording.finish(result, job.metadata)
    return Outcome(job.key, result, worker=multiprocessing.current_process().name,
                   wall_time=time.perf_counter() - t0, record_path=job.record_path)


def _exit_with_parent() -> None:
    """A pool process's initializer: it exits when the evolver does, even one killed outright (a spawn
    worker would otherwise wait on its call queue for ever)."""
    import os
    import threading
    from multiprocessing.connection import wait

    parent = multiprocessing.parent_process()

    def exit_when_it_ends():
        wait([parent.sentinel])
        os._exit(0)

    if parent is not None:
        threading.Thread(target=exit_when_it_ends, daemon=True).start()


class InprocEvaluator:
    """Trials in `workers` processes, the cores composed in each (no ROS; `workers` 1: in this process).

    A pool process that dies (killed, out of memory, a crash in an engine) costs the batch's unfinished
    trials a re-run in a new pool; if that pool dies too, they run one at a time, so that a trial that
    kills its process is known: after `max_attempts` deaths alone it yields an Outcome with the error
    (the evaluator contract), and the others run on.
    """

    job_function = staticmethod(_inproc_job)  # what each process runs (a test puts one that dies in its place)

    def __init__(self, workers: int = 1, decimation: int = 4, max_attempts: int = 3, log=lambda message: None):
        """`log(message)` is told of each process death and what it costs."""
        self.workers, self.decimation, self.max_attempts, self.log = workers, decimation, max_attempts, log
        self._pool, self._processes = None, {}  # the pool, and every process it started (pid -> Process)

    def run(self, jobs):
        if self.workers == 1:
            yield from (self.job_function((job, self.decimation)) for job in jobs)
            return
        unfinished = list(jobs)
        for _ in range(2):  # all together, then once more together what a death cut short
            if unfinished:
                unfinished = yield from self._together(unfinished)
        for job in unfinished:  # a pool died twice: the rest one by one, so a death names its trial
            yield self._alone(job)

    def _submit(self, job):
        """The job's future on a live pool (one is made if there is none, or if a process died since)."""
        if self._pool is not None and self._pool._broken:  # private API: set when a process died
            self._terminate()
        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"),
                                             initializer=_exit_with_parent)
            self._processes = {}
        future = self._pool.submit(self.job_function, (job, self.decimation))
        self._processes.update(self._pool._processes or {})  # private API; the pool forgets them when one dies
        return future

    def _together(self, jobs):
        """Run `jobs` on the whole pool, yielding their outcomes; returns those a process death cut short."""
        futures, unfinished = {}, []
        for job in jobs:
            try:
                futures[self._submit(job)] = job
            except BrokenProcessPool:  # a process died while the batch was being handed out
                unfinished.append(job)
        try:
            for future in as_completed(futures):
                try:
                    outcome = future.result()
                except BrokenProcessPool:  # running or queued when a process died
                    unfinished.append(futures[future])
                    continue
                yield outcome
        finally:
            for future in futures:  # on an early exit nothing more is started
                future.cancel()
        if unfinished:
            self.log(f"a trial process died ({self._deaths()}); its batch's {len(unfinished)} unfinished trials run again")
        return sorted(unfinished, key=lambda job: job.key)

    def _deaths(self) -> str:
        """How the pool's processes died. The pool reaps them in its own thread (a code may come a moment
        late) and ends the survivors with SIGTERM, which is not counted."""
        deadline = time.monotonic() + 1.0
        while not (codes := [p.exitcode for p in self._processes.values() if p.exitcode not in (None, 0, -15)]):
            if time.monotonic() > deadline:
                return "exit unknown"
            time.sleep(0.01)
        return ", ".join(f"killed by signal {-c}" if c < 0 else f"exit code {c}" for c in codes)

    def _alone(self, job) -> Outcome:
        while True:
            try:
                return self._submit(job).result()
            except BrokenProcessPool:
                job.attempts += 1
                self.log(f"trial {job.key}: its process died running it alone ({self._deaths()}), "
                         f"{job.attempts} of {self.max_attempts} times")
                if job.attempts >= self.max_attempts:
                    return Outcome(job.key, None, f"its trial process died each of {job.attempts} times it ran it "
                                   "alone (killed, out of memory, or a crash in the physics engine)", "inproc")

    def _terminate(self) -> None:
        """Stop the pool now: a trial in flight is not waited for."""
        pool, processes = self._pool, list(self._processes.values())  # Python < 3.14 has no terminate_workers()
        pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(5)
            if process.is_alive():
                process.kill()
                process.join()
        self._pool = None

    def close(self):
        if self._pool is not None:
            self._terminate()
