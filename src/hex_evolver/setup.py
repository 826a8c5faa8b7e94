"""The paper's evolutionary algorithm, trial orchestration, MCAP recording and the evolve command

ROS 2 executables (`ros2 run hex_evolver ...`) are installed under lib/hex_evolver by colcon;
the same entry points are plain `hex-*` commands in a venv without ROS.
"""
from setuptools import find_packages, setup

package_name = "hex_evolver"
entry_points = {
    "evolve": "hex_evolver.cli.evolve:main", "hex-evolve": "hex_evolver.cli.evolve:main",
    "trial": "hex_evolver.cli.trial:main", "hex-trial": "hex_evolver.cli.trial:main",
    "worker": "hex_evolver.trials.worker:main", "hex-worker": "hex_evolver.trials.worker:main",
    "replay": "hex_evolver.cli.replay:main", "hex-replay": "hex_evolver.cli.replay:main",
    "report": "hex_evolver.cli.report:main", "hex-report": "hex_evolver.cli.report:main",
    "transfer": "hex_evolver.cli.transfer:main", "hex-transfer": "hex_evolver.cli.transfer:main",
}

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/launch", ["launch/worker_graph.launch.py"]),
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
