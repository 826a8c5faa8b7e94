"""The paper's evolutionary algorithm, trial orchestration, MCAP recording and the evolve command

ROS 2 executables (`ros2 run hex_evolver ...`) are installed under lib/hex_evolver by colcon;
the same entry points are plain `hex-*` commands in a venv without ROS.
"""
from setuptools import find_packages, setup

package_name = "hex_evolver"
entry_points = {
    "evolve": "hex_evolver.evolve_cli:main", "hex-evolve": "hex_evolver.evolve_cli:main",
    "trial": "hex_evolver.trial_cli:main", "hex-trial": "hex_evolver.trial_cli:main",
    "worker": "hex_evolver.worker:main", "hex-worker": "hex_evolver.worker:main",
    "replay": "hex_evolver.replay_cli:main", "hex-replay": "hex_evolver.replay_cli:main",
    "report": "hex_evolver.report_cli:main", "hex-report": "hex_evolver.report_cli:main",
}

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    package_data={package_name: []},
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="hex-evolver developers",
    maintainer_email="dev@hex-evolver.local",
    description="The paper's evolutionary algorithm, trial orchestration, MCAP recording and the evolve command",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{name} = {target}" for name, target in entry_points.items()]},
)
