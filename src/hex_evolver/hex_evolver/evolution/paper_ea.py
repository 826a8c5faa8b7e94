"""The paper's evolutionary algorithm as ask/tell, with DEAP's operators (no rclpy).

- Generation 0: `population` Gaussian mutations of the seed gait; the seed itself is not in it
  (with several seed genomes, `--seed-from`: mutations of each in turn).
- Each generation: parent 1 = the fittest of the first half of the population (in the
  order it was created), parent 2 = the fittest of the second half (an odd population's
  second half has the one more).
- Each child: with probability `mutation_prob` a Gaussian mutation of the fitter parent
  (each gene with probability `gene_mutation_prob`), otherwise a two-point crossover of
  the fitter with the other parent (DEAP's cxTwoPoint; the child is its first offspring).
- No elitism: the parents do not survive into the next generation.
- A period multiplier picked for mutation is drawn anew from {1, 2} (a Gaussian step of
  0.1 of its range would never leave its value); the paper saw period 2 in the first
  generation only, after which it converged to 1.
- After every operator, genes are put back in their domain: phases wrap onto [0, 2 pi),
  periods stay 1 or 2, everything else is clipped to its bounds.

DEAP's operators draw from Python's global `random`. The EA owns its own stream: it loads
its state into `random` around each operator call and takes it back after, so the run is
reproducible from its seed, unaffected by anything else that uses `random`, and its state
is part of the checkpoint.
"""
from __future__ import annotations

import math
import random
from contextlib import contextmanager
from dataclasses import asdict, dataclass

import numpy as np
from deap import tools

from .budget import Budget
from .genes import GENE_SPACES, GeneSpace, gene_space


MAX_POPULATION = 100_000
"""Individuals per generation at most: 500 times the paper's 200, and a checkpoint of tens of MB."""


@dataclass(frozen=True)
class EAConfig:
    population: int = 200  # [-] individuals per generation
    generations: int = 23  # [-] generations evaluated, the first included
    mutation_prob: float = 0.5  # [-] a child is a mutation (else a crossover)
    gene_mutation_prob: float = 0.4  # [-] per gene, in a mutation
    mutation_sigma: float = 0.1  # [-] Gaussian sigma as a fraction of each gene's range
    initial_sigma: float = 0.1  # [-] the same, for generation 0's mutations of the seed
    seed: int = 0  # the EA's random stream
    genes: str = "paper"  # what is evolved (evolution.genes): the paper's 24 genes, or "extended"

    def __post_init__(self):
        gene_space(self.genes)
        if (isinstance(self.population, bool) or not isinstance(self.population, int)
                or not 2 <= self.population <= MAX_POPULATION):
            raise ValueError(f"population must be a whole number from 2 (two halves) to {MAX_POPULATION} (every genome "
                             f"of a generation is held in memory and in the checkpoint), got {self.population!r}")
        if not isinstance(self.generations, int) or self.generations < 1:
            raise ValueError(f"generations must be a whole number of at least 1, got {self.generations!r}")
        for name in ("mutation_prob", "gene_mutation_prob"):
            if not 0 <= getattr(self, name) <= 1:
                raise ValueError(f"{name} must be a probability in [0, 1], got {getattr(self, name)}")
        for name in ("mutation_sigma", "initial_sigma"):  # above 1, nearly every mutated gene lands on a bound
            if not (math.isfinite(getattr(self, name)) and 0 <= getattr(self, name) <= 1):
                raise ValueError(f"{name} must be a fraction of each gene's range in [0, 1], got {getattr(self, name)}")

    def as_dict(self) -> dict:
        return asdict(self)


def repair(genome: np.ndarray, space: GeneSpace = GENE_SPACES["paper"]) -> np.ndarray:
    """Put every gene back in its domain (wrap phases, round periods, clip the rest)."""
    return space.repair(genome)


class PaperEA(Budget):
    """ask() the genomes of the current generation, tell() their fitnesses, repeat (an Optimizer)."""

    name = "paper"

    def __init__(self, config: EAConfig, seed_genome, more_seeds=()):
        self.config = config
        self.space = gene_space(config.genes)
        self.seed_genome = self.space.validate(seed_genome)
        seeds = [self.seed_genome] + [self.space.validate(g) for g in more_seeds]
        self._random = random.Random(config.seed)
        self.generation = 0
        self.population = [self._mutate(seeds[i % len(seeds)], config.initial_sigma) for i in range(config.population)]
        self._asked = False

    def ask(self) -> list[np.ndarray]:
        self._refuse_when_done()
        self._asked = True
        return [g.copy() for g in self.population]

    def tell(self, fitnesses, results=None) -> tuple[int, int]:
        """Breed the next generation from this one's fitnesses; returns the parents' indices."""
        if not self._asked:
            raise RuntimeError("tell() before ask(): evaluate the generation ask() returned first")
        fitnesses = np.asarray(fitnesses, dtype=float)
        if fitnesses.shape != (len(self.population),) or not np.all(np.isfinite(fitnesses)):
            raise ValueError(f"tell() needs {len(self.population)} finite fitnesses, in ask() order")
        half = len(self.population) // 2
        first = int(np.argmax(fitnesses[:half]))
        second = half + int(np.argmax(fitnesses[half:]))
        fitter, other = (first, second) if fitnesses[first] >= fitnesses[second] else (second, first)
        p_fit, p_other = self.population[fitter], self.population[other]
        self.population = [self._child(p_fit, p_other) for _ in range(self.config.population)]
        self.generation += 1
        self._asked = False
        return first, second

    def _child(self, fitter: np.ndarray, other: np.ndarray) -> np.ndarray:
        if self._random.random() < self.config.mutation_prob:
            return self._mutate(fitter, self.config.mutation_sigma)
        with self._deap_random():
            # Lists, not arrays: cxTwoPoint's slice swap aliases numpy views.
            child, _ = tools.cxTwoPoint(fitter.tolist(), other.tolist())
        return self.space.repair(child)

    def _mutate(self, genome: np.ndarray, sigma: float) -> np.ndarray:
        with self._deap_random():
            (mutant,) = tools.mutGaussian(genome.tolist(), mu=0.0, sigma=(sigma * self.space.span).tolist(),
                                          indpb=self.config.gene_mutation_prob)
        for i, allowed in self.space.discrete:
            mutant[i] = genome[i]
            if self._random.random() < self.config.gene_mutation_prob:
                mutant[i] = float(self._random.choice(allowed.tolist()))
        return self.space.repair(mutant)

    @contextmanager
    def _deap_random(self):
        saved = random.getstate()
        random.setstate(self._random.getstate())
        try:
            yield
        finally:
            self._random.setstate(random.getstate())
            random.setstate(saved)

    def state(self) -> dict:
        """Everything needed to continue this run exactly (JSON-serialisable)."""
        version, internal, gauss = self._random.getstate()
        return {"optimizer": self.name, "generation": self.generation, "population": [g.tolist() for g in self.population],
                "random_state": [version, list(internal), gauss], "config": self.config.as_dict(),
                "seed_genome": self.seed_genome.tolist()}

    @classmethod
    def from_state(cls, state: dict) -> "PaperEA":
        ea = cls.__new__(cls)
        ea.config = EAConfig(**state["config"])
        ea.space = gene_space(ea.config.genes)
        ea.seed_genome = ea.space.validate(state["seed_genome"])
        version, internal, gauss = state["random_state"]
        ea._random = random.Random()
        ea._random.setstate((version, tuple(internal), gauss))
        ea.generation = state["generation"]
        ea.population = [np.array(g, dtype=float) for g in state["population"]]
        ea._asked = False
        return ea
