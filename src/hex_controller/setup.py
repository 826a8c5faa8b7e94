"""The 24-gene sinusoid genome, the gait function and the controller node

ROS 2 executables (`ros2 run hex_controller ...`) are installed under lib/hex_controller by colcon;
the same entry points are plain `hex-*` commands in a venv without ROS.
"""
from setuptools import find_packages, setup

package_name = "hex_controller"
entry_points = {"controller": "hex_controller.controller_node:main", "hex-controller": "hex_controller.controller_node:main"}

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    package_data={package_name: ["gaits/*.yaml"]},
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="hex-evolver developers",
    maintainer_email="dev@hex-evolver.local",
    description="The 24-gene sinusoid genome, the gait function and the controller node",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{name} = {target}" for name, target in entry_points.items()]},
)
