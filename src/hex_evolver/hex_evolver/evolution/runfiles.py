"""A run folder's file plumbing: atomic replacement, the CSV log, the software versions it ran with,
which trial a repeated genome repeats."""
from __future__ import annotations

import csv
import os
import sys
from pathlib import Path


def versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0]}
    for pkg in ("pybullet", "numpy", "deap", "cma", "ribs", "mcap", "ros-jazzy-rclpy"):
        try:
            out[pkg] = version(pkg)
        except PackageNotFoundError:
            pass
    return out


def read_csv(path: Path) -> list[dict]:
    if not path.exists():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def first_runs(records: dict[tuple, dict]) -> dict[tuple, dict]:
    """genome -> the earliest trial that ran it (a duplicate names that one)."""
    first: dict[tuple, dict] = {}
    for key in sorted(records):
        r = records[key]
        if "duplicate_of" not in r:
            first.setdefault(tuple(r["genome"]), r)
    return first
