"""A trial of the trial protocol run on the (emulated) real robot by name, poses from a mocap source."""
import math
from dataclasses import replace

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool
from trajectory_msgs.msg import JointTrajectory

from hex_common.robot_model import JOINT_NAMES
from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_evolver.trials.client import TrialClient
from hex_evolver.spec import TrialSpec
from hex_phantomx_driver.emulator import EmulatedBus
from hex_phantomx_driver.protocol import TORQUE_ENABLE


@pytest.mark.parametrize("heading_gain", [0.0, 2.0], ids=["open loop", "steered"])
def test_the_trial_protocol_runs_on_the_robot_with_poses_from_motion_capture(start_node, probe, heading_gain):
    """Steered, the controller takes its yaw from the same motion capture: here the robot is turned 0.5 rad to
    the right throughout, which at G = 2 shrinks the left side's strides to nothing."""
    with EmulatedBus(range(1, 19)) as bus:
        start_node("hex_phantomx_driver.driver_node", "--ros-args", "-p", f"port:={bus.port}", "-p", "latency_timer:=100")
        start_node("hex_controller.controller_node", "--ros-args", "-p", "clock_source:=wall",
                   "-p", f"heading_gain:={heading_gain}")  # subscribed to odom from the start when steered
        start_node("hex_listener.listener_node")
        node = probe.node
        mocap = node.create_publisher(Odometry, "odom", 100)
        t0 = node.get_clock().now().nanoseconds
        yaw = -0.5 if heading_gain else 0.0
        commands = []
        node.create_subscription(JointTrajectory, "joint_commands", commands.append, 1000)

        def capture():  # a motion-capture system: the robot creeps forward at 5 cm/s
            msg = Odometry()
            now = node.get_clock().now()
            msg.header.stamp, msg.header.frame_id, msg.child_frame_id = now.to_msg(), "odom", "base_link"
            msg.pose.pose.position.x = 0.05 * (now.nanoseconds - t0) / 1e9
            msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            mocap.publish(msg)

        node.create_timer(0.025, capture)
        client = TrialClient(node, probe.executor, robot=True)
        client.wait_for_graph(30)
        assert probe.spin_until(lambda: mocap.get_subscription_count() == (2 if heading_gain else 1), 30)  # + listener
        torque = node.create_client(SetBool, "driver/torque")
        assert probe.call(torque, SetBool.Request(data=True), resend_after=3.0).success
        genome, gait = load_gait("all_terrain")
        gait = replace(gait, heading_gain=heading_gain)
        result = client.run(TrialSpec(genome=tuple(genome), gait=gait, course="paper", duration=2.0))
        assert result.end_reason == "time_limit" and result.elapsed == pytest.approx(2.0, abs=0.05)
        assert result.distance == pytest.approx(0.1, abs=0.01)
        assert all(s.table[TORQUE_ENABLE] == 1 for s in bus.servos.values())
        moved = [s for s in bus.servos.values() if s.writes > 10]
        assert len(moved) == 18  # the gait was sent to every servo during the trial
        left = [JOINT_NAMES.index(f"j_c1_{leg}") for leg in ("lf", "lm", "lr")]
        centre = joint_angles(genome, 0.0, replace(gait, heading_gain=2.0), -0.5)[left]  # steered at G = 2 turned
        #   0.5 rad right: the left coxas' centre, whatever the gait time
        held = [np.allclose(np.array(m.points[0].positions)[left], centre, atol=1e-9) for m in commands]
        assert commands
        if heading_gain:  # steered by the capture's yaw (a command after a capture stall > 0.5 s walks open-loop)
            assert any(held)
        else:
            assert not any(held)
