"""A run folder's file plumbing: atomic replacement, the CSV log, the software versions it ran with,
which trial a repeated genome repeats."""
from __future__ import annotations

import csv
import json
import os
import sys
from pathlib import Path


def versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0]}
    for pkg in ("pybullet", "mujoco", "numpy", "deap", "cma", "ribs", "mcap", "ros-jazzy-rclpy"):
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


def first_runs(records: dict[tuple, dict], key=lambda r: tuple(r["genome"])) -> dict[tuple, dict]:
    """key(record) (the genome, by default) -> the earliest trial that ran it (a duplicate names that one)."""
    first: dict[tuple, dict] = {}
    for k in sorted(records):
        r = records[k]
        if "duplicate_of" not in r:
            first.setdefault(key(r), r)
    return first


def append_line(log, record: dict) -> None:
    """One JSON line, flushed and fsynced: a kill loses at most the line being written."""
    log.write(json.dumps(record) + "\n")
    log.flush()
    os.fsync(log.fileno())


def drop_torn_line(path: Path) -> None:
    """Cut a last line that a kill left half-written, so appending starts on a fresh line."""
    if not path.exists():
        return
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        with open(path, "r+b") as f:
            f.truncate(data.rfind(b"\n") + 1)
