"""The Evaluator seam's contract (docs/seams/evaluator.md): every evaluator passes the same suite."""
import pytest

from hex_controller.genome_io import load_gait
from hex_sim.course import course_text
from hex_evolver.recording.metadata import trial_metadata
from hex_evolver.recording.replay import load_recording
from hex_evolver.trials.evaluator import Evaluator, Job
from hex_evolver.trials.dask_cluster import DaskEvaluator, GraphOptions, connect
from hex_evolver.trials.graph import GraphEvaluator
from hex_evolver.trials.inproc import InprocEvaluator, run_inproc
from hex_evolver.spec import TrialSpec

EVALUATORS = {
    "inproc, 1 process": lambda: InprocEvaluator(1),
    "inproc, 2 processes": lambda: InprocEvaluator(2),
    "graph, 1 worker": lambda: GraphEvaluator(1, max_attempts=1, log=lambda message: None),
    "dask, a local cluster of 2": lambda: DaskEvaluator(connect("local:2")),
    "dask, worker graphs on a local cluster of 2": lambda: DaskEvaluator(connect("local:2"),
                                                                        graphs=GraphOptions(max_attempts=1)),
}


def _specs():
    for gait, course, seed in [("all_terrain", "flat", 0), ("flat_tripod", "step_field", 1), ("all_terrain", "paper", 2)]:
        genome, config = load_gait(gait)
        yield TrialSpec(genome=tuple(genome), gait=config, course=course, seed=seed, duration=1.5)


SPECS = list(_specs())
REFERENCE = {}


def reference(i):
    if i not in REFERENCE:
        REFERENCE[i] = run_inproc(SPECS[i])
    return REFERENCE[i]


@pytest.fixture(scope="module", params=sorted(EVALUATORS))
def evaluator(request):
    made = EVALUATORS[request.param]()
    yield made
    made.close()
    made.close()  # twice is fine


def test_it_is_an_evaluator_and_yields_one_outcome_per_job_equal_to_the_trial_in_process(evaluator):
    assert isinstance(evaluator, Evaluator)
    jobs = [Job((0, i), spec) for i, spec in enumerate(SPECS)]
    outcomes = list(evaluator.run(jobs))
    assert sorted(o.key for o in outcomes) == [(0, 0), (0, 1), (0, 2)]
    for o in outcomes:
        assert o.error == "" and o.worker and o.wall_time > 0
        assert o.result == reference(o.key[1])  # to the bit, whoever ran it


def test_a_job_with_a_record_path_is_recorded_with_its_metadata(evaluator, tmp_path):
    path = tmp_path / "trial.mcap"
    meta = trial_metadata(SPECS[1], run="contract", generation=0, individual=1, record_rate=10.0)
    (outcome,) = evaluator.run([Job((0, 1), SPECS[1], path, meta)])
    assert outcome.record_path == path and outcome.result == reference(1)
    recording = load_recording(path)
    assert recording.metadata["run"] == "contract" and recording.result() == reference(1)
    assert recording.spec() == SPECS[1]


def test_a_job_that_cannot_run_yields_its_error_and_the_others_still_run(evaluator, tmp_path):
    course = tmp_path / "gone.yaml"
    course.write_text(course_text("flat"))
    doomed = TrialSpec(genome=SPECS[0].genome, gait=SPECS[0].gait, course=str(course), duration=1.5)
    course.unlink()  # the spec was valid when made; the course is gone when the trial runs
    outcomes = {o.key: o for o in evaluator.run([Job((1, 0), doomed), Job((1, 1), SPECS[0])])}
    assert outcomes[(1, 0)].result is None and "gone.yaml" in outcomes[(1, 0)].error
    assert outcomes[(1, 1)].result == reference(0)


def test_a_job_asking_for_another_course_version_than_the_workers_have_yields_an_error_naming_both(evaluator):
    """A worker on another checkout (a Dask machine not updated) must not walk its own terrain silently."""
    stale = TrialSpec(genome=SPECS[2].genome, gait=SPECS[2].gait, course="paper", seed=2, duration=1.5,
                      course_version=1)
    (outcome,) = evaluator.run([Job((2, 0), stale)])
    assert outcome.result is None
    assert "asks for version 1 of course 'paper', but this machine's hex_sim has version 2" in outcome.error
