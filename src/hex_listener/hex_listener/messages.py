"""Trial results as diagnostic_msgs/DiagnosticStatus, and back (message types only, no node)."""
from __future__ import annotations

import json

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

from .fitness import TrialResult


def result_status(result: TrialResult, trial_start: float, missed_poses: int = 0,
                  level=DiagnosticStatus.OK) -> DiagnosticStatus:
    values = {**result.as_dict(), "trial_start": trial_start, "missed_poses": missed_poses}
    return DiagnosticStatus(level=level, name="hex_listener/result", message=result.end_reason,
                            values=[KeyValue(key=k, value=_text(v)) for k, v in values.items()])


def _text(value) -> str:
    if isinstance(value, (list, tuple)):
        return json.dumps([float(v) for v in value])  # JSON floats are repr's: they read back to the bit
    return repr(value) if isinstance(value, float) else str(value)


def _value(kind: str, text: str):
    if kind == "float":
        return float(text)
    return tuple(json.loads(text)) if kind.startswith("tuple") else text


def result_from_status(status: DiagnosticStatus) -> tuple[float, TrialResult, int]:
    """(trial_start, result, missed_poses) from a result message; the inverse of result_status."""
    values = {kv.key: kv.value for kv in status.values}
    fields = TrialResult.__dataclass_fields__
    parsed = {k: _value(fields[k].type, v) for k, v in values.items() if k in fields}
    return float(values["trial_start"]), TrialResult(**parsed), int(values.get("missed_poses", 0))
