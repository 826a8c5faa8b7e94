"""A worker graph in one process: sim, controller and listener nodes on one executor."""
from __future__ import annotations

import sys

import rclpy
from rclpy.executors import ExternalShutdownException

from hex_controller.controller_node import ControllerNode
from hex_listener.listener_node import ListenerNode
from hex_sim.course import CourseError
from hex_sim.executor import spin
from hex_sim.sim_node import SimNode


def main(args: list[str] | None = None) -> int:
    rclpy.init(args=args)
    nodes = []
    try:
        nodes = [SimNode(), ControllerNode(), ListenerNode()]
        spin(nodes, [sub for node in nodes for sub in node.hot_subscriptions])
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (CourseError, ValueError) as err:
        print(f"hex-worker: {err}", file=sys.stderr)
        return 2
    finally:
        for node in nodes:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
