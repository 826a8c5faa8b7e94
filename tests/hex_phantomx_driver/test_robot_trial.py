"""A trial of the trial protocol run on the (emulated) real robot by name, poses from a mocap source."""
import pytest
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool

from hex_controller.genome_io import load_gait
from hex_evolver.trials.client import TrialClient
from hex_evolver.spec import TrialSpec
from hex_phantomx_driver.emulator import EmulatedBus
from hex_phantomx_driver.protocol import TORQUE_ENABLE


def test_the_trial_protocol_runs_on_the_robot_with_poses_from_motion_capture(start_node, probe):
    with EmulatedBus(range(1, 19)) as bus:
        start_node("hex_phantomx_driver.driver_node", "--ros-args", "-p", f"port:={bus.port}", "-p", "latency_timer:=100")
        start_node("hex_controller.controller_node", "--ros-args", "-p", "clock_source:=wall")
        start_node("hex_listener.listener_node")
        node = probe.node
        mocap = node.create_publisher(Odometry, "odom", 100)
        t0 = node.get_clock().now().nanoseconds

        def capture():  # a motion-capture system: the robot creeps forward at 5 cm/s
            msg = Odometry()
            now = node.get_clock().now()
            msg.header.stamp, msg.header.frame_id, msg.child_frame_id = now.to_msg(), "odom", "base_link"
            msg.pose.pose.position.x = 0.05 * (now.nanoseconds - t0) / 1e9
            msg.pose.pose.orientation.w = 1.0
            mocap.publish(msg)

        node.create_timer(0.025, capture)
        client = TrialClient(node, probe.executor, robot=True)
        client.wait_for_graph(30)
        torque = node.create_client(SetBool, "driver/torque")
        assert probe.call(torque, SetBool.Request(data=True), resend_after=3.0).success
        genome, gait = load_gait("all_terrain")
        result = client.run(TrialSpec(genome=tuple(genome), gait=gait, course="paper", duration=2.0))
        assert result.end_reason == "time_limit" and result.elapsed == pytest.approx(2.0, abs=0.05)
        assert result.distance == pytest.approx(0.1, abs=0.01)
        assert all(s.table[TORQUE_ENABLE] == 1 for s in bus.servos.values())
        moved = [s for s in bus.servos.values() if s.writes > 10]
        assert len(moved) == 18  # the gait was sent to every servo during the trial
