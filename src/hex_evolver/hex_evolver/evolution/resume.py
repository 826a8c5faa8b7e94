"""What a resumed run must still be: the run it started as (no rclpy).

`hex-evolve --resume` reads config.json, checkpoint.json and individuals.jsonl. Any of them
edited, or written by another version, could make the remaining trials those of another run;
each of these is refused with the file, the values and the fix:
- the robot model, and the course's version (a trial of another model or terrain is not comparable);
- the optimizer, and its whole configuration (population, budget, seed, operators, genes),
  between config.json and the checkpoint;
- the checkpoint's generation beyond the run's budget;
- the training seeds of every finished multi-seed record against the seeds config.json says
  that generation trains on.
"""
from __future__ import annotations

import json

from hex_common.robot_model import MODEL_VERSION
from hex_sim.course import load_course

from hex_evolver.evolution.optimizer import OPTIMIZERS, restore_optimizer


def check_resumable(run) -> None:
    config, folder = run.config, run.folder
    if config.model != MODEL_VERSION:
        raise ValueError(f"{folder} was evolved with robot model {config.model}; this hex-evolver simulates model "
                         f"{MODEL_VERSION}, so its remaining trials would not be comparable: start a new run "
                         f"(hex-report still reads this one)")
    if config.course_version != (today := load_course(config.course).version):
        raise ValueError(f"{folder} was evolved on version {config.course_version} of course {config.course!r}; "
                         f"that course is at version {today} now, so its remaining trials would walk another "
                         f"terrain or start: start a new run (hex-report still reads this one)")
    try:
        state = json.loads((folder / "checkpoint.json").read_text())
        if not isinstance(state, dict):
            raise TypeError("not a mapping")
    except (OSError, json.JSONDecodeError, TypeError, ValueError) as err:
        raise ValueError(f"{folder}/checkpoint.json cannot be read ({err}); the run cannot continue from it") from None
    started = state.get("optimizer", "paper")
    try:  # the whole optimizer state, as execute() will restore it
        restored = restore_optimizer(state) if started in OPTIMIZERS else None
    except KeyError as err:
        raise ValueError(f"{folder}/checkpoint.json is damaged (no {err} in it); the run cannot continue from "
                         f"it: start a new run") from None
    except ImportError as err:  # cma or ribs not installed where the run is resumed
        raise ValueError(f"{folder}/checkpoint.json needs {err.name!r}, which is not installed: pip install -r "
                         f"requirements.txt, then resume") from None
    except Exception as err:  # noqa: BLE001 - a pickled strategy cut short raises what unpickling it raises
        raise ValueError(f"{folder}/checkpoint.json is damaged ({type(err).__name__}: {err}); the run cannot "
                         f"continue from it: start a new run") from None
    checkpointed = restored.config if restored else config.ea
    generation = restored.generation if restored else 0
    if started != config.optimizer:
        raise ValueError(f"{folder} was started with optimizer {started!r} but its config.json names "
                         f"{config.optimizer!r}: a run continues with the optimizer it started with; "
                         f"put \"optimizer\": \"{started}\" back in config.json, or start a new run")
    if checkpointed != config.ea:
        differ = {k: (v, getattr(config.ea, k)) for k, v in checkpointed.as_dict().items() if getattr(config.ea, k) != v}
        raise ValueError(f"{folder}: the checkpoint's optimizer settings differ from config.json's "
                         f"({', '.join(f'{k}: {a!r} in the checkpoint, {b!r} in config.json' for k, (a, b) in differ.items())}): "
                         f"put them back, or start a new run")
    if not 0 <= generation <= config.ea.generations:
        raise ValueError(f"{folder}/checkpoint.json is at generation {generation}, outside the run's 0..{config.ea.generations}: "
                         f"the checkpoint is damaged; start a new run")
    for (g, i), record in run.finished_trials().items():
        seeds = [t["seed"] for t in record.get("trials", [])]
        if seeds and seeds != config.training_seeds(g):
            raise ValueError(f"{folder}/individuals.jsonl: generation {g} individual {i} was trained on seeds {seeds}, "
                             f"config.json says {config.training_seeds(g)}: a run continues on the seeds it started "
                             f"with; put course_seed, train_seeds, test_seeds and validation_seeds back")
