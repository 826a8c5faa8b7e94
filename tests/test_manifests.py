"""Every package.xml declares what its package imports, with a rosdep key or as a documented PyPI-only dependency."""
import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = sorted(p.name for p in (ROOT / "src").iterdir() if (p / "package.xml").exists())

ROSDEP_KEYS = {  # imported module -> its rosdep key (a ROS package, or a rosdistro python key)
    "numpy": "python3-numpy", "yaml": "python3-yaml", "PIL": "python3-pil", "matplotlib": "python3-matplotlib", "scipy": "python3-scipy",
    "pybullet": "python3-pybullet-pip", "mujoco": "python3-mujoco-pip", "deap": "python-deap-pip", "dynamixel_sdk": "dynamixel_sdk",
    "gymnasium": "python3-gymnasium-pip", "tqdm": "python3-tqdm",
}
PYPI_ONLY = {"foxglove": "foxglove-sdk", "cma": "cma", "ribs": "ribs", "distributed": "distributed", "mcap": "mcap", "mcap_ros2": "mcap-ros2-support"}
"""Imported modules with no rosdep key: pinned in requirements.txt, listed in ros2_ws/README.md."""
OPTIONAL = {"imageio_ffmpeg"}  # tried, with a fallback, never required


def _imports(package: str) -> set[str]:
    """What the package's code imports, and the packages its launch files start nodes of."""
    found = set()
    sources = [*(ROOT / "src" / package / package).rglob("*.py"), *(ROOT / "src" / package / "launch").glob("*.py")]
    for path in sources:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.add(node.module.split(".")[0])
            elif isinstance(node, ast.keyword) and node.arg == "package" and isinstance(node.value, ast.Constant):
                found.add(node.value.value)  # launch_ros Node(package=...)
    return found - set(sys.stdlib_module_names) - {package} - OPTIONAL


def _depends(package: str) -> set[str]:
    manifest = ET.parse(ROOT / "src" / package / "package.xml").getroot()
    return {d.text for tag in ("depend", "exec_depend") for d in manifest.iter(tag)}


@pytest.mark.parametrize("package", PACKAGES)
def test_every_import_is_declared_in_package_xml(package):
    depends = _depends(package)
    missing = []
    for module in sorted(_imports(package)):
        if module in PYPI_ONLY:
            continue
        key = ROSDEP_KEYS.get(module, module)  # a ROS package is its own key (rclpy, sensor_msgs, hex_common)
        if key not in depends:
            missing.append(f"{module} (<exec_depend>{key}</exec_depend>)")
    assert not missing, f"{package}/package.xml does not declare: {', '.join(missing)}"


@pytest.mark.parametrize("package", PACKAGES)
def test_nothing_is_declared_that_is_not_imported(package):
    used = {ROSDEP_KEYS.get(m, m) for m in _imports(package)}
    assert not _depends(package) - used, f"{package}/package.xml declares unused {_depends(package) - used}"


def test_the_pypi_only_dependencies_are_pinned_and_documented():
    requirements = (ROOT / "requirements.txt").read_text()
    readme = (ROOT / "ros2_ws" / "README.md").read_text()
    for distribution in PYPI_ONLY.values():
        assert f"\n{distribution}==" in requirements, distribution
        assert f"`{distribution}`" in readme, distribution
