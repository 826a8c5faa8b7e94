"""Fitness and early termination from the pose stream, and the listener node

ROS 2 executables (`ros2 run hex_listener ...`) are installed under lib/hex_listener by colcon;
the same entry points are plain `hex-*` commands in a venv without ROS.
"""
from setuptools import find_packages, setup

package_name = "hex_listener"
entry_points = {"listener": "hex_listener.listener_node:main", "hex-listener": "hex_listener.listener_node:main"}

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
    description="Fitness and early termination from the pose stream, and the listener node",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{name} = {target}" for name, target in entry_points.items()]},
)
