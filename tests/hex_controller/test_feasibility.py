import math

import pytest

from hex_controller.feasibility import feasibility
from hex_controller.gait import GaitConfig
from hex_controller.genome_io import load_gait


def test_the_shipped_gaits_are_within_what_an_ax12a_can_follow():
    for name in ("flat_tripod", "all_terrain"):
        report = feasibility(*load_gait(name))
        assert report.feasible, report.summary()
        assert report.peak_speed_ratio < 0.9


def test_a_fast_wide_gait_is_reported_with_its_peak_speed():
    genome, _ = load_gait("all_terrain")
    genome[0:4] = [2.0, 0.0, 1.7, 0.0]  # front femur: period 2, full range
    report = feasibility(genome, GaitConfig(frequency=1.0, coxa_amplitude=0.5))
    front = {j.joint: j for j in report.joints}["j_thigh_lf"]
    assert front.peak_speed == pytest.approx(1.7 * 2 * 2 * math.pi, rel=1e-3)
    assert front.speed_ratio == pytest.approx(front.peak_speed / 6.178, rel=1e-3)
    assert not report.feasible and "j_thigh_lf" in report.summary()


def test_a_demand_beyond_the_joint_range_is_reported():
    genome, config = load_gait("all_terrain")
    genome[4:8] = [1.0, 0.0, 1.5, 1.0]  # front tibia swings to 2.5 rad, beyond 1.92
    report = feasibility(genome, config)
    tibia = {j.joint: j for j in report.joints}["j_tibia_lf"]
    assert tibia.high == pytest.approx(2.5, abs=1e-3) and 0 < tibia.out_of_range < 0.5
    assert "leaves the joint range on j_tibia_lf" in report.summary()
