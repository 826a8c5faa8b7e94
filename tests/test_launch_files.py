"""The launch files, checked as far as possible without ros2launch (no wheel on PyPI).

Each file's generate_launch_description() runs against stand-ins of launch / launch_ros that keep
what they are given; then every node must be an executable its package installs, under the name
the contract gives it, with only parameters that node declares, of the declared types, and every
LaunchConfiguration must be a declared launch argument."""
import importlib.util
import sys
import types
from importlib.metadata import distribution
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAUNCH_FILES = sorted((ROOT / "src").glob("hex_*/launch/*.launch.py"))


class Kept:
    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


class LaunchConfiguration(Kept):
    pass


class DeclareLaunchArgument(Kept):
    pass


class Node(Kept):
    pass


def _stand_ins(monkeypatch):
    modules = {"launch": {"LaunchDescription": Kept}, "launch.actions": {"DeclareLaunchArgument": DeclareLaunchArgument},
               "launch.substitutions": {"LaunchConfiguration": LaunchConfiguration},
               "launch_ros": {}, "launch_ros.actions": {"Node": Node}}
    for name, attrs in modules.items():
        module = types.ModuleType(name)
        module.__dict__.update(attrs)
        monkeypatch.setitem(sys.modules, name, module)


def _describe(path: Path, monkeypatch):
    _stand_ins(monkeypatch)
    spec = importlib.util.spec_from_file_location(path.stem.replace(".", "_"), path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.generate_launch_description().args[0]


def _configurations(value):
    if isinstance(value, LaunchConfiguration):
        yield value.args[0]
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _configurations(v)
    elif isinstance(value, dict):
        for v in value.values():
            yield from _configurations(v)


def _declared_parameters(package: str) -> dict:
    """Parameter name -> its default's type, as the node declares them (driver: its table, no serial port)."""
    if package == "hex_phantomx_driver":
        from hex_phantomx_driver.parameters import PARAMETERS

        return {name: type(default) for name, default, _ in PARAMETERS}
    import rclpy

    from hex_controller.controller_node import ControllerNode
    from hex_listener.listener_node import ListenerNode
    from hex_sim.sim_node import SimNode

    kind = {"hex_sim": SimNode, "hex_controller": ControllerNode, "hex_listener": ListenerNode}[package]
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = kind(context=context)
        declared = {name: type(p.value) for name, p in node._parameters.items()}
        node.destroy_node()
    finally:
        context.try_shutdown()
    return declared


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=lambda p: p.name)
def test_a_launch_file_starts_installed_nodes_with_parameters_they_declare(path, monkeypatch):
    from hex_common import contract

    entities = _describe(path, monkeypatch)
    arguments = {e.args[0] for e in entities if isinstance(e, DeclareLaunchArgument)}
    nodes = [e for e in entities if isinstance(e, Node)]
    assert nodes, f"{path.name} starts no node"
    names = {"hex_sim": contract.SIM_NODE, "hex_controller": contract.CONTROLLER_NODE,
             "hex_listener": contract.LISTENER_NODE, "hex_phantomx_driver": contract.DRIVER_NODE}
    for node in nodes:
        kw = node.kwargs
        scripts = {ep.name for ep in distribution(kw["package"]).entry_points if ep.group == "console_scripts"}
        assert kw["executable"] in scripts, f"{kw['package']} installs no executable {kw['executable']!r}"
        assert kw["name"] == names[kw["package"]]
        declared = _declared_parameters(kw["package"])
        for group in kw.get("parameters", []):
            for name, value in group.items():
                assert name in declared, f"{kw['package']} declares no parameter {name!r}"
                if not isinstance(value, LaunchConfiguration):
                    assert isinstance(value, declared[name]), f"{name}: {value!r} is not a {declared[name].__name__}"
        used = set(_configurations([kw.get("namespace"), kw.get("parameters"), kw.get("remappings")]))
        assert used <= arguments, f"{path.name}: undeclared launch arguments {used - arguments}"
    assert path.relative_to(ROOT / "src").parts[0] in {p.name for p in (ROOT / "src").iterdir()}


def test_every_launch_file_is_installed_with_its_package():
    for path in LAUNCH_FILES:
        package = path.relative_to(ROOT / "src").parts[0]
        setup = (ROOT / "src" / package / "setup.py").read_text()
        assert f'"launch/{path.name}"' in setup, f"{package}/setup.py does not install launch/{path.name}"
