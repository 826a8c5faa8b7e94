import math

import numpy as np
import pytest

from hex_controller.gait import GENE_HIGH, GENE_LOW, GENE_NAMES, GENES, GaitConfig, GenomeError, joint_angles, joint_speeds, validate_genome
from hex_controller.genome_io import load_gait
from hex_common.robot_model import JOINT_NAMES

GENOME, CONFIG = load_gait("all_terrain")


def angle(joint: str, t: float, genome=GENOME, config=CONFIG) -> float:
    return joint_angles(genome, t, config)[JOINT_NAMES.index(joint)]


def test_the_genome_is_the_papers_24_genes_with_their_bounds():
    assert len(GENES) == 24 and GENE_NAMES[:4] == ("front_femur_period", "front_femur_phase", "front_femur_range", "front_femur_shift")
    assert GENE_NAMES[-1] == "rear_tibia_shift"
    by = {g.name: g for g in GENES}
    assert by["middle_tibia_phase"].circular and (by["middle_tibia_phase"].low, by["middle_tibia_phase"].high) == (0, 2 * math.pi)
    assert (by["rear_femur_range"].low, by["rear_femur_range"].high) == (0, 1.7)
    assert (by["front_tibia_shift"].low, by["front_tibia_shift"].high) == (-1, 1)
    assert by["front_femur_period"].discrete == (1.0, 2.0)


@pytest.mark.parametrize("change, message", [
    (lambda g: g[:23], "has 24 genes"),
    (lambda g: np.r_[g[:5], math.nan, g[6:]], "gene front_tibia_phase is nan"),
    (lambda g: np.r_[g[:2], 1.8, g[3:]], "gene front_femur_range is 1.8 rad; allowed [0.0, 1.7]"),
    (lambda g: np.r_[1.5, g[1:]], "gene front_femur_period is 1.5; it must be one of (1.0, 2.0)"),
    (lambda g: np.r_[g[:3], math.inf, g[4:]], "gene front_femur_shift is inf"),
])
def test_bad_genomes_are_refused_naming_the_gene(change, message):
    with pytest.raises(GenomeError) as err:
        validate_genome(change(GENOME.copy()))
    assert message in str(err.value)


def test_femur_and_tibia_follow_the_papers_sinusoid_relative_to_their_coxa():
    g = GENOME.copy()
    g[0:4] = [2.0, 0.7, 0.4, 0.3]  # front femur: period 2, phase 0.7, range 0.4, shift 0.3
    w = 2 * math.pi * CONFIG.frequency
    for t in (0.0, 0.3, 1.1):
        assert angle("j_thigh_lf", t, g) == pytest.approx(0.4 * math.cos(2 * w * t + 0.7) + 0.3)
        assert angle("j_c1_lf", t, g) == pytest.approx(CONFIG.coxa_amplitude * math.sin(w * t))


def test_tripod_coxa_phases_and_the_right_side_is_the_left_half_a_cycle_later():
    half = 0.5 / CONFIG.frequency
    g = GENOME.copy()
    g[0] = 2.0  # the mirror is a time shift also when the period multiplier is 2
    for t in np.linspace(0, 2, 17):
        lf = angle("j_c1_lf", t)
        assert angle("j_c1_lr", t) == pytest.approx(lf) and angle("j_c1_rm", t) == pytest.approx(lf)
        assert angle("j_c1_lm", t) == pytest.approx(-lf) and angle("j_c1_rf", t) == pytest.approx(-lf)
        for leg in ("f", "m", "r"):
            for kind in ("c1", "thigh", "tibia"):
                assert angle(f"j_{kind}_r{leg}", t, g) == pytest.approx(angle(f"j_{kind}_l{leg}", t + half, g), abs=1e-12)


def test_joint_speeds_are_the_time_derivative_of_the_angles():
    rng = np.random.default_rng(3)
    genome = rng.uniform(GENE_LOW, GENE_HIGH)
    genome[0::4] = rng.integers(1, 3, 6)
    h = 1e-6
    for t in (0.1, 0.77):
        numeric = (joint_angles(genome, t + h, CONFIG) - joint_angles(genome, t - h, CONFIG)) / (2 * h)
        assert joint_speeds(genome, t, CONFIG) == pytest.approx(numeric, abs=1e-5)


def test_gait_config_is_validated():
    with pytest.raises(ValueError, match="frequency"):
        GaitConfig(frequency=0)
    with pytest.raises(ValueError, match="coxa_amplitude"):
        GaitConfig(coxa_amplitude=2.0)
