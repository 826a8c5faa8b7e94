"""The real PhantomX: 18 AX-12A servos over Dynamixel Protocol 1.0, behind the sim node's topics

ROS 2 executables (`ros2 run hex_phantomx_driver ...`) are installed under lib/hex_phantomx_driver by colcon;
the same entry points are plain `hex-*` commands in a venv without ROS.
"""
from setuptools import find_packages, setup

package_name = "hex_phantomx_driver"
entry_points = {"driver": "hex_phantomx_driver.driver_node:main", "hex-phantomx-driver": "hex_phantomx_driver.driver_node:main"}

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/launch", ["launch/robot.launch.py"]),
    ],
    package_data={package_name: ["config/*.yaml"]},
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="hex-evolver developers",
    maintainer_email="dev@hex-evolver.local",
    description="The real PhantomX: 18 AX-12A servos over Dynamixel Protocol 1.0, behind the sim node's topics",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{name} = {target}" for name, target in entry_points.items()]},
)
