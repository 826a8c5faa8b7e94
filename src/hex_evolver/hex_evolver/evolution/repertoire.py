"""A repertoire of gaits, one per obstacle class, from a MAP-Elites archive, and reading one back
as seed genomes (`hex-evolve --seed-from REPERTOIRE`) (no rclpy).

Obstacle classes come from the course's segments (any course, not only the paper's):
    step_field        every step-field segment
    box_beam          a beam with no other beam within BEAM_PAIR_GAP, from MARGIN before to MARGIN after it
    dual_beam         beams closer than BEAM_PAIR_GAP together, from MARGIN before the first to MARGIN after the last
    incline_approach  APPROACH before to APPROACH up each incline's foot
A trial's score in a class is its forward speed through the class's stretches of the course
[m/s], from TrialResult.progress (when it first got each 10 cm further): a stretch crossed
counts its length over the time it took; a stretch entered and not left, the progress made in
it over the time from entering to the trial's end; a stretch never reached, nothing. Over
several training seeds, the mean of the seeds' scores. The elite of a class is the archive
elite with the best score in it (ties: the fitter).

    REPERTOIRE/<class>.yaml     the elite's genome (loadable by hex-trial --genome), its class score,
                                fitness, distance, behaviour, where it came from
    REPERTOIRE/repertoire.json  every class's elite, the classes of the course no elite made progress on
                                ("unreached": no genome is written for them), the archive's coverage and
                                every elite's scores
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from hex_controller.gait import GenomeError
from hex_controller.genome_io import dump_gait, load_gait
from hex_listener.fitness import PROGRESS_STEP, reached_at
from hex_sim.course import Course

OBSTACLE_CLASSES = ("step_field", "box_beam", "dual_beam", "incline_approach")
BEAM_PAIR_GAP = 1.0  # [m] between two beams' near faces: closer, and the robot meets them as one obstacle
MARGIN = 0.3  # [m] before and after a beam: the thorax (0.2 m) and the legs' reach are over it in that span
APPROACH = 0.5  # [m] before and up an incline's foot


class RepertoireError(ValueError):
    """A repertoire folder that cannot seed a run; names the file and the fix."""


def obstacle_regions(course: Course) -> dict[str, list[tuple[float, float]]]:
    """Obstacle class -> its stretches of the course [x from, x to] (absent classes: no stretches)."""
    regions: dict[str, list[tuple[float, float]]] = {c: [] for c in OBSTACLE_CLASSES}
    beams = sorted((s for s in course.segments if s.kind == "beam"), key=lambda s: s.start)
    groups: list[list] = []
    for beam in beams:
        if groups and beam.start - groups[-1][-1].end < BEAM_PAIR_GAP:
            groups[-1].append(beam)
        else:
            groups.append([beam])
    for group in groups:
        kind = "box_beam" if len(group) == 1 else "dual_beam"
        regions[kind].append((group[0].start - MARGIN, group[-1].end + MARGIN))
    for s in course.segments:
        if s.kind == "step_field":
            regions["step_field"].append((s.start, s.end))
        elif s.kind == "incline":
            regions["incline_approach"].append((s.start - APPROACH, s.start + APPROACH))
    return regions


def class_speed(result: dict, start_x: float, stretches: list[tuple[float, float]]) -> float:
    """Forward speed [m/s] of one trial through `stretches` (course x); 0 where it never got."""
    progress, elapsed = result.get("progress") or [], float(result["elapsed"])
    made = len(progress) * PROGRESS_STEP
    length = time = 0.0
    for a, b in stretches:
        da, db = a - start_x, b - start_x
        t_in = reached_at(progress, da)
        if t_in is None:
            continue
        t_out = reached_at(progress, db)
        if t_out is not None:
            length, time = length + (db - max(da, 0.0)), time + (t_out - t_in)
        else:
            length, time = length + max(made - max(da, 0.0), 0.0), time + (elapsed - t_in)
    return length / time if time > 0 else 0.0


def class_scores(record: dict, course: Course) -> dict[str, float]:
    """Each obstacle class's score of one individuals.jsonl record (the mean over its training seeds)."""
    results = [t["result"] for t in record["trials"]] if "trials" in record else [record["result"]]
    regions = obstacle_regions(course)
    return {c: float(np.mean([class_speed(r, course.start_x, regions[c]) for r in results]))
            for c in OBSTACLE_CLASSES if regions[c]}


def write_repertoire(folder: Path, elites: list[dict], records: dict[tuple, dict], course: Course, gait,
                     run_name: str, coverage: float, split=lambda vector, gait: (np.array(vector), gait)) -> dict:
    """The repertoire of a MAP-Elites archive's `elites` (MAPElites.elites()); `records`:
    (generation, individual) -> its individuals.jsonl record; `split`: an elite's vector -> (genome,
    gait config), the run's GeneSpace.split."""
    folder.mkdir(parents=True, exist_ok=True)
    scored = []
    for e in elites:
        record = records[(e["generation"], e["individual"])]
        scored.append({**e, "distance": record["result"]["distance"], "scores": class_scores(record, course)})
    regions = obstacle_regions(course)
    summary = {"course": course.name, "run": run_name, "coverage": coverage, "elites": scored, "classes": {},
               "unreached": []}
    for c in OBSTACLE_CLASSES:
        ranked = [e for e in scored if e["scores"].get(c, 0.0) > 0]
        if not ranked:  # the course has no such obstacle, or no elite made progress on it
            if regions[c]:
                summary["unreached"].append(c)
            continue
        best = max(ranked, key=lambda e: (e["scores"][c], e["fitness"]))
        summary["classes"][c] = {"file": f"{c}.yaml", "score": best["scores"][c], "generation": best["generation"],
                                 "individual": best["individual"], "fitness": best["fitness"]}
        extra = {"name": f"{run_name}: the archive's best on {c} ({best['scores'][c]:.3f} m/s through it)",
                 "obstacle_class": c, "class_score": best["scores"][c], "fitness": best["fitness"],
                 "distance": best["distance"], "behaviour": best["measures"], "course": course.name,
                 "course_version": course.version,
                 "generation": best["generation"], "individual": best["individual"]}
        (folder / f"{c}.yaml").write_text(dump_gait(*split(best["genome"], gait), extra))
    (folder / "repertoire.json").write_text(json.dumps(summary, indent=1))
    return summary


def write_run_repertoire(run, optimizer) -> dict:
    """RUN_DIR/repertoire from a completed MAP-Elites run's archive."""
    from hex_sim.course import load_course

    archive = optimizer.archive
    return write_repertoire(run.folder / "repertoire", optimizer.elites(), run.finished_trials(),
                            load_course(run.config.course), run.gait, run.folder.name,
                            len(archive) / archive.cells, run.space.split)


def load_repertoire(folder, gait=None) -> list[tuple[str, np.ndarray]]:
    """(file name, genome) of every class elite in a repertoire folder, in OBSTACLE_CLASSES order;
    RepertoireError naming the file and what is wrong (also a genome for another `gait` than the run's)."""
    folder = Path(folder)
    index = folder / "repertoire.json"
    if not index.is_file():
        raise RepertoireError(f"--seed-from {folder}: not a repertoire folder (no repertoire.json); a MAP-Elites run "
                              f"writes one as RUN_DIR/repertoire")
    try:
        classes = json.loads(index.read_text())["classes"]
        files = [classes[c]["file"] for c in OBSTACLE_CLASSES if c in classes]
    except (json.JSONDecodeError, KeyError, TypeError) as err:
        raise RepertoireError(f"--seed-from {folder}: {index.name} is damaged ({err!r}); write it again with a "
                              f"MAP-Elites run") from None
    if not files:
        raise RepertoireError(f"--seed-from {folder}: the repertoire names no genome")
    genomes = []
    for name in files:
        if Path(name).name != name:
            raise RepertoireError(f"--seed-from {folder}: {index.name} names {name!r}, which is not a file of the folder")
        try:
            genome, its_gait = load_gait(str(folder / name))
        except (GenomeError, OSError) as err:
            raise RepertoireError(f"--seed-from {folder}: {name}: {err}") from None
        if gait is not None and its_gait != gait:
            raise RepertoireError(f"--seed-from {folder}: {name} is a genome for gait {its_gait}, the run's seed gait "
                                  f"is {gait}: seed from a repertoire evolved with the same gait settings")
        genomes.append((name, genome))
    return genomes
