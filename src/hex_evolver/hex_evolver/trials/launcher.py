"""Start a worker graph (sim, controller, listener) and make sure it stops.

There is no ros2 launch from PyPI, so this is the project's own: each node is a child
process in its own process group, on a ROS_DOMAIN_ID reserved for this graph, with DDS
bound to this machine's loopback (hex_common.network) unless the user opted in to the network. `stop()` (also run at interpreter exit, on SIGTERM
and SIGINT) sends SIGINT, then SIGKILL to any group still alive, so no node outlives it;
and should this process die without stopping them (SIGKILL, a hard crash), each node
notices its parent is gone and shuts down by itself.
"""
from __future__ import annotations

import atexit
import contextlib
import itertools
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from hex_common import contract
from hex_common.executor import PARENT_ENV
from hex_common.network import local_only

NODES = {"sim": "hex_sim.sim_node", "controller": "hex_controller.controller_node",
         "listener": "hex_listener.listener_node"}
HOSTS = {"sim": (contract.SIM_NODE,), "controller": (contract.CONTROLLER_NODE,), "listener": (contract.LISTENER_NODE,),
         "worker": (contract.SIM_NODE, contract.CONTROLLER_NODE, contract.LISTENER_NODE)}
"""The ROS nodes each process hosts (the single-process worker hosts all three)."""
_LIVE: list["Graph"] = []
_STOPPING = False  # once set (a signal arrived), no graph is started again
_DOMAINS = itertools.count(os.getpid())  # where the next search for a free ROS_DOMAIN_ID starts


def reserve_domain():
    """A context manager holding a ROS_DOMAIN_ID (1-100) no other process on this machine holds.

    domain_coordinator's own search starts at 1 every time, so each graph would take the domain
    its predecessor just left; after a node killed outright (a crash, SIGKILL) that domain still
    has its Fast DDS shared-memory ports. This search goes on from where the last one stopped.
    """
    from domain_coordinator import domain_id

    return domain_id(selector=lambda: next(_DOMAINS) % 100 + 1)


def _stop_all(*_):
    for graph in list(_LIVE):
        graph.stop()


def _on_signal(signum, frame):
    """Stop every graph, then let the program unwind: Ctrl-C as KeyboardInterrupt, SIGTERM as exit 143."""
    global _STOPPING
    _STOPPING = True
    _stop_all()
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise SystemExit(128 + signum)


atexit.register(_stop_all)


@dataclass
class Graph:
    """One worker graph. `params` are ROS parameters (name -> value) for all its nodes."""

    params: dict = field(default_factory=dict)
    single_process: bool = False
    namespace: str = ""
    log_dir: Path | None = None
    domain_id: int | None = None
    processes: dict = field(default_factory=dict)

    def __post_init__(self):
        self._domain_ctx = None
        self._own_log_dir = self.log_dir is None
        if self._own_log_dir:
            self.log_dir = Path(tempfile.mkdtemp(prefix="hex_graph_"))

    def __enter__(self) -> "Graph":
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop()

    def start(self) -> None:
        if _STOPPING:
            raise RuntimeError("shutting down: no new worker graph is started")
        if self.domain_id is None:
            self._domain_ctx = reserve_domain()
            self.domain_id = self._domain_ctx.__enter__()
        for sig in (signal.SIGTERM, signal.SIGINT):
            if signal.getsignal(sig) in (signal.SIG_DFL, signal.default_int_handler):
                with contextlib.suppress(ValueError):  # not the main thread
                    signal.signal(sig, _on_signal)
        _LIVE.append(self)
        modules = {"worker": "hex_evolver.trials.worker"} if self.single_process else NODES
        for name, module in modules.items():
            self.processes[name] = self._spawn(name, module)

    def _spawn(self, name: str, module: str) -> subprocess.Popen:
        args = [sys.executable, "-m", module, "--ros-args"]
        if self.namespace:  # several graphs on one domain: each its own clock
            args += ["-r", f"__ns:={self.namespace}", "-r", f"/clock:={self.namespace.rstrip('/')}/clock"]
        for key, value in self.params.items():
            args += ["-p", f"{key}:={_ros_value(value)}"]
        env = {**os.environ, "ROS_DOMAIN_ID": str(self.domain_id), "PYTHONUNBUFFERED": "1",
               PARENT_ENV: str(os.getpid())}
        local_only(env)  # the nodes' DDS on this machine only, unless the user opted in
        with open(self.log_dir / f"{name}.log", "w") as log:  # the child keeps its own descriptor
            return subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    start_new_session=True)

    def log(self, name: str) -> str:
        path = self.log_dir / f"{name}.log"
        return path.read_text() if path.exists() else ""

    def dead(self) -> dict[str, int]:
        """Processes that have exited, with their exit codes."""
        return {n: p.returncode for n, p in self.processes.items() if p.poll() is not None}

    def killed_nodes(self) -> set[str]:
        """The ROS nodes whose process was killed by a signal (SIGKILL, a crash): with no goodbye to DDS,
        they stay discovered until their lease runs out. A node that exited said goodbye as it shut down."""
        return {node for name, code in self.dead().items() if code < 0 for node in HOSTS.get(name, ())}

    def kill(self, name: str) -> None:
        """Kill one node hard (for fault tests)."""
        os.killpg(self.processes[name].pid, signal.SIGKILL)
        self.processes[name].wait()

    def stop(self, grace: float = 5.0) -> None:
        for p in self.processes.values():
            if p.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(p.pid, signal.SIGINT)
        deadline = time.monotonic() + grace
        for p in self.processes.values():
            try:
                p.wait(max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, signal.SIGKILL)  # also reaps anything the node left in its group
            p.wait()
        if self in _LIVE:
            _LIVE.remove(self)
        if self._domain_ctx is not None:
            self._domain_ctx.__exit__(None, None, None)
            self._domain_ctx = None
        if self._own_log_dir:
            shutil.rmtree(self.log_dir, ignore_errors=True)


def _ros_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_ros_value(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)
