"""The physics engine as configuration: chosen per run and per trial, stored with every trial, and
resimulated in the engine it was recorded with (docs/seams/world.md)."""
import json
import shutil
import sys

import pytest

from hex_evolver.cli.evolve import main as evolve
from hex_evolver.cli.replay import main as replay
from hex_evolver.cli.report import main as report
from hex_evolver.cli.trial import main as trial
from hex_evolver.cli.transfer import main as transfer
from hex_evolver.recording.replay import load_recording
from hex_sim.course import course_path, load_course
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


def test_hex_transfer_scores_a_run_and_a_gait_in_both_engines_with_the_runs_transfer_ratio(mujoco_run, tmp_path,
                                                                                           capsys):
    out = tmp_path / "transfer.json"
    assert transfer([str(mujoco_run), "--gait", "all_terrain", "--seeds", "100-101", "--duration", "3",
                     "--workers", "1", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| mj chosen | mujoco | pybullet |" in text and "| all_terrain | - | mujoco |" in text
    data = json.loads(out.read_text())
    rows = {(r["subject"], r["engine"]): r for r in data["rows"]}
    assert set(rows) == {(s, e) for s in ("mj chosen", "all_terrain") for e in ("pybullet", "mujoco")}
    assert all(len(r["distances"]) == 2 for r in rows.values())
    assert "| at the incline | reached it |" in text and all(r["reached_incline"] >= r["at_incline"] for r in rows.values())
    (ratio,) = data["transfer"]  # only the evolved gait has a home engine
    assert ratio["from"] == "mujoco" and ratio["to"] == "pybullet"
    assert ratio["ratio"] == pytest.approx(rows[("mj chosen", "pybullet")]["distance_mean"]
                                           / rows[("mj chosen", "mujoco")]["distance_mean"])


def test_hex_transfer_ranks_one_generation_in_both_engines(mujoco_run, capsys):
    assert transfer([str(mujoco_run), "--generation", "1", "--genomes", "3", "--seeds", "100", "--duration", "3",
                     "--workers", "1"]) == 0
    line = capsys.readouterr().out
    from scipy.stats import spearmanr
    from hex_evolver.report.transfer import generation_genomes
    from hex_evolver.spec import TrialSpec
    from hex_evolver.trials.inproc import run_inproc
    from hex_sim.world import PhysicsConfig

    fitness = {e: [run_inproc(TrialSpec(genome=g, gait=gait, course="paper", seed=100, duration=3.0,
                                        physics=PhysicsConfig(engine=e))).fitness
                   for g, gait in generation_genomes(mujoco_run, 1, 3)] for e in ("pybullet", "mujoco")}
    rho = spearmanr(fitness["pybullet"], fitness["mujoco"]).statistic  # the same genomes, walked here in each engine
    assert f"3 genomes of generation 1, course seed 100: Spearman's rho of their fitness, pybullet vs mujoco {rho:.2f}" in line


@pytest.mark.parametrize("args, message", [
    (["--seeds", "0-3"], "--seeds [0] were training seeds of mj chosen"),
    (["--engines", "pybullet"], "--engines needs two different engines or more"),
    (["--engines", "mujoco,mujoco"], "--engines needs two different engines or more"),
    (["--duration", "inf"], "--duration must be a positive number of seconds"),
    (["--course", "moon"], "unknown course 'moon'"),
    (["--json", "/nonexistent/out.json"], "--json /nonexistent/out.json: the folder /nonexistent does not exist"),
    (["--generation", "1", "--genomes", "2"], "--genomes 2: a rank agreement needs at least 3 genomes"),
    (["--engines", "pybullet,ode"], "unknown physics engine 'ode'"),
    (["--seeds", "9-3"], "need 0 <= A <= B"),
    (["--generation", "7"], "has 0 genomes in generation 7")])
def test_hex_transfer_refuses_bad_input_with_exit_2_and_the_reason(mujoco_run, args, message, capsys):
    assert transfer([str(mujoco_run), *args]) == 2
    assert message in capsys.readouterr().err


def test_hex_transfer_refuses_a_folder_that_is_no_run(tmp_path, capsys):
    assert transfer([str(tmp_path)]) == 2
    assert "is not a run folder" in capsys.readouterr().err
    (tmp_path / "config.json").write_text("[1, 2]")
    assert transfer([str(tmp_path), "--generation", "1"]) == 2
    assert "config.json does not describe a run" in capsys.readouterr().err


def test_the_report_of_a_mujoco_run_says_so_and_reruns_its_best_in_mujoco(mujoco_run):
    assert report([str(mujoco_run), "--unseen", "0", "--workers", "1"]) == 0
    text = (mujoco_run / "report.md").read_text()
    assert "in mujoco, EA seed" in text and "--duration 3 --engine mujoco`" in text


def test_a_recording_whose_engine_is_not_installed_is_refused_naming_it(mujoco_run, monkeypatch, capsys):
    first = next(iter(sorted((mujoco_run / "trials").glob("*.mcap"))))
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now raises ImportError
    monkeypatch.delitem(sys.modules, "hex_sim.mujoco_world", raising=False)
    assert replay([str(first), "--resimulate"]) == 2
    assert "physics engine 'mujoco' is not installed here" in capsys.readouterr().err


def test_the_incline_foot_is_a_course_x_so_the_walk_to_it_counts_from_the_start():
    """The goal line (course x 5.9 m) is where it is on the ground: from version 2's start, 0.3 m behind
    the field, a walk must make 6.2 m to end there, and a walk of 5.9 m ends 0.3 m short."""
    from hex_evolver.report.transfer import INCLINE_FOOT, incline_counts
    from hex_listener.fitness import PROGRESS_STEP

    start = load_course("paper").start_x
    assert start == pytest.approx(-0.3)

    def progress(d):  # a trial time per PROGRESS_STEP made
        return [0.5 * k for k in range(1, int(d / PROGRESS_STEP + 1e-9) + 1)]

    far, short, back = INCLINE_FOOT - start + 0.01, INCLINE_FOOT + 0.01, INCLINE_FOOT - start - 0.05
    reached = [progress(far), progress(short), progress(far)]  # the last got there and backed up 6 cm
    assert incline_counts([far, short, back], reached, start) == {"at_incline": 1, "reached_incline": 2}
    assert incline_counts([far, short, back], reached, 0.0) == {"at_incline": 3, "reached_incline": 3}  # version 1


def test_hex_transfer_says_when_a_run_evolved_on_an_older_version_of_the_course_it_scores(mujoco_run, tmp_path, capsys):
    older = tmp_path / "older"
    shutil.copytree(mujoco_run, older, ignore=shutil.ignore_patterns("trials"))
    config = json.loads((older / "config.json").read_text())
    assert config.pop("course_version") == load_course("step_field").version == 2
    (older / "config.json").write_text(json.dumps(config))  # as a run from before versions were stored
    args = ["--course", "step_field", "--seeds", "100", "--duration", "1", "--workers", "1"]
    assert transfer([str(mujoco_run), str(older), *args]) == 0
    text = capsys.readouterr().out
    assert "older chosen evolved on version 1 of course 'step_field'; these walks are on version 2." in text
    assert "mj chosen evolved" not in text
    config["course"] = str(course_path("step_field"))  # a run started with --course PATH: the same file
    (older / "config.json").write_text(json.dumps(config))
    assert transfer([str(older), *args]) == 0
    assert "older chosen evolved on version 1 of course 'step_field'" in capsys.readouterr().out
