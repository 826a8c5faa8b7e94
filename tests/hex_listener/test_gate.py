"""The listener's pose gate as a pure core: which ticks reach the monitor, missed poses, outside ends."""
import math

import numpy as np

from hex_common.contacts import ContactSample, TickReport
from hex_listener.fitness import TrialLimits
from hex_listener.gate import TrialGate

P = 25_000_000
START = 2_000_000_000
UPRIGHT = (0.0, 0.0, 0.0, 1.0)


def report(thorax=0.0):
    return TickReport(ContactSample(np.array([1.0, thorax, 0, 0, 0]), thorax), np.full(18, 30.0), "")


def walk(gate, ticks, with_reports=True, x_per_tick=0.01):
    out = []
    for k in ticks:
        t = START + k * P
        out += gate.pose(t, (k * x_per_tick, 0.0, 0.07), UPRIGHT)
        if with_reports:
            out += gate.report(t, report())
    return out


def test_a_disarmed_gate_takes_nothing():
    gate = TrialGate()
    assert not gate.armed and gate.pose(START, (0, 0, 0), UPRIGHT) == [] and gate.report(START, report()) == []


def test_ticks_before_the_start_and_repeated_ticks_are_not_taken():
    gate = TrialGate(TrialLimits(duration=10.0), START, P)
    assert gate.pose(START - P, (0, 0, 0), UPRIGHT) == []
    assert walk(gate, [0, 1, 1, 2]) == [None, None, None]  # the sim re-sends a tick it waits on
    assert gate.last_tick_ns == START + 2 * P and gate.missed_poses == 0


def test_a_pose_waits_for_its_report_and_a_gap_counts_the_missed_poses():
    gate = TrialGate(TrialLimits(duration=10.0), START, P)
    assert gate.pose(START, (0, 0, 0), UPRIGHT) == []  # no report of tick 0 yet
    assert gate.report(START, report()) == [None]
    walk(gate, [4])
    assert gate.missed_poses == 3


def test_without_a_period_poses_come_at_their_own_rate_and_no_gap_is_counted():
    gate = TrialGate(TrialLimits(duration=10.0), START, None, with_reports=False)
    walk(gate, [0, 3, 7], with_reports=False)
    assert gate.missed_poses == 0 and gate.monitor.summary("x").elapsed == 7 * P / 1e9


def test_the_monitor_ends_the_trial_and_nothing_is_taken_after():
    gate = TrialGate(TrialLimits(duration=0.05), START, P)
    ends = [r for r in walk(gate, range(5)) if r is not None]
    assert len(ends) == 1 and ends[0].end_reason == "time_limit" and not gate.running
    assert walk(gate, [5]) == []


def test_a_blow_up_ends_the_trial_with_the_poses_up_to_the_last_good_tick():
    gate = TrialGate(TrialLimits(duration=10.0), START, P)
    walk(gate, range(3))
    assert gate.sim_blew_up(START - 10 * P, START + 4 * P, "other trial") is None  # not this trial's sim
    assert gate.sim_blew_up(START, START + 4 * P, "diverged") is None  # tick 4 not in yet
    ends = [r for r in walk(gate, [3, 4]) if r is not None]
    assert [r.end_reason for r in ends] == ["blow_up"] and ends[0].detail == "diverged"
    assert math.isclose(ends[0].elapsed, 4 * P / 1e9)


def test_a_blow_up_reported_after_its_last_good_tick_ends_the_trial_at_once():
    gate = TrialGate(TrialLimits(duration=10.0), START, P)
    walk(gate, range(3))
    assert gate.sim_blew_up(START, START + P, "diverged").end_reason == "blow_up"


def test_a_stall_ends_a_running_trial_as_a_timeout_once():
    gate = TrialGate(TrialLimits(duration=10.0), START, P)
    walk(gate, range(2))
    assert gate.stalled("no pose for 5 s").end_reason == "timeout"
    assert gate.stalled("again") is None and gate.monitor.result.detail == "no pose for 5 s"
    assert TrialGate().stalled("disarmed") is None
