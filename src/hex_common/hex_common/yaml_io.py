"""YAML as every file of this project is read: numbers as YAML 1.2 reads them, parse errors in one line.

PyYAML follows YAML 1.1, where a float needs a dot: `5e-2` and `1e3` are read as the strings
'5e-2' and '1e3', and a course, genome or profile written that way was refused as "not a number";
and `2024-05-01` is a date, so a course of that name was refused as not text.
`safe_load` reads them as the floats YAML 1.2 (and every other YAML library) reads, and `safe_dump`
quotes text that would read so ('1e5'), so what is written reads back as it was.
"""
from __future__ import annotations

import re

import yaml


class _Loader(yaml.SafeLoader):
    pass


_FLOAT_1_2 = re.compile(r"""^(?:[-+]?(?:\.[0-9]+|[0-9][0-9_]*(?:\.[0-9_]*)?)(?:[eE][-+]?[0-9]+)?
                            |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""", re.X)
_1_1_ONLY = ("tag:yaml.org,2002:float", "tag:yaml.org,2002:timestamp")  # YAML 1.2 has no timestamps either
_Loader.yaml_implicit_resolvers = {k: [(tag, rx) for tag, rx in v if tag not in _1_1_ONLY]
                                   for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_1_2, list("-+0123456789."))


class _Dumper(yaml.SafeDumper):
    pass


_Dumper.yaml_implicit_resolvers = _Loader.yaml_implicit_resolvers  # so the text '1e5' is written quoted


def safe_load(text):
    """yaml.safe_load, with YAML 1.2 floats (`5e-2` is 0.05); an integer stays an int."""
    return yaml.load(text, Loader=_Loader)


def safe_dump(data, **kwargs) -> str:
    """yaml.safe_dump that safe_load reads back as it was: text that YAML 1.2 reads as a number is quoted."""
    return yaml.dump(data, Dumper=_Dumper, **kwargs)


def describe(err: Exception) -> str:
    """'line L, column C: problem (context)' of a yaml.YAMLError; its first line if it has no mark."""
    mark, problem = getattr(err, "problem_mark", None), getattr(err, "problem", None)
    if mark is None or problem is None:
        return str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
    context = getattr(err, "context", None)
    return f"line {mark.line + 1}, column {mark.column + 1}: {problem}" + (f" ({context})" if context else "")
