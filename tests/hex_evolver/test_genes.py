"""--genes extended: the gait's frequency and coxa amplitude evolve with the genome (issue 15, item 5)."""
import json
import math

import numpy as np
import pytest

from hex_common.robot_model import ServoSpec
from hex_controller.gait import GaitConfig, GenomeError
from hex_controller.genome_io import load_gait
from hex_evolver.cli.evolve import main as evolve
from hex_evolver.evolution.genes import EXTRA_GENES, GENE_SPACES, coxa_peak_speed
from hex_evolver.recording.replay import load_recording
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.inproc import run_inproc

EXTENDED = GENE_SPACES["extended"]


def test_an_ax12a_can_follow_the_coxa_anywhere_in_the_extended_box():
    frequency, amplitude = EXTRA_GENES
    corner = coxa_peak_speed(frequency.high, amplitude.high)
    assert corner <= ServoSpec().no_load_speed and corner > 0.95 * ServoSpec().no_load_speed  # tight, not timid
    assert amplitude.high < math.radians(81)  # within the coxa's range


def test_a_vector_splits_into_genome_and_gait_and_joins_back_and_bad_genes_are_named():
    genome, gait = load_gait("all_terrain")
    vector = EXTENDED.join(genome, GaitConfig(frequency=1.2, coxa_amplitude=0.4))
    assert vector.shape == (26,)
    back, its_gait = EXTENDED.split(vector, gait)
    np.testing.assert_array_equal(back, genome)
    assert its_gait == GaitConfig(frequency=1.2, coxa_amplitude=0.4)
    assert GENE_SPACES["paper"].split(genome, gait)[1] is gait  # the paper's genes: the run's gait
    with pytest.raises(GenomeError, match="gene frequency is 3.0 Hz; allowed \\[0.25, 1.4\\]"):
        EXTENDED.validate(np.concatenate([genome, [3.0, 0.4]]))
    with pytest.raises(GenomeError, match="a extended genome has 26 genes, got 24"):
        EXTENDED.validate(genome)


def test_an_extended_run_evolves_each_individuals_gait_and_its_files_carry_it(tmp_path):
    assert evolve(["--genes", "extended", "--inproc", "--workers", "2", "--population", "6", "--generations", "2",
                   "--duration", "4", "--course", "step_field", "--test-seeds", "0", "--no-report",
                   "--out", str(tmp_path), "--name", "x"]) == 0
    folder = tmp_path / "x"
    records = [json.loads(x) for x in (folder / "individuals.jsonl").read_text().splitlines()]
    gaits = {(r["gait"]["frequency"], r["gait"]["coxa_amplitude"]) for r in records}
    assert len(gaits) > 1  # the gait is an individual's own
    for f, a in gaits:
        assert EXTRA_GENES[0].low <= f <= EXTRA_GENES[0].high and EXTRA_GENES[1].low <= a <= EXTRA_GENES[1].high
    for r in records:
        if "duplicate_of" not in r:
            recording = load_recording(folder / r["trial_file"])
            assert recording.metadata["gait"] == r["gait"] and len(recording.metadata["genome"]) == 24
            assert run_inproc(recording.spec()).as_dict() == r["result"]  # resimulates with its own gait
    best = max(records, key=lambda r: (r["result"]["fitness"], -r["generation"], -r["individual"]))
    genome, gait = load_gait(str(folder / "best.yaml"))  # hex-trial --genome takes it, gait included
    assert gait == GaitConfig(**best["gait"])
    assert run_inproc(TrialSpec(genome=tuple(genome), gait=gait, course="step_field", duration=4.0)).as_dict() == \
        best["result"]
    assert json.loads((folder / "checkpoint.json").read_text())["config"]["genes"] == "extended"
