"""DDS stays on this machine unless the user opts in: real node processes, their sockets read from /proc."""
from __future__ import annotations

import ipaddress
import os
import socket
import struct

import pytest
from hypothesis import given, settings, strategies as st

from hex_common.network import LOOPBACK_PROFILE, PROFILE_VARS, RANGE, local_only_settings, opted_in


def inet_sockets(pid: int) -> list[tuple[str, int]]:
    """(address, port) of every UDP and TCP socket the process holds, from /proc."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    found = []
    for table in ("udp", "udp6", "tcp", "tcp6"):
        with open(f"/proc/net/{table}") as f:
            next(f)
            for line in f:
                fields = line.split()
                if fields[9] in inodes:
                    hex_address, hex_port = fields[1].split(":")
                    raw = bytes.fromhex(hex_address)
                    if len(raw) == 4:
                        address = socket.inet_ntoa(struct.pack("<I", int(hex_address, 16)))
                    else:  # four little-endian 32-bit words
                        address = str(ipaddress.IPv6Address(b"".join(raw[i:i + 4][::-1] for i in range(0, 16, 4))))
                    found.append((address, int(hex_port, 16)))
    return found


def _node_sockets(start_node, probe, module: str, node_name: str) -> list[tuple[str, int]]:
    node = start_node(module)
    # the event: the node is discovered by the test's own participant, so its DDS sockets exist
    assert probe.spin_until(lambda: node_name in probe.node.get_node_names(), 30.0), node.log()
    return inet_sockets(node.proc.pid)


def test_a_node_started_with_no_network_settings_binds_only_to_loopback(start_node, probe, monkeypatch):
    for var in (RANGE, *PROFILE_VARS, "ROS_STATIC_PEERS"):
        monkeypatch.delenv(var, raising=False)  # as after a plain `. .venv/bin/activate`
    sockets = _node_sockets(start_node, probe, "hex_listener.listener_node", "hex_listener")
    assert sockets, "the node holds no socket at all: the check would prove nothing"
    assert {a for a, _ in sockets} == {"127.0.0.1"}, f"bound beyond loopback: {sockets}"


def test_a_user_who_opts_in_to_the_subnet_gets_the_middlewares_own_binding(start_node, probe, monkeypatch):
    for var in PROFILE_VARS:
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv(RANGE, "SUBNET")
    sockets = _node_sockets(start_node, probe, "hex_listener.listener_node", "hex_listener")
    assert any(not ipaddress.ip_address(a).is_loopback for a, _ in sockets), sockets


@pytest.mark.parametrize("environ, opt_in", [
    ({RANGE: "SUBNET"}, "ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET"),
    ({RANGE: "system_default"}, "ROS_AUTOMATIC_DISCOVERY_RANGE=system_default"),
    ({"ROS_STATIC_PEERS": "192.168.1.7"}, "ROS_STATIC_PEERS=192.168.1.7"),
    ({"ROS_DISCOVERY_SERVER": "10.0.0.2:11811"}, "ROS_DISCOVERY_SERVER=10.0.0.2:11811"),
    ({"FASTRTPS_DEFAULT_PROFILES_FILE": "/etc/mine.xml"}, "FASTRTPS_DEFAULT_PROFILES_FILE=/etc/mine.xml"),
])
def test_each_opt_in_is_named_and_left_alone(environ, opt_in):
    assert opted_in(environ) == opt_in and local_only_settings(environ) == {}


def test_another_rmw_gets_the_localhost_range_it_understands():
    assert local_only_settings({"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"}) == {RANGE: "LOCALHOST"}
    assert local_only_settings({}) == {RANGE: "SYSTEM_DEFAULT", **{k: str(LOOPBACK_PROFILE) for k in PROFILE_VARS}}
    assert LOOPBACK_PROFILE.is_file()


_VARS = st.sampled_from([RANGE, "ROS_STATIC_PEERS", "ROS_DISCOVERY_SERVER", "RMW_IMPLEMENTATION", *PROFILE_VARS,
                         "ROS_DOMAIN_ID", "HOME"])
_VALUES = st.one_of(st.sampled_from(["", "LOCALHOST", "SUBNET", "OFF", "SYSTEM_DEFAULT", "localhost",
                                     "rmw_fastrtps_cpp", "rmw_cyclonedds_cpp", "10.0.0.2", str(LOOPBACK_PROFILE)]),
                    st.text(max_size=12))


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(_VARS, _VALUES, max_size=6))
def test_the_settings_are_idempotent_and_never_override_an_opt_in(environ):
    changes = local_only_settings(environ)
    after = {**environ, **changes}
    assert local_only_settings(after) == {}  # a child process inheriting them changes nothing more
    if opted_in(environ):
        assert changes == {}
    assert not opted_in(after) or opted_in(after) == opted_in(environ)  # nothing of ours reads as an opt-in
    assert all(not environ.get(k, "").strip() for k in changes if k in PROFILE_VARS)  # a user's profile stays
    assert environ.get(RANGE, "").strip().upper() not in ("SUBNET", "SYSTEM_DEFAULT") or RANGE not in changes
