"""A genome in the paper's joint convention (HumaRobotics phantomx_description) runs here as it meant."""
import math

import numpy as np
import pytest

from hex_controller.conventions import PAPER_SIGN, PAPER_ZERO, convert, from_paper, to_paper
from hex_controller.gait import GENE_NAMES, GenomeError, joint_angles
from hex_controller.genome_io import load_gait
from hex_common.robot_model import JOINT_NAMES


def _paper_angles(paper_genome, t, config):
    """The paper's gait equation evaluated in its own joint coordinates, then mapped here joint by joint."""
    here_of_paper = joint_angles(np.array(paper_genome), t, config)  # same equation, paper coordinates
    out = here_of_paper.copy()
    for i, name in enumerate(JOINT_NAMES):
        kind = "femur" if name.startswith("j_thigh") else "tibia" if name.startswith("j_tibia") else None
        if kind:  # q_paper = sign * (q_here - zero)  ->  q_here = zero + sign * q_paper
            out[i] = PAPER_ZERO[kind] + PAPER_SIGN[kind] * here_of_paper[i]
    return out


@pytest.mark.parametrize("gait", ["all_terrain", "flat_tripod"])
def test_a_converted_genome_commands_the_joints_the_paper_genome_meant(gait):
    here, config = load_gait(gait)
    paper = to_paper(here)
    assert from_paper(paper) == pytest.approx(here, abs=1e-12)
    for t in np.linspace(0, 2.5, 37):
        assert joint_angles(from_paper(paper), t, config) == pytest.approx(_paper_angles(paper, t, config), abs=1e-12)


def test_femur_genes_flip_their_phase_and_shift_tibia_genes_only_shift():
    genome = np.array([1.0, 0.5, 0.3, 0.2] * 6)
    out = from_paper(genome)
    femur_phase, femur_shift = GENE_NAMES.index("front_femur_phase"), GENE_NAMES.index("front_femur_shift")
    tibia_phase, tibia_shift = GENE_NAMES.index("front_tibia_phase"), GENE_NAMES.index("front_tibia_shift")
    assert out[femur_phase] == pytest.approx(0.5 + math.pi) and out[femur_shift] == pytest.approx(-0.2 - 0.2217)
    assert out[tibia_phase] == 0.5 and out[tibia_shift] == pytest.approx(0.2 + 0.3997)


def test_a_paper_genome_with_no_equivalent_here_is_refused_naming_the_gene():
    genome = np.array([1.0, 0.5, 0.3, 0.2] * 6)
    genome[GENE_NAMES.index("middle_tibia_shift")] = 0.9  # 0.9 + 0.3997 > 1
    with pytest.raises(GenomeError, match="middle_tibia_shift .* once converted from the paper's convention"):
        from_paper(genome)
    with pytest.raises(ValueError, match="unknown genome convention 'gazebo'"):
        convert(genome, "gazebo")


def test_hex_trial_takes_a_genome_in_the_paper_convention(tmp_path, capsys):
    import json

    import yaml

    from hex_evolver.cli.trial import main

    here, config = load_gait("all_terrain")
    path = tmp_path / "paper.yaml"
    path.write_text(yaml.safe_dump({"genome": to_paper(here).tolist(), "gait": {"frequency": config.frequency,
                                                                                 "coxa_amplitude": config.coxa_amplitude}}))
    assert main(["--genome", str(path), "--genome-convention", "paper", "--course", "flat", "--duration", "2",
                 "--inproc", "--json"]) == 0
    converted = json.loads(capsys.readouterr().out)
    assert main(["--genome", "all_terrain", "--course", "flat", "--duration", "2", "--inproc", "--json"]) == 0
    direct = json.loads(capsys.readouterr().out)
    converted.pop("wall_time"), direct.pop("wall_time")
    assert converted == direct
