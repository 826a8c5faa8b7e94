"""The real PhantomX's graph for users with a full ROS 2 install: the driver in the sim's place,
the controller on the wall clock, the listener on poses alone (a real robot has no tick report):

    ros2 launch hex_phantomx_driver robot.launch.py namespace:=/robot1 port:=/dev/ttyUSB0 calibration:=my_robot.yaml

then `hex-evolve --robot /robot1` runs trials on it, given a ground-truth `odom` under the
namespace (motion capture; docs/interfaces.md says what it must publish). Torque stays off until
`ros2 service call /robot1/driver/torque std_srvs/srv/SetBool "{data: true}"`.
"""
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

ARGUMENTS = {
    "namespace": ("/robot1", "namespace of the robot's graph (hex-evolve --robot NAMESPACE)"),
    "port": ("/dev/ttyUSB0", "serial device of the servo bus (USB2Dynamixel, U2D2, USB2AX)"),
    "calibration": ("", "calibration YAML (empty: the shipped Interbotix numbering)"),
}


def generate_launch_description():
    ns = LaunchConfiguration("namespace")
    driver = {"port": LaunchConfiguration("port")}
    return LaunchDescription([
        *(DeclareLaunchArgument(name, default_value=default, description=text)
          for name, (default, text) in ARGUMENTS.items()),
        Node(package="hex_phantomx_driver", executable="driver", name="hex_phantomx_driver", namespace=ns,
             parameters=[driver, {"calibration": LaunchConfiguration("calibration")}]),
        Node(package="hex_controller", executable="controller", name="hex_controller", namespace=ns,
             parameters=[{"clock_source": "wall"}]),
        Node(package="hex_listener", executable="listener", name="hex_listener", namespace=ns,
             parameters=[{"tick_reports": False}]),
    ])
