"""The contract every hex_* package shares: names, QoS, time base, the robot's description

No physics engine, no optimizer: the robot stack (driver, controller, listener) depends on
this package and never on hex_sim.
"""
from setuptools import find_packages, setup

package_name = "hex_common"
entry_points = {}  # a library: no executables

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    package_data={package_name: ["config/*.xml"]},
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="hex-evolver developers",
    maintainer_email="dev@hex-evolver.local",
    description="The shared contract: topic and service names, QoS, time base, robot description, message conversions",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"{name} = {target}" for name, target in entry_points.items()]},
)
