"""Every node parameter says what it is (`ros2 param describe`), and numbers outside their range are refused
(issue 16's descriptors; issue 12, item 3: inf, 1e308 and NaN used to crash nodes or switch checks off)."""
import math

import pytest
from rclpy.parameter import Parameter


def _nodes():
    from hex_controller.controller_node import ControllerNode
    from hex_listener.listener_node import ListenerNode
    from hex_sim.sim_node import SimNode

    return {"sim": SimNode, "controller": ControllerNode, "listener": ListenerNode}


@pytest.mark.parametrize("which", ["sim", "controller", "listener"])
def test_every_parameter_has_a_description_and_every_number_a_range(rclpy_context, which):
    node = _nodes()[which](context=rclpy_context)
    try:
        names = [n for n in node._parameters if n != "use_sim_time"]  # rclpy's own
        for name, d in zip(names, node.describe_parameters(names)):
            assert d.description, f"{which}: {name} has no description"
            value = node.get_parameter(name).value
            if isinstance(value, (int, float)) and not isinstance(value, bool) and name not in ("seed",):
                assert d.floating_point_range or d.integer_range, f"{which}: {name} has no range"
    finally:
        node.destroy_node()


@pytest.mark.parametrize("which, name", [
    ("sim", "physics_rate"), ("sim", "command_timeout"),
    ("controller", "frequency"), ("controller", "trial_start"),
    ("listener", "trial_start"), ("listener", "tick_timeout"), ("listener", "duration"), ("listener", "finish_x"),
])
def test_non_finite_and_absurd_values_are_refused_and_change_nothing(rclpy_context, which, name):
    node = _nodes()[which](context=rclpy_context)
    try:
        before = node.get_parameter(name).value
        for bad in (math.nan, math.inf, -math.inf, 1e308):
            result = node.set_parameters([Parameter(name, value=bad)])[0]
            assert not result.successful and "out of range" in result.reason, (name, bad, result.reason)
        assert node.get_parameter(name).value == before
    finally:
        node.destroy_node()


def test_a_start_up_value_out_of_range_exits_2_with_the_reason(start_node):
    p = start_node("hex_listener.listener_node", "--ros-args", "-p", "tick_timeout:=.nan")
    assert p.proc.wait(30) == 2 and "tick_timeout out of range" in p.log(), p.log()
