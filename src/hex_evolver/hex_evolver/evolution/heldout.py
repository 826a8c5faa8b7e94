"""Held-out seeds, once a run completes: choose on validation seeds, report on test seeds (no rclpy).

Selection only ever saw the training seeds. When the last generation is in:
1. the finalists are the FINALISTS fittest distinct genomes by training fitness;
2. each is walked on the validation seeds; the chosen genome is the one with the highest mean
   validation fitness (ties: the better training fitness);
3. the chosen genome is walked on the test seeds, which nothing has used for any choice.
RUN_DIR/heldout.json holds all of it (seeds, every trial's result), RUN_DIR/chosen.yaml the
chosen genome with its training, validation and test figures. The stage is rerun whole if a
run is interrupted in it (it is short: FINALISTS x V + K trials).
"""
from __future__ import annotations

import json

import numpy as np

from hex_controller.genome_io import dump_gait

from hex_evolver.trials.evaluator import Job

FINALISTS = 3


def finalists(records: list[dict], n: int = FINALISTS) -> list[dict]:
    """The n fittest distinct genomes (with an extended run's gait) by training fitness (of equal ones, the earliest)."""
    ranked = sorted(records, key=lambda r: (-r["result"]["fitness"], r["generation"], r["individual"]))
    out, seen = [], set()
    for r in ranked:
        if (key := (tuple(r["genome"]), tuple(sorted((r.get("gait") or {}).items())))) not in seen:
            seen.add(key)
            out.append(r)
        if len(out) == n:
            break
    return out


def _walk(run, evaluator, genomes: list, seeds: list[int], stage: str) -> list[list[dict]]:
    """results[g][k]: genome g on seeds[k], as result dicts."""
    jobs = [Job((stage, g, k), run.spec(genome, seed)) for g, genome in enumerate(genomes) for k, seed in enumerate(seeds)]
    out = [[None] * len(seeds) for _ in genomes]
    for outcome in evaluator.run(jobs):
        if outcome.result is None:
            raise RuntimeError(f"held-out trial {outcome.key} could not be run: {outcome.error}")
        out[outcome.key[1]][outcome.key[2]] = outcome.result.as_dict()
    return out


def _summary(results: list[dict]) -> dict:
    d = np.array([r["distance"] for r in results])
    f = np.array([r["fitness"] for r in results])
    return {"distance_mean": float(d.mean()), "distance_sd": float(d.std(ddof=1)) if len(d) > 1 else 0.0,
            "distance_min": float(d.min()), "distance_max": float(d.max()), "fitness_mean": float(f.mean())}


def held_out(run, evaluator, records: list[dict]) -> dict | None:
    """Run the held-out stage of a completed run and write heldout.json and chosen.yaml (None: no test seeds)."""
    sets = run.config.seed_sets()
    if not sets["test"]:
        return None
    sets["train"] = run.config.trained_on()
    final = finalists(records)
    genomes = [run.vector(r) for r in final]
    validation = _walk(run, evaluator, genomes, sets["validation"], "validation") if sets["validation"] else []
    if validation:
        scores = [(np.mean([v["fitness"] for v in vals]), r["result"]["fitness"]) for vals, r in zip(validation, final)]
        chosen = max(range(len(final)), key=lambda g: scores[g])
    else:
        chosen = 0
    test = _walk(run, evaluator, [genomes[chosen]], sets["test"], "test")[0]
    out = {"course": run.config.course, "course_version": run.config.course_version,  # what every walk was on
           "seeds": sets, "aggregate": run.config.aggregate, "chosen": chosen,
           "chosen_by": "mean validation fitness" if validation else "training fitness (no validation seeds)",
           "finalists": [{"generation": r["generation"], "individual": r["individual"], "genome": r["genome"],
                          **({"gait": r["gait"]} if "gait" in r else {}),
                          "training": r["result"], "validation": validation[g] if validation else [],
                          "validation_summary": _summary(validation[g]) if validation else None}
                         for g, r in enumerate(final)],
           "test": test, "test_summary": _summary(test)}
    (run.folder / "heldout.json").write_text(json.dumps(out, indent=1))
    c = final[chosen]
    extra = {"name": f"{run.folder.name} chosen (generation {c['generation']}, individual {c['individual']}), "
                     f"{out['chosen_by']}",
             "training": {"seeds": run.config.training_seeds(c["generation"]), "fitness": c["result"]["fitness"],
                          "distance": c["result"]["distance"]},
             "validation": {"seeds": sets["validation"], **(out["finalists"][chosen]["validation_summary"] or {})},
             "test": {"seeds": sets["test"], **out["test_summary"]},
             "course": run.config.course, "course_version": run.config.course_version}
    (run.folder / "chosen.yaml").write_text(dump_gait(*run.space.split(run.vector(c), run.gait), extra))
    return out
