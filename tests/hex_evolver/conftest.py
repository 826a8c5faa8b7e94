"""A small real evolution run (in process, recorded), shared by the replay and report tests."""
from pathlib import Path

import pytest

from hex_evolver.cli.evolve import main as evolve

SMALL_RUN = ["--inproc", "--workers", "1", "--population", "4", "--generations", "3", "--duration", "4",
             "--course", "paper", "--no-report", "--test-seeds", "3", "--validation-seeds", "2"]


@pytest.fixture(scope="session")
def small_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs")
    assert evolve([*SMALL_RUN, "--out", str(out), "--name", "small"]) == 0
    return out / "small"
