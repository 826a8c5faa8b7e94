"""The colcon workspace builds and has the layout `ros2 run` needs (tested with colcon from PyPI)."""
import ast
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = sorted(p.name for p in (ROOT / "src").iterdir() if (p / "package.xml").exists())


def _ros_executables(package: str) -> list[str]:
    """Executable names declared in setup.py that `ros2 run` would use (those without 'hex-')."""
    tree = ast.parse((ROOT / "src" / package / "setup.py").read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "entry_points":
            return list(ast.literal_eval(node.value))
    raise AssertionError(f"{package}/setup.py has no entry_points mapping")


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    base = tmp_path_factory.mktemp("ws")
    result = subprocess.run(
        [sys.executable, "-m", "colcon", "--log-base", str(base / "log"), "build",
         "--base-paths", str(ROOT / "ros2_ws" / "src"), "--build-base", str(base / "build"),
         "--install-base", str(base / "install")],
        cwd=base, capture_output=True, text=True, timeout=500)
    assert result.returncode == 0, result.stdout + result.stderr
    return base / "install"


def test_the_packages_of_the_design_are_in_the_workspace():
    assert PACKAGES == ["hex_common", "hex_controller", "hex_evolver", "hex_listener", "hex_phantomx_driver", "hex_sim"]
    assert (ROOT / "ros2_ws" / "src").resolve() == ROOT / "src"


@pytest.mark.parametrize("package", PACKAGES)
def test_package_xml_is_a_valid_ament_python_manifest(package):
    manifest = ET.parse(ROOT / "src" / package / "package.xml").getroot()
    assert manifest.get("format") == "3"
    assert manifest.findtext("name") == package
    for field in ("version", "description", "maintainer", "license"):
        assert manifest.findtext(field), f"{package}/package.xml lacks <{field}>"
    assert manifest.find("export/build_type").text == "ament_python"
    assert "rclpy" in [d.text for d in manifest.iter("exec_depend")]
    assert (ROOT / "src" / package / "resource" / package).exists()
    assert f"install_scripts=$base/lib/{package}" in (ROOT / "src" / package / "setup.cfg").read_text()


@pytest.mark.parametrize("package", PACKAGES)
def test_colcon_installs_each_executable_where_ros2_run_looks(installed, package):
    prefix = installed / package
    assert (prefix / "share" / "ament_index" / "resource_index" / "packages" / package).exists()
    assert (prefix / "share" / package / "package.xml").exists()
    for exe in _ros_executables(package):
        path = prefix / "lib" / package / exe
        assert path.exists() and os.access(path, os.X_OK), f"{path} missing"


def test_the_installed_sim_executable_runs(installed, tmp_path):
    site = [str(p) for p in installed.glob("*/lib/python3*/site-packages")]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(site)}
    out = tmp_path / "robot.urdf"
    subprocess.run([str(installed / "hex_sim" / "lib" / "hex_sim" / "sim"), "--export-urdf", str(out)],
                   env=env, check=True, capture_output=True, timeout=120)
    assert "<robot name=\"phantomx\">" in out.read_text()
    courses = list(installed.glob("hex_sim/lib/python3*/site-packages/hex_sim/courses/paper.yaml"))
    assert courses, "the course files are not installed with the package"
