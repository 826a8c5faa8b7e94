"""Running a whole evolution in the tests: a Run executed to its end on in-process workers."""
from hex_evolver.evolution.run import Run, RunConfig
from hex_evolver.trials.inproc import InprocEvaluator


def run_to_end(parent, config: RunConfig, name: str, workers: int = 2) -> Run:
    run = Run.create(parent, config, name)
    evaluator = InprocEvaluator(workers)
    try:
        run.execute(evaluator)
    finally:
        evaluator.close()
    return run
