"""A run with the heading correction (hex-evolve --heading-gain): recorded in every file a run writes,
its trials re-run to the bit, and bad gains refused naming the option."""
import json
from dataclasses import replace

import pytest

from hex_controller.genome_io import dump_gait, load_gait
from hex_evolver.cli.evolve import main as evolve
from hex_evolver.cli.report import main as report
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
    assert report([str(folder), "--unseen", "1", "--workers", "2"]) == 0
    assert "steered by its heading correction (gain 2 per rad of yaw)" in (folder / "report.md").read_text()
    open_loop = json.loads((tmp_path / "y" / "config.json").read_text()) if evolve([
        "--inproc", "--workers", "1", "--population", "2", "--generations", "1", "--duration", "1", "--test-seeds", "0",
        "--validation-seeds", "0", "--no-report", "--no-record", "--out", str(tmp_path), "--name", "y"]) == 0 else None
    assert "heading_gain" not in open_loop and "heading_gain" not in open_loop["gait"]  # reads as it always did


def test_a_steered_run_seeds_from_a_steered_repertoire_and_refuses_an_open_loop_one(tmp_path, capsys):
    genome, gait = load_gait("all_terrain")
    for name, its_gait in (("steered", replace(gait, heading_gain=1.0)), ("open", gait)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "repertoire.json").write_text(json.dumps({"classes": {"step_field": {"file": "s.yaml"}}}))
        (tmp_path / name / "s.yaml").write_text(dump_gait(genome, its_gait))
    run = ["--inproc", "--heading-gain", "1", "--out", "/dev/null/runs"]
    assert evolve([*run, "--seed-from", str(tmp_path / "steered")]) == 2
    assert "--out /dev/null/runs: cannot write the run folder" in capsys.readouterr().err  # past the repertoire
    assert evolve([*run, "--seed-from", str(tmp_path / "open")]) == 2
    assert "s.yaml is a genome for gait" in capsys.readouterr().err


@pytest.mark.parametrize("command, args, message", [
    (evolve, ["--inproc", "--heading-gain", "50", "--out", "/dev/null/runs"],
     "--heading-gain: heading_gain must be in [0, 20] per rad of yaw"),
    (trial, ["--genome", "all_terrain", "--inproc", "--heading-gain", "-1"],
     "--heading-gain: heading_gain must be in [0, 20] per rad of yaw"),
    (evolve, ["--heading-gain", "1", "--horizon", "40", "--out", "/dev/null/runs"],
     "--horizon 40 does nothing here: the gait is steered (heading_gain 1)"),
    (trial, ["--genome", "all_terrain", "--heading-gain", "1", "--horizon", "5"],
     "--horizon 5 does nothing here: the gait is steered (heading_gain 1), which takes one command per tick"),
])
def test_a_bad_heading_gain_or_a_horizon_a_steered_gait_ignores_is_refused_naming_the_option(capsys, command, args,
                                                                                             message):
    assert command(args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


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
