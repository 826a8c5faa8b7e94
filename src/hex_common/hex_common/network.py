"""Who can reach this process's ROS 2 nodes: this machine only, unless the user opts in.

Fast DDS, ROS 2 Jazzy's middleware, binds UDP on 0.0.0.0 and every interface by default, and
with ROS_AUTOMATIC_DISCOVERY_RANGE unset it joins multicast discovery on the subnet; even
LOCALHOST only narrows discovery (the rmw adds its own unrestricted UDP transport). Every
entry point of this project (node executables, the evolver's trial client, hex-replay) calls
`local_only()` before rclpy.init, which loads `config/fastdds_loopback.xml`: every socket on
127.0.0.1, discovery unicast to the loopback peers, data over shared memory.

The user opts in to the network with ROS 2's own settings, and then nothing is changed:
ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET (or SYSTEM_DEFAULT, the middleware's own default),
ROS_STATIC_PEERS, ROS_DISCOVERY_SERVER, or a Fast DDS profile file of their own. Another RMW
than Fast DDS gets ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, the most it understands.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping, MutableMapping

LOOPBACK_PROFILE = Path(__file__).with_name("config") / "fastdds_loopback.xml"
RANGE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
PROFILE_VARS = ("FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE")  # Fast DDS 2.x, 3.x
OPT_IN_VARS = ("ROS_STATIC_PEERS", "ROS_DISCOVERY_SERVER", *PROFILE_VARS)
NETWORK_RANGES = ("SUBNET", "SYSTEM_DEFAULT")
FAST_DDS = ("", "rmw_fastrtps_cpp", "rmw_fastrtps_dynamic_cpp")


def _applied(environ: Mapping[str, str]) -> bool:
    return any(environ.get(k) == str(LOOPBACK_PROFILE) for k in PROFILE_VARS)


def opted_in(environ: Mapping[str, str]) -> str:
    """The setting by which the user asked for the network, or "" if they did not."""
    if _applied(environ):  # our own settings, inherited from the process that started this one
        return ""
    if environ.get(RANGE, "").strip().upper() in NETWORK_RANGES:
        return f"{RANGE}={environ[RANGE].strip()}"
    return next((f"{k}={environ[k]}" for k in OPT_IN_VARS if environ.get(k, "").strip()), "")


def local_only_settings(environ: Mapping[str, str]) -> dict[str, str]:
    """The environment variables to set so that DDS stays on this machine (empty: leave it be).

    The range becomes SYSTEM_DEFAULT beside the profile, so that the rmw adds nothing of its own
    to the profile's loopback transports; a second call (a child process) changes nothing more.
    """
    if opted_in(environ) or _applied(environ):
        return {}
    if environ.get("RMW_IMPLEMENTATION", "").strip() not in FAST_DDS:
        return {} if environ.get(RANGE, "").strip().upper() in ("LOCALHOST", "OFF") else {RANGE: "LOCALHOST"}
    if environ.get(RANGE, "").strip().upper() == "OFF":  # no discovery at all: already local
        return {}
    return {RANGE: "SYSTEM_DEFAULT", **{k: str(LOOPBACK_PROFILE) for k in PROFILE_VARS}}


def local_only(environ: MutableMapping[str, str] = os.environ) -> dict[str, str]:
    """Apply `local_only_settings` to this process (before rclpy.init); returns what it set."""
    changes = local_only_settings(environ)
    environ.update(changes)
    return changes
