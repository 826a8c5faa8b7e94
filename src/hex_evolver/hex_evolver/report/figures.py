"""The report's PNG figures (matplotlib, Agg backend: no display needed)."""
from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hex_controller.gait import GENES  # noqa: E402

from hex_evolver.report.analysis import GeneCorrelation, GenerationStats, LegTrajectory, SeedResult, normalised_genes  # noqa: E402

_DPI = 110
_BEST, _MEAN, _ACCENT = "#1f5fa8", "#9aa5b1", "#d1495b"


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)
    return path


def _per_generation(stats: list[GenerationStats], left: dict, path: Path) -> Path:
    """Two panels over the generations: `left` (best and mean of one figure) and distance beside it."""
    g = [s.generation for s in stats]
    fig, (ax_l, ax_d) = plt.subplots(1, 2, figsize=(10, 3.8))
    ax_l.plot(g, [getattr(s, f"best_{left['field']}") for s in stats], "o-", color=_BEST, label="fittest individual")
    ax_l.plot(g, [getattr(s, f"mean_{left['field']}") for s in stats], "s--", color=_MEAN, label="population mean")
    ax_l.set(xlabel="generation", **left["axes"])
    ax_d.plot(g, [s.best_distance for s in stats], "o-", color=_BEST, label="fittest individual")
    ax_d.plot(g, [s.max_distance for s in stats], "^:", color=_ACCENT, label="furthest individual")
    ax_d.plot(g, [s.mean_distance for s in stats], "s--", color=_MEAN, label="population mean")
    ax_d.set(xlabel="generation", ylabel="distance walked [m]", title="Distance per generation")
    for ax in (ax_l, ax_d):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.xaxis.get_major_locator().set_params(integer=True)
    return _save(fig, path)


def fitness_and_distance(stats: list[GenerationStats], path: Path) -> Path:
    return _per_generation(stats, {"field": "fitness", "axes": {
        "ylabel": "fitness F = 0.95 D + 0.05 S", "title": "Fitness per generation"}}, path)


def stability_and_distance(stats: list[GenerationStats], path: Path) -> Path:
    return _per_generation(stats, {"field": "stability", "axes": {
        "ylabel": "stability S = 1 / (1 + I / 0.01)", "ylim": (0, 1),
        "title": "Orientation stability per generation"}}, path)


def front_leg(trajectory: LegTrajectory, path: Path, title: str) -> Path:
    fig, axes = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True)
    for j, (ax, joint) in enumerate(zip(axes, ("coxa", "femur", "tibia"))):
        ax.plot(trajectory.time, np.degrees(trajectory.commanded[:, j]), "--", color=_MEAN, label="commanded (gait)")
        ax.step(trajectory.time, np.degrees(trajectory.held[:, j]), where="pre", color=_MEAN, lw=0.7, alpha=0.8,
                label="goal held by the servo")
        ax.plot(trajectory.time, np.degrees(trajectory.measured[:, j]), "-", color=_BEST, label="measured (sim servo)")
        ax.set_ylabel(f"{joint} [deg]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper right")
    axes[0].set_title(title)
    axes[-1].set_xlabel("trial time [s]")
    return _save(fig, path)


def gene_values(best_by_generation: dict[int, dict], path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(11, 4.2))
    x = np.arange(len(GENES))
    colours = plt.cm.viridis(np.linspace(0.1, 0.9, max(1, len(best_by_generation))))
    for colour, (g, record) in zip(colours, best_by_generation.items()):
        ax.plot(x, 100 * normalised_genes(record["genome"]), "o-", color=colour, lw=1.2, ms=4,
                label=f"generation {g} (distance {record['result']['distance']:.2f} m)")
    ax.set_xticks(x, [g.name.replace("_", " ") for g in GENES], rotation=60, ha="right", fontsize=7)
    ax.set(ylabel="gene value [% of its range]", ylim=(-5, 105),
           title="Gene values of each generation's fittest individual")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def gene_correlation(correlations: list[GeneCorrelation], top: list[GeneCorrelation], path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(11, 4.2))
    x = np.arange(len(correlations))
    top_names = {c.gene for c in top}
    values = [0.0 if math.isnan(c.value) else c.value for c in correlations]
    colours = [_ACCENT if c.gene in top_names else _BEST for c in correlations]
    bars = ax.bar(x, values, color=colours)
    for bar, c in zip(bars, correlations):
        if c.circular:
            bar.set_hatch("//")
            bar.set_edgecolor("white")
        if math.isnan(c.value):
            ax.text(bar.get_x() + bar.get_width() / 2, 0.03, "n/a", ha="center", va="bottom", fontsize=6, rotation=90)
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xticks(x, [c.gene.replace("_", " ") for c in correlations], rotation=60, ha="right", fontsize=7)
    ax.set(ylabel="correlation with distance", ylim=(-1, 1),
           title=f"Gene vs distance over {correlations[0].samples} distinct genomes "
                 f"(hatched: phase, circular-linear, unsigned; red: strongest {len(top)})")
    ax.grid(alpha=0.3, axis="y")
    return _save(fig, path)


def unseen_seeds(results: list[SeedResult], training_distance: float, trained_on: str, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(8, 3.8))
    seeds = [str(r.seed) for r in results]
    distances = [r.distance for r in results]
    ax.bar(seeds, distances, color=_BEST, label="unseen course seeds")
    mean = float(np.mean(distances))
    ax.axhline(mean, color=_BEST, ls="--", lw=1, label=f"mean {mean:.2f} m")
    ax.axhline(training_distance, color=_ACCENT, lw=1.5, label=f"training ({trained_on}): {training_distance:.2f} m")
    ax.set(xlabel="course seed", ylabel="distance [m]", title="The best gait on course instances it never saw")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8)
    return _save(fig, path)


def archive_heatmap(elites: list[dict], bins: tuple[int, int], ranges, names, path: Path) -> Path:
    """A MAP-Elites archive: each cell's elite's distance over the two behaviour measures."""
    grid = np.full(bins, np.nan)
    for e in elites:
        grid[tuple(e["cell"])] = e["distance"]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    image = ax.imshow(grid.T, origin="lower", aspect="auto", cmap="viridis",
                      extent=[ranges[0][0], ranges[0][1], ranges[1][0], ranges[1][1]])
    fig.colorbar(image, ax=ax, label="distance of the cell's elite [m]")
    ax.set(xlabel=f"{names[0]}: |yaw| at the end [deg]", ylabel=f"{names[1]}: share of the trial on the thorax",
           title=f"MAP-Elites archive: {np.isfinite(grid).sum()} of {grid.size} cells filled")
    return _save(fig, path)

