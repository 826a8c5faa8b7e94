"""Parameter descriptors: what `ros2 param describe` says, and the ranges rclpy enforces (no node here).

A parameter declared with a range refuses any value outside it (NaN and infinities included)
with "out of range" before a node's own checks run; at start-up the node exits with code 2 and
the reason (executor.run_nodes counts rclpy's ParameterException as bad input).
"""
from __future__ import annotations

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor


def describe(description: str, low: float | None = None, high: float | None = None, integer: bool = False,
             read_only: bool = False) -> ParameterDescriptor:
    """A descriptor with `description` and, if `low`/`high` are given, the closed range [low, high]."""
    d = ParameterDescriptor(description=description, read_only=read_only)
    if low is not None or high is not None:
        if integer:
            d.integer_range = [IntegerRange(from_value=int(low), to_value=int(high), step=1)]
        else:
            d.floating_point_range = [FloatingPointRange(from_value=float(low), to_value=float(high), step=0.0)]
    return d


def check_start_up(node, validate) -> None:
    """Give a node's set-time check (`validate`, its on-set-parameters callback) its start-up values:
    what `ros2 param set` would refuse is refused at start-up too, as a ValueError naming the node
    (executor.run_nodes exits 2 with it), instead of a node that starts and fails at its first tick."""
    names = [n for n in node.list_parameters([], 0).names if n != "use_sim_time"]
    result = validate(node.get_parameters(names))
    if not result.successful:
        raise ValueError(f"{node.get_name()}: a start-up parameter is refused: {result.reason}")
