"""Command-line entry points: parse, refuse bad input with exit 2, call the rooms."""
from __future__ import annotations

import argparse


def check_applies(parser: argparse.ArgumentParser, opts, dests: tuple[str, ...], when: bool, why: str) -> None:
    """ValueError if `when` and any option of `dests` was set to other than its default: an option
    that would be silently ignored is refused, naming it (`why` says when it applies)."""
    if not when:
        return
    given = [a.option_strings[0] for a in parser._actions  # argparse keeps no public list of its actions
             if a.dest in dests and getattr(opts, a.dest) != a.default]
    if given:
        raise ValueError(f"{', '.join(given)} {'does' if len(given) == 1 else 'do'} nothing here: {why}; leave "
                         f"{'it' if len(given) == 1 else 'them'} out")


def check_graph_horizon(horizon: int | None, gait) -> None:
    """ValueError if --horizon (None: not given) is out of range, or given above 1 for a steered gait, whose
    controller takes each tick's pose before that tick's command (the trial client runs it at horizon 1)."""
    from hex_common.contract import check_horizon

    if horizon is None:
        return
    check_horizon(horizon)
    if gait.closed_loop and horizon != 1:
        raise ValueError(f"--horizon {horizon} does nothing here: the gait is steered (heading_gain {gait.heading_gain:g}), "
                         f"which takes one command per tick; leave --horizon out")


_FLAGS = {"population": "--population", "generations": "--generations", "duration": "--duration",
          "mutation_sigma": "--mutation-sigma", "initial_sigma": "--mutation-sigma", "record_rate": "--record-rate",
          "max_body_contact": "--max-body-contact", "max_drag_share": "--max-drag-share", "course seed": "--course-seed",
          "heading_gain": "--heading-gain"}


def flagged(text: str) -> str:
    """`text`, led by the option its first words name (a RunConfig or TrialSpec field), if they name one."""
    for field, flag in _FLAGS.items():
        if text.startswith(field + " "):
            return f"{flag}: {text}"
    return text
