"""MAP-Elites (the `ribs` package, pyribs) behind the Optimizer seam: `hex-evolve --optimizer map-elites`.

MAP-Elites keeps, for every cell of a grid over a behaviour descriptor, the fittest genome
found with that behaviour, and breeds new genomes from the elites of all cells. The descriptor
here is the two ways the evolved gaits fail to transfer (README, "The paper preset, run here"):
    heading    |yaw| at the end of the trial [deg], 0..90 in 10 deg cells (beyond 90 the trial
               has ended by yaw): how straight the gait walks; the bests of the paper preset
               turned past 90 deg on most unseen seeds
    belly      share of the trial with the thorax on the ground, 0..1 in tenths: how much the
               gait leans on its body instead of its feet
So the archive holds the fittest straight, upright walkers beside the fittest crawlers and
turners, and shows what each costs in distance (the report's heatmap). Over several training
seeds both are the mean over the seeds (of |yaw|, not of yaw).

Generation 0 is `population` Gaussian mutations of the seed genomes (round robin over them),
as the paper's EA starts; after it, one iso+line emitter (Vassiliades & Mouret 2018, pyribs'
IsoLineEmitter) draws `population` genomes per generation from the archive's elites. The
search space is the CMA-ES one (evolution.cmaes.encode: genes scaled to their ranges, phases
unbounded and read modulo their period, period multipliers rounded). `tell` needs each
genome's whole trial result, for the descriptor. The archive stores where each elite came from
(generation, individual), so the repertoire (evolution.repertoire) can find its trials.
State: pyribs' scheduler pickled whole (base64 in the JSON checkpoint: load checkpoints only
from run folders you made), with the emitter's and archive's random streams in it.
"""
from __future__ import annotations


import numpy as np
from ribs.archives import GridArchive
from ribs.emitters import IsoLineEmitter
from ribs.schedulers import Scheduler

from .budget import Budget, pickled, unpickled
from .cmaes import decode, encode
from .genes import gene_space
from .paper_ea import EAConfig

MEASURES = ("heading", "belly")
BINS = (9, 10)
RANGES = ((0.0, 90.0), (0.0, 1.0))
LINE_SIGMA = 0.2  # iso+line's directional step, as a share of the distance between two elites (pyribs' default)


def measures(result: dict) -> tuple[float, float]:
    """The behaviour descriptor of one trial result (or a combined one): (|heading| [deg], belly share)."""
    heading = min(abs(float(np.degrees(result.get("heading", 0.0)))), RANGES[0][1])
    elapsed = float(result.get("elapsed", 0.0))
    belly = float(result.get("body_contact_time", 0.0)) / elapsed if elapsed > 0 else 0.0
    return heading, min(max(belly, 0.0), 1.0)


class MAPElites(Budget):
    """ask() the genomes of the current generation, tell() their fitnesses and results (an Optimizer)."""

    name = "map-elites"

    def __init__(self, config: EAConfig, seed_genome, more_seeds=()):
        self.config = config
        self.space = space = gene_space(config.genes)
        self.seeds = [space.validate(seed_genome)] + [space.validate(g) for g in more_seeds]
        self.seed_genome = self.seeds[0]
        self.generation = 0
        self._asked: np.ndarray | None = None
        sigma = max(config.initial_sigma, 1e-3)
        rng = np.random.default_rng(config.seed)
        start = np.array([encode(self.seeds[i % len(self.seeds)], space) for i in range(config.population)])
        self._first = start + rng.normal(0.0, sigma, start.shape)  # generation 0: mutations of the seeds
        archive = GridArchive(solution_dim=len(self.seed_genome), dims=BINS, ranges=RANGES, seed=config.seed,
                              extra_fields={"origin": ((2,), np.int64)})
        bounds = [(None, None) if c else (0.0, 1.0) for c in space.circular]
        emitter = IsoLineEmitter(archive, iso_sigma=max(config.mutation_sigma, 1e-3), line_sigma=LINE_SIGMA,
                                 x0=encode(self.seed_genome, space), bounds=bounds, batch_size=config.population,
                                 seed=config.seed + 1)
        self._scheduler = Scheduler(archive, [emitter])

    @property
    def archive(self) -> GridArchive:
        return self._scheduler.archive

    def ask(self) -> list[np.ndarray]:
        self._refuse_when_done()
        if self._asked is None:
            self._asked = self._first if self.generation == 0 else np.array(self._scheduler.ask())
        return [decode(x, self.space) for x in self._asked]

    def tell(self, fitnesses, results=None) -> None:
        if self._asked is None:
            raise RuntimeError("tell() before ask(): evaluate the generation ask() returned first")
        fitnesses = np.asarray(fitnesses, dtype=float)
        n = len(self._asked)
        if fitnesses.shape != (n,) or not np.all(np.isfinite(fitnesses)):
            raise ValueError(f"tell() needs {n} finite fitnesses, in ask() order")
        if results is None or len(results) != n:
            raise ValueError(f"MAP-Elites needs each genome's trial result for its behaviour ({', '.join(MEASURES)}): "
                             f"tell(fitnesses, results) with {n} results")
        m = np.array([measures(r) for r in results])
        origin = np.array([[self.generation, i] for i in range(n)], dtype=np.int64)
        if self.generation == 0:
            self.archive.add(self._asked, fitnesses, m, origin=origin)
        else:
            self._scheduler.tell(fitnesses, m, origin=origin)
        self._asked = None
        self.generation += 1

    def elites(self) -> list[dict]:
        """Every cell's elite: genome, fitness, measures, cell index and origin (generation, individual)."""
        data = self.archive.data()
        order = np.argsort(data["index"])
        return [{"genome": decode(data["solution"][k], self.space).tolist(), "fitness": float(data["objective"][k]),
                 "measures": dict(zip(MEASURES, map(float, data["measures"][k]))),
                 "cell": [int(v) for v in self.archive.int_to_grid_index([data["index"][k]])[0]],
                 "generation": int(data["origin"][k][0]), "individual": int(data["origin"][k][1])} for k in order]

    def state(self) -> dict:
        return {"optimizer": self.name, "generation": self.generation, "config": self.config.as_dict(),
                "seed_genome": self.seed_genome.tolist(), "seeds": [s.tolist() for s in self.seeds],
                "asked": None if self._asked is None else self._asked.tolist(),
                "first": self._first.tolist() if self.generation == 0 else None,
                "scheduler": pickled(self._scheduler)}

    @classmethod
    def from_state(cls, state: dict) -> "MAPElites":
        opt = cls.__new__(cls)
        opt.config = EAConfig(**state["config"])
        opt.space = gene_space(opt.config.genes)
        opt.seeds = [opt.space.validate(s) for s in state["seeds"]]
        opt.seed_genome = opt.seeds[0]
        opt.generation = int(state["generation"])
        opt._asked = None if state["asked"] is None else np.array(state["asked"])
        opt._first = None if state["first"] is None else np.array(state["first"])
        opt._scheduler = unpickled(state["scheduler"])
        return opt
