"""The Optimizer seam: ask for a generation's genomes, tell their fitnesses, checkpoint (docs/seams/optimizer.md).

A run (evolution.run) drives any optimizer the same way:

    opt = make_optimizer(name, config, seed_genome, more_seeds)   # or restore_optimizer(checkpoint)
    while not opt.done:
        genomes = opt.ask()                              # valid 24-gene genomes (hex_controller.gait)
        opt.tell(fitnesses, results)                     # in ask() order; higher is better; results: each
                                                         #   genome's trial result dict (MAP-Elites reads its
                                                         #   behaviour from them, the others ignore them)
        checkpoint = opt.state()                         # JSON; restore_optimizer(checkpoint) continues exactly

Generation 0 starts from the seed genomes: the seed gait, and with `--seed-from REPERTOIRE`
the repertoire's genomes too (`more_seeds`; evolution.repertoire).

An optimizer owns its random stream (seeded from its config), so a run is reproducible from
its seed and a resumed run ends exactly as an uninterrupted one.
"""
from __future__ import annotations

import importlib
from typing import Protocol, runtime_checkable

import numpy as np

from .paper_ea import EAConfig


@runtime_checkable
class Optimizer(Protocol):
    name: str  # its key in OPTIMIZERS, stored in every state()
    generation: int  # generations told so far

    @property
    def done(self) -> bool:
        """All generations of the budget have been told."""

    def ask(self) -> list[np.ndarray]:
        """The genomes of the current generation (RuntimeError once done)."""

    def tell(self, fitnesses, results=None) -> object:
        """Their fitnesses, in ask() order, and their trial results (dicts, TrialResult.as_dict);
        ValueError for a wrong count or a non-finite value, RuntimeError before ask(); moves to
        the next generation."""

    def state(self) -> dict:
        """Everything needed to continue exactly, JSON-serialisable, with "optimizer": name."""


OPTIMIZERS = {"paper": "hex_evolver.evolution.paper_ea:PaperEA", "cmaes": "hex_evolver.evolution.cmaes:CMAES",
              "map-elites": "hex_evolver.evolution.map_elites:MAPElites"}
"""Optimizer name -> the class that implements it (imported only when asked for)."""


def check_optimizer(name: str) -> str:
    """`name` if it is a registered optimizer; ValueError listing them otherwise."""
    if name not in OPTIMIZERS:
        raise ValueError(f"unknown optimizer {name!r}; optimizers: {', '.join(OPTIMIZERS)}")
    return name


def _class(name: str):
    module, attr = OPTIMIZERS[check_optimizer(name)].split(":")
    return getattr(importlib.import_module(module), attr)


def make_optimizer(name: str, config: EAConfig, seed_genome, more_seeds=()) -> Optimizer:
    """A new optimizer that starts from `seed_genome` (and `more_seeds`) with the run's budget and
    seed in `config`."""
    return _class(name)(config, seed_genome, more_seeds)


def restore_optimizer(state: dict) -> Optimizer:
    """The optimizer a checkpoint was taken from, continuing exactly (checkpoints before the
    seam existed are the paper's EA)."""
    return _class(state.get("optimizer", "paper")).from_state(state)
