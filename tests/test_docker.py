"""No Docker engine runs here: check what can be checked of docker/ without one."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCKERFILE = (ROOT / "docker" / "Dockerfile").read_text()


def _pins(text: str) -> dict[str, str]:
    return dict(re.findall(r"^\s*([A-Za-z0-9_.-]+)==([0-9][^\s\\]*)", text, re.M))


def test_the_image_starts_from_ros_2_jazzy_and_builds_the_workspace():
    assert re.search(r"^FROM ros:jazzy", DOCKERFILE, re.M)
    assert "colcon build --base-paths src" in DOCKERFILE
    assert (ROOT / "docker" / "entrypoint.sh").stat().st_mode & 0o111


def test_pypi_packages_in_the_image_are_pinned_as_in_requirements():
    required = _pins((ROOT / "requirements.txt").read_text())
    in_image = dict(re.findall(r"([A-Za-z0-9_.-]+)==([0-9][^\s\\]*)", DOCKERFILE))
    assert in_image, "the Dockerfile pins nothing"
    for name, version in in_image.items():
        assert required.get(name) == version, f"{name}=={version} in the image, {required.get(name)} in requirements.txt"


def test_the_default_command_is_an_executable_of_the_workspace():
    cmd = re.search(r'^CMD \["ros2", "run", "(\w+)", "(\w+)"', DOCKERFILE, re.M)
    assert cmd, "CMD must be a `ros2 run` of a workspace executable"
    package, executable = cmd.groups()
    assert f'"{executable}":' in (ROOT / "src" / package / "setup.py").read_text()
