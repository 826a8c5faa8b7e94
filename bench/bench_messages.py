"""What one control tick's messages cost a worker graph, against the physics of that tick.

    python bench/bench_messages.py [--ticks 3600] [--repeats 5]

For each message of the lockstep path: building it and serializing it as the sim publishes it
(rclpy.serialization, the conversion publish() does before the middleware), and deserializing it
as its subscriber takes it (plus the listener's parsing of the tick report). The baseline is a
PyBullet World step of the same tick on the `paper` course, measured in the same run; also the
27-value tick report this project sent until 2026-12-16, rebuilt here as the baseline of the
5-value one. Interleaved, best of N, microseconds per tick.
"""
from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from hex_common.contacts import LINK_KINDS
from hex_common.messages import joint_state_msg, odometry_msg, tick_report_from_msg, tick_report_msg, time_msg
from hex_common.robot_model import JOINT_NAMES
from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_sim.course import load_course
from hex_sim.world import make_world
from _cli import count  # bench/_cli.py


def old_tick_report(report, stamp) -> DiagnosticArray:
    """The 27-value report of before (two statuses, a KeyValue per float)."""
    c = report.contacts
    contacts = [KeyValue(key=f"{k}_impulse", value=repr(float(v))) for k, v in zip(LINK_KINDS, c.impulse)]
    contacts += [KeyValue(key="thorax_time", value=repr(c.thorax_time)),
                 KeyValue(key="self_contact_time", value=repr(c.self_contact_time))]
    servos = [KeyValue(key=n, value=repr(float(t))) for n, t in zip(JOINT_NAMES, report.servo_temperatures)]
    servos.append(KeyValue(key="shutdown", value=report.shutdown))
    msg = DiagnosticArray(status=[DiagnosticStatus(name="hex_sim/contacts", values=contacts),
                                  DiagnosticStatus(name="hex_sim/servos", values=servos)])
    msg.header.stamp = stamp
    return msg


def old_parse(msg: DiagnosticArray):
    by_name = {s.name: {kv.key: kv.value for kv in s.values} for s in msg.status}
    contacts, servos = by_name["hex_sim/contacts"], by_name["hex_sim/servos"]
    return ([float(contacts[f"{k}_impulse"]) for k in LINK_KINDS], [float(servos[n]) for n in JOINT_NAMES])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ticks", type=count, default=3600)
    ap.add_argument("--repeats", type=count, default=5)
    opts = ap.parse_args()
    genome, gait = load_gait("all_terrain")
    world = make_world()
    state = world.reset(load_course("paper"), seed=0)
    states = []
    for k in range(opts.ticks):  # the states of a real trial, so the messages carry real numbers
        state = world.step(joint_angles(np.asarray(genome), k / 40.0, gait))
        states.append(state)
    stamps = [time_msg(10**9 + k * 25_000_000) for k in range(opts.ticks)]
    joint, odom = JointState(), Odometry()

    def physics():
        world.reset(load_course("paper"), seed=0)
        for k in range(opts.ticks):
            world.step(joint_angles(np.asarray(genome), k / 40.0, gait))

    def send_take(make, kind, parse=None):
        def run():
            for s, t in zip(states, stamps):
                msg = deserialize_message(serialize_message(make(s, t)), kind)
                if parse is not None:
                    parse(msg)
        return run

    cases = {
        "physics tick (PyBullet World.step, the baseline)": physics,
        "/clock": send_take(lambda s, t: Clock(clock=t), Clock),
        "joint_states (built anew, as before)": send_take(lambda s, t: joint_state_msg(s, t), JointState),
        "joint_states (the publisher's own message filled again)": send_take(
            lambda s, t: joint_state_msg(s, t, joint), JointState),
        "odom (built anew, as before)": send_take(lambda s, t: odometry_msg(s, t), Odometry),
        "odom (filled again)": send_take(lambda s, t: odometry_msg(s, t, odom), Odometry),
        "sim/tick_report, 27 values (before)": send_take(lambda s, t: old_tick_report(s.report, t), DiagnosticArray,
                                                         old_parse),
        "sim/tick_report, 5 values (now)": send_take(lambda s, t: tick_report_msg(s.report, t), DiagnosticArray,
                                                     tick_report_from_msg),
    }
    best = {name: float("inf") for name in cases}
    for _ in range(opts.repeats):
        for name, run in cases.items():
            t0 = time.perf_counter()
            run()
            best[name] = min(best[name], (time.perf_counter() - t0) / opts.ticks * 1e6)
    base = best["physics tick (PyBullet World.step, the baseline)"]
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, python {platform.python_version()}; "
          f"{opts.ticks} ticks of the all-terrain gait on paper, best of {opts.repeats}")
    print("\n| per control tick | us | / physics tick |\n|---|---|---|")
    for name, us in best.items():
        print(f"| {name} | {us:.1f} | {us / base:.3f} |")
    before = sum(best[n] for n in ("/clock", "joint_states (built anew, as before)", "odom (built anew, as before)",
                                   "sim/tick_report, 27 values (before)"))
    now = sum(best[n] for n in ("/clock", "joint_states (the publisher's own message filled again)",
                                "odom (filled again)", "sim/tick_report, 5 values (now)"))
    print(f"| **lockstep path before** (clock, joint_states, odom, 27-value report) | {before:.1f} | {before / base:.3f} |")
    print(f"| **lockstep path now** (clock, joint_states and odom filled again, 5-value report) | {now:.1f} | "
          f"{now / base:.3f} |")


if __name__ == "__main__":
    main()
