"""Each tick's pose meets the sim's report of the same tick, in tick order, once: whatever the arrival order."""
import numpy as np

from hex_listener.ticks import TickJoiner


def test_poses_and_reports_in_any_interleaving_come_out_paired_in_tick_order_once():
    rng = np.random.default_rng(7)
    for _ in range(200):
        ticks = list(range(0, 30))
        events = [("pose", t) for t in ticks] + [("report", t) for t in ticks]
        events += [(kind, int(rng.integers(0, 30))) for kind in ("pose", "report") for _ in range(5)]  # re-sent ticks
        order = rng.permutation(len(events))
        # each topic is delivered in its own publish order (one reliable publisher each): keep that
        per_topic = {"pose": iter(sorted(t for k, t in events if k == "pose")),
                     "report": iter(sorted(t for k, t in events if k == "report"))}
        joiner, out = TickJoiner(), []
        for i in order:
            kind = events[i][0]
            t = next(per_topic[kind])
            out += joiner.add_pose(t, f"p{t}") if kind == "pose" else joiner.add_report(t, f"r{t}")
        stamps = [s for s, _, _ in out]
        # each topic arrives in tick order, so both halves of tick t come before those of t + 1: every tick pairs
        assert stamps == list(range(30)) and all(p == f"p{s}" and r == f"r{s}" for s, p, r in out)


def test_without_reports_a_pose_passes_at_once_and_a_repeat_does_not():
    joiner = TickJoiner(with_reports=False)
    assert joiner.add_pose(5, "a") == [(5, "a", None)]
    assert joiner.add_pose(5, "a") == [] and joiner.add_report(6, "r") == []


def test_a_report_never_paired_does_not_hold_back_later_ticks_forever():
    joiner = TickJoiner()
    joiner.add_report(1, "r1")  # tick 1's pose is lost
    assert joiner.add_pose(2, "p2") == [] and joiner.add_report(2, "r2") == [(2, "p2", "r2")]
    assert joiner.add_pose(1, "p1") == []  # too late: tick 2 was handed out
