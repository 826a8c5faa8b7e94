"""One MCAP file per trial, in the ROS 2 profile (ros2msg schemas, CDR messages, sim-time stamps).

Files open in Foxglove and read back with `mcap_ros2.reader.read_ros2_messages`. A file is
written under a temporary name and renamed when finished, so a file with the final name
is always complete and readable; an interrupted trial leaves only a `.part` file.

What is recorded, every `decimation`-th control tick from the trial's first tick to its
last: /joint_commands (trajectory_msgs/JointTrajectory), /joint_states
(sensor_msgs/JointState), /odom (nav_msgs/Odometry); and the listener's result
(diagnostic_msgs/DiagnosticStatus) on /listener/result. A metadata record `hex_trial`
names run, generation, individual, genome, gait, course, seed, duration and the result.
"""
from __future__ import annotations

import json
import os
import struct
from pathlib import Path

from mcap.writer import CompressionType, Writer

from hex_common import contract
from hex_common.timebase import NS_PER_S

from hex_evolver.recording.msgdefs import schema_text

COMMANDS_TOPIC, STATES_TOPIC = "/" + contract.JOINT_COMMANDS, "/" + contract.JOINT_STATES
ODOM_TOPIC, RESULT_TOPIC = "/" + contract.ODOM, "/" + contract.LISTENER_RESULT
TOPICS = {  # the recorded topics (absolute, as a worker's namespace is not part of the trial) and their types
    COMMANDS_TOPIC: "trajectory_msgs/msg/JointTrajectory",
    STATES_TOPIC: "sensor_msgs/msg/JointState",
    ODOM_TOPIC: "nav_msgs/msg/Odometry",
    RESULT_TOPIC: "diagnostic_msgs/msg/DiagnosticStatus",
}
_QOS = ("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline: {sec: 2147483647, nsec: 4294967295}\n"
        "  lifespan: {sec: 2147483647, nsec: 4294967295}\n  liveliness: 1\n"
        "  liveliness_lease_duration: {sec: 2147483647, nsec: 4294967295}\n  avoid_ros_namespace_conventions: false\n")


def header_stamp_ns(cdr: bytes) -> int:
    """The header stamp of a CDR-serialised message whose first field is a std_msgs/Header."""
    sec, nanosec = struct.unpack_from("<iI", cdr, 4)
    return sec * NS_PER_S + nanosec


class TrialRecorder:
    def __init__(self, path: str | Path, decimation: int = 4):
        if decimation < 1:
            raise ValueError(f"record decimation must be at least 1 tick, got {decimation}")
        self.path = Path(path)
        self.decimation = decimation
        self._part = self.path.with_name(self.path.name + ".part")
        self._file = open(self._part, "wb")
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="ros2", library="hex-evolver")
        self._channels = {}
        for topic, type_name in TOPICS.items():
            schema = self._writer.register_schema(name=type_name, encoding="ros2msg",
                                                  data=schema_text(type_name).encode())
            self._channels[topic] = self._writer.register_channel(
                topic=topic, message_encoding="cdr", schema_id=schema, metadata={"offered_qos_profiles": _QOS})
        self.messages = 0

    def wants(self, tick: int) -> bool:
        return tick % self.decimation == 0

    def write(self, topic: str, cdr: bytes, stamp_ns: int) -> None:
        self._writer.add_message(self._channels[topic], log_time=stamp_ns, data=cdr, publish_time=stamp_ns)
        self.messages += 1

    def finish(self, metadata: dict) -> Path:
        """Write the trial's metadata, close the file and give it its final name."""
        self._writer.add_metadata("hex_trial", {k: v if isinstance(v, str) else json.dumps(v) for k, v in metadata.items()})
        self._writer.finish()
        self._file.flush()
        os.fsync(self._file.fileno())
        self._file.close()
        os.replace(self._part, self.path)
        return self.path

    def abort(self) -> None:
        """Drop an unfinished recording (the trial failed and will be run again)."""
        if not self._file.closed:
            self._file.close()
        self._part.unlink(missing_ok=True)
