"""A worker graph (sim, controller, listener) for users with a full ROS 2 install:

    ros2 launch hex_evolver worker_graph.launch.py namespace:=/robot1 course:=paper engine:=pybullet

then `hex-evolve --workers 0 --worker /robot1` (same ROS_DOMAIN_ID) runs trials on it. The same
graph that hex_evolver.trials.launcher starts (there without ros2launch, which has no wheel): the
three nodes under one namespace, the sim's /clock remapped under it so that graphs sharing a
domain do not share a clock (docs/interfaces.md, "Several worker graphs on one network").
"""
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

ARGUMENTS = {
    "namespace": ("/worker", "namespace of the graph (hex-evolve --worker NAMESPACE)"),
    "course": ("paper", "course name or YAML file of the sim (paper, flat, step_field)"),
    "seed": ("0", "course seed"),
    "engine": ("pybullet", "physics engine: pybullet or mujoco"),
}


def generate_launch_description():
    ns = LaunchConfiguration("namespace")
    clock = [("/clock", [ns, "/clock"])]  # each graph its own sim clock
    return LaunchDescription([
        *(DeclareLaunchArgument(name, default_value=default, description=text)
          for name, (default, text) in ARGUMENTS.items()),
        Node(package="hex_sim", executable="sim", name="hex_sim", namespace=ns, remappings=clock, parameters=[{
            "course": LaunchConfiguration("course"), "seed": LaunchConfiguration("seed"),
            "engine": LaunchConfiguration("engine"), "mode": "lockstep"}]),
        Node(package="hex_controller", executable="controller", name="hex_controller", namespace=ns,
             remappings=clock, parameters=[{"clock_source": "sim"}]),
        Node(package="hex_listener", executable="listener", name="hex_listener", namespace=ns, remappings=clock),
    ])
