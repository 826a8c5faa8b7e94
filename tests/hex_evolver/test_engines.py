"""The physics engine as configuration: chosen per run and per trial, stored with every trial, and
resimulated in the engine it was recorded with (docs/seams/world.md)."""
import json

import pytest

from hex_evolver.cli.evolve import main as evolve
from hex_evolver.cli.replay import main as replay
from hex_evolver.cli.trial import main as trial
from hex_evolver.recording.replay import load_recording
from hex_sim.world import engine_version


@pytest.fixture(scope="module")
def mujoco_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs")
    assert evolve(["--inproc", "--workers", "1", "--population", "3", "--generations", "2", "--duration", "3",
                   "--course", "step_field", "--no-report", "--test-seeds", "1", "--validation-seeds", "0",
                   "--engine", "mujoco", "--out", str(out), "--name", "mj"]) == 0
    return out / "mj"


def test_a_run_in_mujoco_says_so_in_its_config_its_records_and_its_recordings(mujoco_run):
    config = json.loads((mujoco_run / "config.json").read_text())
    assert config["engine"] == "mujoco" and config["versions"]["mujoco"] == engine_version("mujoco")
    records = [json.loads(line) for line in (mujoco_run / "individuals.jsonl").read_text().splitlines()]
    assert records and {r["engine"] for r in records} == {"mujoco"}
    meta = load_recording(mujoco_run / records[0]["trial_file"]).metadata
    assert meta["physics"]["engine"] == "mujoco" and meta["engine_version"] == engine_version("mujoco")


def test_a_recording_resimulates_in_its_own_engine_to_the_bit_and_differs_in_the_other(mujoco_run, capsys):
    first = next(iter(sorted((mujoco_run / "trials").glob("*.mcap"))))
    assert replay([str(first), "--resimulate"]) == 0
    assert "re-run in mujoco" in capsys.readouterr().out
    assert replay([str(first), "--resimulate", "--engine", "pybullet"]) == 1  # another engine, another trial
    assert "re-run in pybullet" in capsys.readouterr().out


def test_hex_trial_runs_in_either_engine_and_they_differ(capsys):
    args = ["--genome", "all_terrain", "--course", "step_field", "--seed", "2", "--duration", "4", "--inproc", "--json"]
    results = {}
    for engine in ("pybullet", "mujoco"):
        assert trial([*args, "--engine", engine]) == 0
        results[engine] = json.loads(capsys.readouterr().out)
    assert results["mujoco"]["distance"] > 0.2 and results["pybullet"]["distance"] > 0.2  # both walk
    assert results["mujoco"]["distance"] != results["pybullet"]["distance"]


@pytest.mark.parametrize("main, args", [
    (trial, ["--genome", "all_terrain", "--inproc"]),
    (evolve, ["--inproc", "--no-report"])])
def test_an_unknown_engine_is_refused_with_exit_2_naming_the_engines(main, args, capsys):
    with pytest.raises(SystemExit) as exit_:
        main([*args, "--engine", "ode"])
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and "invalid choice: 'ode'" in err and "'pybullet', 'mujoco'" in err
