"""Child processes in tests: bounded waits only, and nothing left running (a hang would outlast CI)."""
from __future__ import annotations

import contextlib
import os
import queue
import signal
import subprocess
import threading
import time
from pathlib import Path


def alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except (FileNotFoundError, IndexError):
        return False


_READERS: dict = {}  # a child's pipe -> the queue its reader thread fills, line by line ("" at the end)


def next_line(stream, timeout: float) -> str:
    """The next line on a child's text pipe, or "" if none comes within `timeout` seconds (or the pipe closed).

    A thread reads the pipe: select() on it would miss lines already in the stream's buffer."""
    if stream not in _READERS:
        lines = _READERS[stream] = queue.Queue()

        def read():
            for line in stream:
                lines.put(line)
            lines.put("")

        threading.Thread(target=read, daemon=True).start()
    try:
        line = _READERS[stream].get(timeout=max(0.0, timeout))
    except queue.Empty:
        return ""
    if not line:
        _READERS[stream].put("")  # closed: so it stays
    return line


def lines_until(stream, predicate, timeout: float) -> list[str]:
    """The lines read until one satisfies `predicate` (the last one); AssertionError after `timeout` seconds."""
    deadline, lines = time.monotonic() + timeout, []
    while not (lines and predicate(lines[-1])):
        line = next_line(stream, deadline - time.monotonic())
        assert line, f"no line satisfying the test came within {timeout} s; got {''.join(lines[-5:])!r}"
        lines.append(line)
    return lines


def stop(proc: subprocess.Popen | None, grace: float = 0.0) -> None:
    """Wait up to `grace` seconds for `proc` to exit, then kill it (and its group if it leads one)."""
    if proc is None:
        return
    try:
        proc.wait(grace)
    except subprocess.TimeoutExpired:
        kill_groups([proc.pid])
        proc.kill()
        proc.wait()


def wait_gone(pids, timeout: float) -> list[int]:
    """Wait up to `timeout` seconds for `pids` to exit; those still alive."""
    deadline = time.monotonic() + timeout
    while any(alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return [p for p in pids if alive(p)]


def kill_groups(pids) -> None:
    """SIGKILL the process groups led by `pids` (the launcher's nodes each lead their own)."""
    for pid in pids:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(pid, signal.SIGKILL)
