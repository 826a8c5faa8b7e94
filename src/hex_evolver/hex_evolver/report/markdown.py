"""Markdown pieces of the report: numbers, tables, seed lists and aggregates in words."""
from __future__ import annotations

import math


def number(value: float, digits: int = 3) -> str:
    return "n/a" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.{digits}f}"


def table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def span(seeds) -> str:
    """Course seeds as a reader takes them in: `3`, `3, 4`, `0-4`."""
    return ", ".join(map(str, seeds)) if len(seeds) <= 2 else f"{seeds[0]}-{seeds[-1]}"


def aggregate_words(how: str) -> str:
    """An --aggregate in words: the mean, the lowest, the 0.25 quantile."""
    return {"mean": "the mean", "min": "the lowest"}.get(how, f"the {how.partition(':')[2]} quantile")
