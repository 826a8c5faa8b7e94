"""A run with the heading correction (hex-evolve --heading-gain): recorded in every file a run writes,
its trials re-run to the bit, and bad gains refused naming the option."""
import json
from dataclasses import replace

import pytest

from hex_controller.genome_io import load_gait
from hex_evolver.cli.evolve import main as evolve
from hex_evolver.cli.transfer import main as transfer
from hex_evolver.cli.trial import main as trial
from hex_evolver.recording.replay import load_recording
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.inproc import run_inproc
from hex_sim.world import PhysicsConfig


def test_a_steered_run_records_its_gain_and_its_trials_and_best_re_run_with_it(tmp_path):
    assert evolve(["--inproc", "--workers", "2", "--population", "4", "--generations", "2", "--duration", "4",
                   "--course", "step_field", "--test-seeds", "0", "--validation-seeds", "0", "--heading-gain", "2",
                   "--no-report", "--out", str(tmp_path), "--name", "x"]) == 0
    folder = tmp_path / "x"
    config = json.loads((folder / "config.json").read_text())
    assert config["heading_gain"] == 2.0 and config["gait"]["heading_gain"] == 2.0
    records = [json.loads(x) for x in (folder / "individuals.jsonl").read_text().splitlines()]
    walked = [r for r in records if "duplicate_of" not in r]
    for r in walked:
        recording = load_recording(folder / r["trial_file"])
        assert recording.metadata["gait"]["heading_gain"] == 2.0
        assert run_inproc(recording.spec()).as_dict() == r["result"]
    _, gait = load_gait(str(folder / "best.yaml"))  # hex-trial --genome takes it, steered as it was evolved
    assert gait.heading_gain == 2.0


@pytest.mark.parametrize("command, args", [
    (evolve, ["--inproc", "--heading-gain", "50", "--out", "/dev/null/runs"]),
    (trial, ["--genome", "all_terrain", "--inproc", "--heading-gain", "-1"]),
])
def test_a_heading_gain_outside_0_to_20_is_refused_naming_the_option(capsys, command, args):
    assert command(args) == 2
    err = capsys.readouterr().err
    assert "--heading-gain: heading_gain must be in [0, 20] per rad of yaw" in err and "Traceback" not in err


def test_hex_transfer_scores_each_gait_open_loop_and_steered_on_the_same_seeds(tmp_path, capsys):
    out = tmp_path / "t.json"
    assert transfer(["--gait", "all_terrain", "--heading-gain", "2", "--course", "step_field", "--seeds", "3-3",
                     "--duration", "12", "--workers", "2", "--json", str(out)]) == 0
    rows = {(r["subject"], r["engine"]): r for r in json.loads(out.read_text())["rows"]}
    steered = "all_terrain, heading gain 2"
    assert set(rows) == {(s, e) for s in ("all_terrain", steered) for e in ("pybullet", "mujoco")}
    assert f"| {steered} |" in capsys.readouterr().out
    genome, gait = load_gait("all_terrain")
    for engine in ("pybullet", "mujoco"):  # the steered row is that gait's own trial, with its gain
        spec = TrialSpec(genome=tuple(genome), gait=replace(gait, heading_gain=2.0), course="step_field", seed=3,
                         duration=12.0, physics=PhysicsConfig(engine=engine))
        assert rows[(steered, engine)]["distances"] == [run_inproc(spec).distance]
        assert rows[(steered, engine)]["distances"] != rows[("all_terrain", engine)]["distances"]
    assert transfer(["--gait", "all_terrain", "--heading-gain", "-2"]) == 2
    assert "--heading-gain: heading_gain must be in" in capsys.readouterr().err
