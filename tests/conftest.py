"""Shared fixtures: isolated ROS 2 domains and node processes that are always stopped; a hang limit."""
from __future__ import annotations

import faulthandler
import os
import signal
import subprocess
import sys
import time

import pytest

from hex_common.network import local_only  # noqa: E402

local_only()  # the tests' own participants as every entry point's: DDS on this machine only

from hypothesis import settings  # noqa: E402

# Property tests draw the same examples on every run (the suite is seeded like everything else);
# HYPOTHESIS_PROFILE=explore draws new ones each run and keeps failures in .hypothesis/.
settings.register_profile("seeded", derandomize=True, database=None, print_blob=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "seeded"))

HANG_LIMIT = float(os.environ.get("HEX_TEST_HANG_LIMIT", "600"))
"""[s] a test (its setup and teardown included), or the exit after the last one, that runs longer hangs:
the suite ends with exit 1, printing every thread's stack. The longest test takes ~35 s on a loaded
2-core machine."""
_REAL_STDERR: list[int] = []


def pytest_configure(config):
    _REAL_STDERR.append(os.dup(2))  # not captured here: what the watchdog writes is seen


def pytest_unconfigure(config):
    """The limit for what runs after the last test (atexit handlers stop graphs, rclpy shuts down)."""
    faulthandler.dump_traceback_later(HANG_LIMIT, exit=True, file=_REAL_STDERR[-1])


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """The hang limit. faulthandler's watchdog is a C thread: it fires even while a thread holds the GIL
    inside C (a Fast DDS deadlock under rclpy's destroy path), where a Python timer never would."""
    faulthandler.dump_traceback_later(HANG_LIMIT, exit=True, file=_REAL_STDERR[-1])
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


@pytest.fixture
def ros_domain():
    """A ROS_DOMAIN_ID no other test or process on this machine holds (not the one the last test left)."""
    from hex_evolver.trials.launcher import reserve_domain

    with reserve_domain() as d:
        yield d


@pytest.fixture
def rclpy_context(ros_domain):
    """An rclpy context on the test's own domain, shut down afterwards."""
    import rclpy

    context = rclpy.Context()
    rclpy.init(context=context, domain_id=ros_domain)
    yield context
    context.try_shutdown()


class NodeProcess:
    """A node started as its own process on a given domain; killed with its group on stop()."""

    def __init__(self, argv: list[str], domain: int, log_path):
        env = {**os.environ, "ROS_DOMAIN_ID": str(domain), "PYTHONUNBUFFERED": "1"}
        self.log_path = log_path
        self._log = open(log_path, "w")
        self.proc = subprocess.Popen(argv, env=env, stdout=self._log, stderr=subprocess.STDOUT,
                                     start_new_session=True)

    def log(self) -> str:
        if not self._log.closed:  # after stop() too: a failed stop's message is the log
            self._log.flush()
        return open(self.log_path).read()

    def stop(self, timeout: float = 5.0) -> int:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self._log.close()
        return self.proc.returncode


@pytest.fixture
def start_node(ros_domain, tmp_path):
    """start_node(module, *args) runs `python -m module args` on the test's domain."""
    started: list[NodeProcess] = []

    def start(module: str, *args: str) -> NodeProcess:
        p = NodeProcess([sys.executable, "-m", module, *args], ros_domain,
                        tmp_path / f"{module.rsplit('.', 1)[-1]}-{len(started)}.log")
        started.append(p)
        return p

    yield start
    for p in started:
        p.stop()


class Probe:
    """A test-side rclpy node with its own executor on the test's domain."""

    def __init__(self, context, name: str = "probe"):
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node

        self.node = Node(name, context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)

    def spin_until(self, predicate, timeout: float) -> bool:
        """Spin until predicate() is true or `timeout` wall seconds pass; returns predicate()."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            self.executor.spin_once(timeout_sec=0.02)
        return bool(predicate())

    def call(self, client, request, timeout: float = 30.0, resend_after: float | None = None):
        """The service's response. `resend_after` [s], for idempotent requests only (parameters, torque
        on): the request is sent again while unanswered (ROS 2's discovery race, ros2/ros2#1253: a
        server may answer before its response writer has matched this client, and the answer is
        dropped; a busy machine makes it likelier)."""
        import time

        if not client.wait_for_service(timeout_sec=timeout):
            raise TimeoutError(f"service {client.srv_name} did not appear in {timeout} s")
        futures = [client.call_async(request)]
        deadline = time.monotonic() + timeout
        while not any(f.done() for f in futures):
            step = resend_after if resend_after is not None else timeout
            if not self.spin_until(lambda: any(f.done() for f in futures), min(step, deadline - time.monotonic())):
                if time.monotonic() >= deadline:
                    raise TimeoutError(f"service {client.srv_name} did not answer in {timeout} s")
                futures.append(client.call_async(request))
        return next(f for f in futures if f.done()).result()

    def parameter_setter(self, node_name: str, timeout: float = 20.0, atomic: bool = False):
        """set(**values) -> the SetParametersResult list of `node_name`'s set_parameters service
        (atomic: its set_parameters_atomically service, as the evolver's trial client uses; one result)."""
        from rcl_interfaces.srv import SetParameters, SetParametersAtomically
        from rclpy.parameter import Parameter

        srv, name = (SetParametersAtomically, "set_parameters_atomically") if atomic else (SetParameters, "set_parameters")
        client = self.node.create_client(srv, f"{node_name}/{name}")
        if not client.wait_for_service(timeout_sec=timeout):
            raise TimeoutError(f"{node_name}/{name} did not appear in {timeout} s")

        def set_values(**values):
            params = [Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]
            response = self.call(client, srv.Request(parameters=params), resend_after=3.0)
            return [response.result] if atomic else response.results

        return set_values

    def close(self):
        self.executor.remove_node(self.node)
        self.node.destroy_node()


@pytest.fixture
def probe(rclpy_context):
    p = Probe(rclpy_context)
    yield p
    p.close()
