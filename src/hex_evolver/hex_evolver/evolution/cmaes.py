"""CMA-ES (the `cma` package) behind the Optimizer seam: `hex-evolve --optimizer cmaes`.

CMA-ES searches a continuous space, so the genome is mapped onto one, each gene scaled to
its range (0..1 between GENE_LOW and GENE_HIGH):
- bounded genes (ranges, shifts): coordinates bounded to [0, 1] with cma's own bound
  handling (BoundTransform), so no sample is ever clipped by hand;
- phases (circular): unbounded coordinates, read modulo 1, so 0 and 2 pi are the same point
  and the search can walk across the wrap;
- period multipliers (discrete, {1, 2}): bounded coordinates rounded to the nearest allowed
  value when decoded; CMA-ES sees a step in the fitness where the rounding flips.
The decoded genome goes through the gene space's `repair` (evolution.genes), the same domain
rules as every genome. Fitness is maximised (cma minimises its negative).

The strategy's mean starts at the seed gait; more seed genomes (`--seed-from`) are injected into
generation 0 as they are. Sizes and seeds come from the run's EAConfig: `population` is CMA-ES's lambda,
`generations` the budget, `initial_sigma` its step size in range units, `seed` its stream.
CMA-ES keeps its own random stream (a RandomState given to cma as `randn`, and numpy's
global state swapped in only while cma runs), so a run is reproducible from its seed and
unaffected by anything else that draws random numbers. Its state is checkpointed whole
(the pickled strategy, base64 in the JSON checkpoint: load checkpoints only from run folders
you made).
"""
from __future__ import annotations

from contextlib import contextmanager

import cma
import numpy as np

from .budget import Budget, pickled, unpickled
from .genes import GENE_SPACES, GeneSpace, gene_space
from .paper_ea import EAConfig


class _Normal:
    """cma's `randn` from a stream of this optimizer's own (picklable, so it checkpoints with cma)."""

    def __init__(self, seed: int):
        self.stream = np.random.RandomState(seed)

    def __call__(self, *shape):
        return self.stream.standard_normal(shape)


def encode(genome: np.ndarray, space: GeneSpace = GENE_SPACES["paper"]) -> np.ndarray:
    return (np.asarray(genome, dtype=float) - space.low) / space.span


def decode(x, space: GeneSpace = GENE_SPACES["paper"]) -> np.ndarray:
    z = np.array(x, dtype=float)
    circular = space.circular
    z[circular] = np.mod(z[circular], 1.0)
    return space.repair(space.low + z * space.span)


class CMAES(Budget):
    """ask() the genomes of the current generation, tell() their fitnesses, repeat (an Optimizer)."""

    name = "cmaes"

    def __init__(self, config: EAConfig, seed_genome, more_seeds=()):
        self.config = config
        self.space = space = gene_space(config.genes)
        self.seed_genome = space.validate(seed_genome)
        more = [encode(space.validate(g), space) for g in more_seeds]
        self.generation = 0
        self._asked: list | None = None
        self._global = np.random.RandomState(config.seed).get_state()  # numpy's global stream, while cma runs
        lower = [None if c else 0.0 for c in space.circular]
        upper = [None if c else 1.0 for c in space.circular]
        opts = {"popsize": config.population, "bounds": [lower, upper], "randn": _Normal(config.seed),
                "seed": config.seed + 1,  # cma reads 0 as "seed from the clock"; it seeds numpy's global stream
                "verbose": -9, "verb_log": 0, "verb_disp": 0, "maxiter": np.inf, "tolfun": 0, "tolx": 0,
                "tolfunhist": 0, "tolstagnation": np.inf, "tolflatfitness": np.inf}
        sigma = max(config.initial_sigma, 1e-3)  # CMA-ES needs a positive step size
        with self._numpy_stream():
            self._es = cma.CMAEvolutionStrategy(encode(self.seed_genome, space), sigma, opts)
            if more:  # the other seed genomes are walked in generation 0 as they are (cma's injection)
                self._es.inject(more[:config.population - 1], force=True)

    @contextmanager
    def _numpy_stream(self):
        saved = np.random.get_state()
        np.random.set_state(self._global)
        try:
            yield
        finally:
            self._global = np.random.get_state()
            np.random.set_state(saved)

    def ask(self) -> list[np.ndarray]:
        self._refuse_when_done()
        if self._asked is None:
            with self._numpy_stream():
                self._asked = [np.array(x) for x in self._es.ask()]
        return [decode(x, self.space) for x in self._asked]

    def tell(self, fitnesses, results=None) -> None:
        if self._asked is None:
            raise RuntimeError("tell() before ask(): evaluate the generation ask() returned first")
        fitnesses = np.asarray(fitnesses, dtype=float)
        if fitnesses.shape != (len(self._asked),) or not np.all(np.isfinite(fitnesses)):
            raise ValueError(f"tell() needs {len(self._asked)} finite fitnesses, in ask() order")
        with self._numpy_stream():
            self._es.tell(self._asked, (-fitnesses).tolist())
        self._asked = None
        self.generation += 1

    def state(self) -> dict:
        """Everything needed to continue this run exactly (JSON-serialisable)."""
        kind, keys, pos, has_gauss, cached = self._global
        return {"optimizer": self.name, "generation": self.generation, "config": self.config.as_dict(),
                "seed_genome": self.seed_genome.tolist(),
                "numpy_state": [kind, keys.tolist(), int(pos), int(has_gauss), float(cached)],
                "asked": None if self._asked is None else [x.tolist() for x in self._asked],
                "strategy": pickled(self._es)}

    @classmethod
    def from_state(cls, state: dict) -> "CMAES":
        opt = cls.__new__(cls)
        opt.config = EAConfig(**state["config"])
        opt.space = gene_space(opt.config.genes)
        opt.seed_genome = opt.space.validate(state["seed_genome"])
        opt.generation = int(state["generation"])
        kind, keys, pos, has_gauss, cached = state["numpy_state"]
        opt._global = (kind, np.array(keys, dtype=np.uint32), pos, has_gauss, cached)
        opt._asked = None if state["asked"] is None else [np.array(x) for x in state["asked"]]
        opt._es = unpickled(state["strategy"])
        return opt
