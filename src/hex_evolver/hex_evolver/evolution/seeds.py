"""Which course instances a run trains, validates and tests on, and how a genome's fitness over
several training instances is aggregated (no rclpy).

For a run on course seed s with N training seeds, K test seeds and V validation seeds:
    training    s, s+1, ..., s+N-1         selection sees only these
    test        s+N, ..., s+N+K-1          the chosen genome is scored on them once, at the end
    validation  s+N+K, ..., s+N+K+V-1      picks the chosen genome among the finalists
The three sets are disjoint by construction (and checked). With N = 1 the test seeds are
s+1..s+K, the unseen seeds the report has always used.

With resampling (`--resample-seeds`), generation g trains on N fresh instances instead,
s+N+K+V + g*N .. + N-1: never one of the held-out seeds, never one an earlier generation saw,
and the same in every run of the same configuration (so a run resumes and repeats exactly).
"""
from __future__ import annotations

from collections import Counter

import numpy as np

AGGREGATES = ("mean", "min", "quantile:Q")


def check_aggregate(text: str) -> str:
    """`mean`, `min` or `quantile:Q` with 0 <= Q <= 1; ValueError naming the option otherwise."""
    if text in ("mean", "min"):
        return text
    kind, _, q = text.partition(":")
    try:
        if kind == "quantile" and 0.0 <= float(q) <= 1.0:
            return f"quantile:{float(q):g}"
    except ValueError:
        pass
    raise ValueError(f"--aggregate {text!r}: use mean, min or quantile:Q with Q in [0, 1] (e.g. quantile:0.25)")


def aggregate(values, how: str) -> float:
    values = np.asarray(values, dtype=float)
    if how == "mean":
        return float(values.mean())
    if how == "min":
        return float(values.min())
    return float(np.quantile(values, float(how.partition(":")[2])))


MAX_SEEDS = 1000
"""Course seeds per set at most: every genome walks each training seed, and every seed's terrain is
built once when a run is checked (2 ms each on the paper course)."""


def parse_seed_range(text: str, option: str) -> list[int]:
    """The course seeds A..B of `A-B` (or `A`), as the seed-range options take them; ValueError naming
    `option` unless 0 <= A <= B and the range holds at most MAX_SEEDS seeds."""
    a, _, b = text.strip().partition("-")
    try:
        first, last = int(a), int(b or a)
    except ValueError:
        raise ValueError(f"{option} must be A-B such as 100-109, got {text!r}") from None
    if not 0 <= first <= last:
        raise ValueError(f"{option} {text}: need 0 <= A <= B")
    if last - first + 1 > MAX_SEEDS:
        raise ValueError(f"{option} {text} is {last - first + 1} seeds: at most {MAX_SEEDS} (each is walked by every "
                         f"gait in every engine), e.g. {first}-{first + MAX_SEEDS - 1}")
    return list(range(first, last + 1))


def seed_sets(course_seed: int, train: int, test: int, validation: int) -> dict[str, list[int]]:
    for name, n, least in (("train-seeds", train, 1), ("test-seeds", test, 0), ("validation-seeds", validation, 0)):
        if isinstance(n, bool) or not isinstance(n, int) or not least <= n <= MAX_SEEDS:
            raise ValueError(f"--{name} must be a whole number from {least} to {MAX_SEEDS}, got {n!r}")
    first_test, first_validation = course_seed + train, course_seed + train + test
    sets = {"train": list(range(course_seed, first_test)), "test": list(range(first_test, first_validation)),
            "validation": list(range(first_validation, first_validation + validation))}
    check_disjoint(sets)
    return sets


def training_seeds(course_seed: int, train: int, test: int, validation: int, generation: int,
                   resample: bool) -> list[int]:
    """The course seeds generation `generation` trains on."""
    if not resample:
        return list(range(course_seed, course_seed + train))
    first = course_seed + train + test + validation + generation * train
    return list(range(first, first + train))


def check_disjoint(sets: dict[str, list[int]]) -> None:
    names = list(sets)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if shared := sorted(set(sets[a]) & set(sets[b])):
                raise ValueError(f"the {a} and {b} seeds overlap at {shared}: a genome must never be tested on "
                                 f"an instance it was selected on")


def combine(results: list[dict], how: str) -> dict:
    """One genome's result over several seeds: `fitness` aggregated by `how`, `heading` the mean
    magnitude, every other figure the mean, `end_reason` the commonest (ties: the first seed's),
    `detail` saying so (`progress` is per seed only, in each trial's result)."""
    out = {}
    for key, value in results[0].items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            out[key] = float(np.mean([r[key] for r in results]))
    out["fitness"] = aggregate([r["fitness"] for r in results], how)
    out["heading"] = float(np.mean([abs(r.get("heading", 0.0)) for r in results]))  # turning either way is turning
    out["end_reason"] = Counter(r["end_reason"] for r in results).most_common(1)[0][0]  # ties: first seen
    out["detail"] = f"{how} fitness over {len(results)} seeds; other figures their mean"
    out["hottest_servo"] = Counter(r.get("hottest_servo", "") for r in results).most_common(1)[0][0]
    return out
