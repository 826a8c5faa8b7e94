"""A worker graph in one process: sim, controller and listener nodes spun together."""
from __future__ import annotations

import sys

from hex_controller.controller_node import ControllerNode
from hex_controller.gait import GenomeError
from hex_listener.listener_node import ListenerNode
from hex_sim.course import CourseError
from hex_common.executor import run_nodes
from hex_sim.sim_node import SimNode


def main(args: list[str] | None = None) -> int:
    return run_nodes(lambda: [SimNode(), ControllerNode(), ListenerNode()], args, "hex-worker",
                     (CourseError, GenomeError, ValueError))


if __name__ == "__main__":
    sys.exit(main())
