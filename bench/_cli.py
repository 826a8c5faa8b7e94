"""Argument types the bench scripts share: a bad number is refused by argparse (exit 2, the option named)."""
from __future__ import annotations

import argparse


def count(text: str) -> int:
    """A whole number of at least 1 (trials, seeds, workers, repeats, candidates)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text} must be at least 1")
    return value


def trial_duration(text: str) -> float:
    """A trial time limit [s]: one control tick to a day (hex_evolver.spec.check_duration)."""
    from hex_evolver.spec import check_duration

    try:
        return check_duration(float(text), "a trial duration")
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None
