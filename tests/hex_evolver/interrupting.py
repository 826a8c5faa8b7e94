"""An in-process evaluator that stops a run after a given number of outcomes, as Ctrl-C would."""
from hex_evolver.trials.inproc import InprocEvaluator


class StopAfter(InprocEvaluator):
    """Raises KeyboardInterrupt once `left` outcomes have been delivered (None: never)."""

    def __init__(self, left: int | None, workers: int = 1):
        super().__init__(workers)
        self.left, self.delivered = left, 0

    def run(self, jobs):
        for outcome in super().run(jobs):
            yield outcome
            self.delivered += 1
            if self.left is not None and self.delivered >= self.left:
                raise KeyboardInterrupt


def dies_on_a_deadly_key(args):
    """An InprocEvaluator.job_function whose process dies (SIGKILL, as an engine crash or the out-of-memory
    killer would) whenever it runs a job keyed ("deadly", ...), and runs any other job as usual."""
    import os
    import signal

    from hex_evolver.trials.inproc import _inproc_job

    if args[0].key[0] == "deadly":
        os.kill(os.getpid(), signal.SIGKILL)
    return _inproc_job(args)
