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

from .msgdefs import schema_text

TOPICS = {
    "/joint_commands": "trajectory_msgs/msg/JointTrajectory",
    "/joint_states": "sensor_msgs/msg/JointState",
    "/odom": "nav_msgs/msg/Odometry",
    "/listener/result": "diagnostic_msgs/msg/DiagnosticStatus",
}
_QOS = ("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline: {sec: 2147483647, nsec: 4294967295}\n"
        "  lifespan: {sec: 2147483647, nsec: 4294967295}\n  liveliness: 1\n"
        "  liveliness_lease_duration: {sec: 2147483647, nsec: 4294967295}\n  avoid_ros_namespace_conventions: false\n")


def header_stamp_ns(cdr: bytes) -> int:
    """The header stamp of a CDR-serialised message whose first field is a std_msgs/Header."""
    sec, nanosec = struct.unpack_from("<iI", cdr, 4)
    return sec * 1_000_000_000 + nanosec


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


def read_trial(path: str | Path) -> tuple[dict, dict[str, list]]:
    """(metadata, {topic: [(log_time_ns, message), ...]}) of a recorded trial; ValueError if unreadable."""
    from mcap.exceptions import McapError
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    try:
        with open(path, "rb") as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
            metadata = {}
            for record in reader.iter_metadata():
                if record.name == "hex_trial":
                    metadata = {k: _loads(v) for k, v in record.metadata.items()}
            messages: dict[str, list] = {}
            for _, channel, message, decoded in reader.iter_decoded_messages():
                messages.setdefault(channel.topic, []).append((message.log_time, decoded))
    except (McapError, struct.error, EOFError) as err:
        raise ValueError(f"{path} is not a complete MCAP trial recording: {err}") from err
    return metadata, messages


def _loads(text: str):
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text
