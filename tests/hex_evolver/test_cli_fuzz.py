"""Any command line of hex-evolve or hex-trial is run or refused with exit 2 and a one-line reason,
never a traceback. Every example is kept from starting work: its output goes where nothing can be
written (/dev/null/...), which is checked only after every other option, so what is refused first
is whatever else is wrong."""
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from hex_evolver.cli.evolve import main as evolve
from hex_evolver.cli.trial import main as trial

NUMBERS = ["0", "1", "-1", "3", "2.5", "1e3", "1e9", "100001", "0.01", "nan", "inf", "-inf", "x", ""]
EVOLVE = {
    "--population": NUMBERS, "--generations": NUMBERS, "--duration": NUMBERS, "--course": ["paper", "moon", ""],
    "--course-seed": NUMBERS, "--train-seeds": NUMBERS, "--aggregate": ["mean", "min", "quantile:2", "quantile:x", "avg"],
    "--test-seeds": NUMBERS, "--validation-seeds": NUMBERS, "--engine": ["pybullet", "mujoco", "ode"],
    "--seed": NUMBERS, "--seed-gait": ["all_terrain", "nonexistent", "/dev/null"],
    "--optimizer": ["paper", "cmaes", "map-elites", "ga"], "--genes": ["paper", "extended", "all"],
    "--mutation-sigma": NUMBERS, "--workers": NUMBERS, "--worker": ["ns1", "bad ns!", ""], "--horizon": NUMBERS,
    "--max-body-contact": NUMBERS, "--record-rate": NUMBERS, "--name": ["r", "../up", "", "a/b"],
    "--resume": ["", "/nonexistent/run"], "--seed-from": ["/nonexistent/repertoire"], "--randomize": ["phantomx-1", "moon"],
    "--inproc": None, "--no-record": None, "--resample-seeds": None, "--process-per-node": None,
}
TRIAL = {
    "--course": ["paper", "moon"], "--seed": NUMBERS, "--duration": NUMBERS, "--genome-convention": ["here", "gazebo"],
    "--max-body-contact": NUMBERS, "--randomize": ["phantomx-1", "moon"], "--engine": ["pybullet", "ode"],
    "--timeout": NUMBERS, "--horizon": NUMBERS, "--live-rate": NUMBERS, "--inproc": None, "--single-process": None,
}


def _argv(vocabulary):
    option = st.sampled_from(sorted(vocabulary)).flatmap(
        lambda o: st.just([o]) if vocabulary[o] is None else st.sampled_from(vocabulary[o]).map(lambda v: [o, v]))
    return st.lists(option, max_size=6).map(lambda parts: [x for part in parts for x in part])


def _refused(command, argv, capsys) -> str:
    try:
        code = command(argv)
    except SystemExit as exit_:  # argparse: a value of the wrong type, an option that does nothing
        code = exit_.code
    err = capsys.readouterr().err
    assert code == 2, (argv, code, err)
    assert "Traceback" not in err and err.strip(), (argv, err)
    return err.strip().splitlines()[-1]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(argv=_argv(EVOLVE))
def test_any_hex_evolve_command_line_is_refused_with_a_reason_or_stops_at_the_unwritable_out(capsys, argv):
    last = _refused(evolve, [*argv, "--out", "/dev/null/runs", "--no-report"], capsys)
    assert last.startswith("hex-evolve: "), last


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(argv=_argv(TRIAL), genome=st.sampled_from(["all_terrain", "nonexistent"]))
def test_any_hex_trial_command_line_is_refused_with_a_reason_or_stops_at_the_unwritable_record(capsys, argv, genome):
    last = _refused(trial, ["--genome", genome, *argv, "--record", "/dev/null/t.mcap"], capsys)
    assert last.startswith("hex-trial: "), last


@pytest.mark.parametrize("argv, message", [
    ([], "--out /dev/null/runs: cannot write the run folder"),  # nothing else wrong: stopped at the guard
    (["--inproc", "--population", "3"], "--out /dev/null/runs: cannot write the run folder"),
])
def test_the_guard_itself_is_what_stops_a_good_command_line(capsys, argv, message):
    assert message in _refused(evolve, [*argv, "--out", "/dev/null/runs", "--no-report"], capsys)
