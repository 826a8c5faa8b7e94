"""A YAML parse error as one line: where and what (PyYAML's own text spans several lines with carets)."""
from __future__ import annotations


def describe(err: Exception) -> str:
    """'line L, column C: problem (context)' of a yaml.YAMLError; its first line if it has no mark."""
    mark, problem = getattr(err, "problem_mark", None), getattr(err, "problem", None)
    if mark is None or problem is None:
        return str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
    context = getattr(err, "context", None)
    return f"line {mark.line + 1}, column {mark.column + 1}: {problem}" + (f" ({context})" if context else "")
