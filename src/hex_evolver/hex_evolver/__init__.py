"""The evolver: the paper's EA and its successors, trials, recordings, reports.

Rooms, bottom up; each imports only those below it (tests/test_architecture.py checks):
  spec.py     what a trial is (TrialSpec) and how it fails (TrialFailed)
  recording/  MCAP writer, both trial paths' recorders, metadata, replay, video
  trials/     the in-process trial, the Evaluator seam and its in-process and graph
              evaluators (GraphWorker: the one graph-trial path), protocol client,
              launcher, worker, re-running a recording
  evolution/  the Optimizer seam, the paper's EA, a run's folder: config, resume, records
  report/     a run's analysis (numbers), figures (matplotlib), the report document
  cli/        hex-evolve, hex-trial, hex-replay, hex-report: argument parsing over the rooms
"""
