"""The same 90 s trial through the node graph and in process, side by side, and messages per tick.

    python bench/bench_trial.py [--repeats 3] [--course paper] [--gait all_terrain] [--horizons 1,40]
                                [--heading-gain G]

With --heading-gain the same gait is also run steered (the closed loop: the controller waits for
each tick's pose, so the client forces horizon 1), in process and through two graphs of its own (a
controller that has run a steered gait stays subscribed to odom), and each steered row is set
against the steered in-process trial of the same run.

Graph wall time counts from the first service call of the trial to its result (the
graph is started and discovered beforehand); start-up is reported separately. CPU time
(user + system, from /proc for the graph's processes plus this client process) is the figure
that survives a noisy VM, whose wall times vary by 30 % between runs. The three
modes are interleaved and the best of N kept, on this noisy 2-core machine.
"""
from __future__ import annotations

import argparse
import os
import platform
import time
from dataclasses import replace

import rclpy
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

from hex_common.contract import CONTROL_RATE, check_horizon
from hex_controller.gait import GenomeError
from hex_controller.genome_io import load_gait
from hex_evolver.trials.client import TrialClient
from hex_evolver.trials.inproc import run_inproc
from hex_evolver.trials.launcher import Graph
from hex_evolver.spec import TrialSpec
from hex_sim.course import CourseError, load_course
from _cli import count  # bench/_cli.py

TOPICS = {"/clock": Clock, "joint_states": JointState, "odom": Odometry, "sim/tick_report": DiagnosticArray,
          "joint_commands": JointTrajectory, "listener/status": DiagnosticStatus, "sim/status": DiagnosticStatus}


class GraphSession:
    """A started graph with a client node on its domain; optionally counting every topic's messages."""

    def __init__(self, single_process: bool, count: bool = False, horizon: int = 1):
        t0 = time.perf_counter()
        self.graph = Graph(single_process=single_process)
        self.graph.start()
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=self.graph.domain_id)
        self.node = rclpy.create_node("bench", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.counts = {t: 0 for t in TOPICS}
        if count:
            for topic, kind in TOPICS.items():
                self.node.create_subscription(kind, topic, lambda _m, t=topic: self.counts.__setitem__(t, self.counts[t] + 1), 1000)
        self.client = TrialClient(self.node, self.executor, horizon=horizon)
        self.client.wait_for_graph()
        self.startup = time.perf_counter() - t0

    def cpu(self) -> float:
        """CPU seconds (user + system) used so far by the graph's processes and this client process."""
        graph = 0
        for p in self.graph.processes.values():
            fields = open(f"/proc/{p.pid}/stat").read().rsplit(")", 1)[1].split()
            graph += int(fields[11]) + int(fields[12])  # utime, stime [clock ticks]
        return graph / os.sysconf("SC_CLK_TCK") + time.process_time()

    def run(self, spec: TrialSpec) -> tuple[float, float, object]:
        t0, c0 = time.perf_counter(), self.cpu()
        result = self.client.run(spec)
        return time.perf_counter() - t0, self.cpu() - c0, result

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        self.context.try_shutdown()
        self.graph.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=count, default=3)
    parser.add_argument("--course", default="paper")
    parser.add_argument("--gait", default="all_terrain")
    parser.add_argument("--horizons", default="1,40", help="controller horizons [ticks] to compare, comma-separated")
    parser.add_argument("--heading-gain", type=float, default=0.0, metavar="G",
                        help="also run the gait steered at this heading gain [1/rad] (default 0: open loop only)")
    opts = parser.parse_args()
    try:
        genome, config = load_gait(opts.gait)
        load_course(opts.course)
        horizons = [check_horizon(int(h) if h.strip().isdigit() else h) for h in opts.horizons.split(",")]
        steered = replace(config, heading_gain=opts.heading_gain)
    except (ValueError, GenomeError, CourseError) as err:
        parser.error(str(err))
    spec = TrialSpec(genome=tuple(genome), gait=config, course=opts.course, seed=0, duration=90.0)
    sessions = {f"graph, {n}, horizon {h}": GraphSession(single, horizon=h)
                for h in horizons for n, single in (("3 processes", False), ("1 process", True))}
    # (row, spec, session or None for in process); a steered trial runs at horizon 1 whatever the session's
    runs = [("in process", spec, None), *((name, spec, session) for name, session in sessions.items())]
    reference = {name: "in process" for name, _, _ in runs}  # each row's in-process baseline
    if steered.closed_loop:
        tag = f"steered G={opts.heading_gain:g}"
        for n, single in (("3 processes", False), ("1 process", True)):
            sessions[f"graph, {n}, {tag}"] = GraphSession(single, horizon=1)
        runs += [(f"in process, {tag}", replace(spec, gait=steered), None),
                 *((name, replace(spec, gait=steered), session) for name, session in sessions.items() if tag in name)]
        reference.update({name: f"in process, {tag}" for name, _, _ in runs if tag in name})
    times = {name: [] for name, _, _ in runs}
    cpu = {name: [] for name in times}
    results = {}
    try:
        for _ in range(opts.repeats):
            for name, run_spec, session in runs:
                if session is None:
                    t0, c0 = time.perf_counter(), time.process_time()
                    results[name] = run_inproc(run_spec)
                    wall, used = time.perf_counter() - t0, time.process_time() - c0
                else:
                    wall, used, results[name] = session.run(run_spec)
                times[name].append(wall)
                cpu[name].append(used)
        startups = {name: s.startup for name, s in sessions.items()}
    finally:
        for s in sessions.values():
            s.close()
    counter = GraphSession(False, count=True, horizon=max(map(int, opts.horizons.split(","))))
    try:
        counter.run(spec)
        counter.client.spin_until(lambda: False, 1.0)
        counts = dict(counter.counts)
    finally:
        counter.close()
    ticks = round(results["in process"].elapsed * CONTROL_RATE) + 1
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}; "
          f"{opts.gait} on {opts.course}, seed 0, {results['in process'].elapsed:.0f} s trial, best of {opts.repeats}")
    print("\n| mode | trial wall | / its in-process trial | CPU (all processes) | / its in-process trial | start-up "
          "| same result |")
    print("|---|---|---|---|---|---|---|")
    for name, ts in times.items():
        base = reference[name]
        same = "yes" if results[name] == results[base] else "NO"
        startup = f"{startups[name]:.1f} s" if name in startups else "-"
        print(f"| {name} | {min(ts):.2f} s | {min(ts) / min(times[base]):.2f} | {min(cpu[name]):.2f} s | "
              f"{min(cpu[name]) / min(cpu[base]):.2f} | {startup} | {same} |")
    print(f"\nmessages per control tick ({ticks} ticks, counted by a subscriber on every topic):")
    print("| topic | messages | per tick |\n|---|---|---|")
    for topic, n in counts.items():
        print(f"| {topic} | {n} | {n / ticks:.2f} |")
    per_tick = sum(counts[t] for t in ("/clock", "joint_states", "odom", "sim/tick_report", "joint_commands")) / ticks
    print(f"| total on the lockstep path | | {per_tick:.2f} |")


if __name__ == "__main__":
    main()
