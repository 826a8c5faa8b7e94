"""ros2msg schema text for MCAP: a message's .msg definition followed by all its dependencies.

This is the format rosbag2 and Foxglove write and read. The .msg files come from the
installed interface packages (share/<pkg>/msg/ under this Python's prefix, or under any
AMENT_PREFIX_PATH entry on a full ROS install).
"""
from __future__ import annotations

import os
import re
import sys
from functools import lru_cache
from pathlib import Path

_PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
               "uint32", "int64", "uint64", "string", "wstring"}
_SEPARATOR = "=" * 80


def _share_dirs() -> list[Path]:
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    return [Path(p) / "share" for p in prefixes]


_BUNDLED = {
    # tf2_msgs (ros2/geometry2) has no wheel on the package index; its one message, as in tf2_msgs/msg/TFMessage.msg
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
}
"""Definitions of messages whose package is not installed here (an installed one takes precedence)."""


@lru_cache(maxsize=None)
def msg_file_text(full_type: str) -> str:
    """The .msg text of `pkg/Type` (or `pkg/msg/Type`)."""
    pkg, name = full_type.split("/")[0], full_type.split("/")[-1]
    for share in _share_dirs():
        path = share / pkg / "msg" / f"{name}.msg"
        if path.exists():
            return path.read_text()
    if f"{pkg}/{name}" in _BUNDLED:
        return _BUNDLED[f"{pkg}/{name}"]
    raise FileNotFoundError(f"no definition of {full_type} under {[str(d) for d in _share_dirs()]}")


def _dependencies(full_type: str) -> list[str]:
    pkg = full_type.split("/")[0]
    deps = []
    for line in msg_file_text(full_type).splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        field_type = re.sub(r"\[.*?\]$", "", line.split()[0])
        field_type = re.sub(r"<=\d+$", "", field_type)
        if "=" in line.split(None, 1)[-1] and line.split()[0] in _PRIMITIVES:
            continue  # a constant
        if field_type in _PRIMITIVES:
            continue
        deps.append(field_type if "/" in field_type else f"{pkg}/{field_type}")
    return deps


@lru_cache(maxsize=None)
def schema_text(full_type: str) -> str:
    """`pkg/msg/Type` or `pkg/Type` -> the full ros2msg schema text."""
    full_type = "/".join(p for p in full_type.split("/") if p != "msg")
    seen, order, stack = {full_type}, [], list(reversed(_dependencies(full_type)))
    while stack:
        dep = stack.pop()
        if dep in seen:
            continue
        seen.add(dep)
        order.append(dep)
        stack.extend(reversed(_dependencies(dep)))
    parts = [msg_file_text(full_type).rstrip("\n")]
    for dep in order:
        parts.append(f"{_SEPARATOR}\nMSG: {dep}\n{msg_file_text(dep).rstrip(chr(10))}")
    return "\n".join(parts) + "\n"
