"""Stopping `make test` with SIGTERM leaves no Neo4j, Redis or worker behind.

`make test` runs a probe that brings up the session's Neo4j, Redis and a Celery worker
(each on its own free port, with its own data directory). Then make itself is sent
SIGTERM, as `kill <pid>` or a CI timeout would, and every process of that test session
must be gone once its pytest has exited. (Ctrl-C reaches the whole foreground process
group, pytest included, and takes the same teardown path.)
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest

from services.core.settings import REPO_ROOT
from tests import session_processes

PROBE = "tests/workers/stop_probe.py"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _answers(port: int) -> bool:
    with socket.socket() as s:
        s.settimeout(1)
        return s.connect_ex(("127.0.0.1", port)) == 0


def _command(pid: int) -> str:
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def _session_tag(pytest_pid: int) -> str | None:
    """The tag the probe's session gave itself (``pid:start``), read from one of its children."""
    for pid in session_processes.descendants(pytest_pid):
        try:
            environ = (Path("/proc") / str(pid) / "environ").read_bytes().split(b"\0")
        except OSError:
            continue
        for item in environ:
            key, _, value = item.decode(errors="replace").partition("=")
            if key == session_processes.TAG_VARIABLE and value.startswith(f"{pytest_pid}:"):
                return value
    return None


def _wait(condition_met: object, timeout_s: float, what: str, log: Path) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition_met():  # type: ignore[operator]
        assert time.monotonic() < deadline, f"{what}:\n{log.read_text(errors='replace')[-3000:]}"
        time.sleep(0.5)


@pytest.mark.slow
def test_sigterm_to_make_test_leaves_no_process_behind(tmp_path: Path) -> None:
    neo4j_port, redis_port = _free_port(), _free_port()
    ready = tmp_path / "ready"
    env = {k: v for k, v in os.environ.items() if k not in ("IKG_NEO4J_URI", "MAKEFLAGS", "MAKELEVEL")}
    env |= {
        "IKG_TEST_NEO4J_PORT": str(neo4j_port),
        "IKG_TEST_REDIS_PORT": str(redis_port),
        "IKG_TEST_VAR_DIR": str(tmp_path / "var"),
        "STOP_PROBE_READY": str(ready),
        "IKG_NEO4J_START_TIMEOUT_S": "600",  # a fresh store on a shared, busy machine
    }
    log = tmp_path / "make-test.log"
    with log.open("wb") as out:
        make = subprocess.Popen(
            ["make", "--no-print-directory", "test", f"PYTEST_ARGS=-p no:cacheprovider -q {PROBE}"],
            cwd=REPO_ROOT,
            env=env,
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    try:
        _wait(lambda: ready.exists() or make.poll() is not None, 600, "the probe never came up", log)
        assert make.poll() is None, log.read_text(errors="replace")[-3000:]
        pytest_pid = next(p for p in session_processes.descendants(make.pid) if " -m pytest " in _command(p))
        tag = _session_tag(pytest_pid)
        assert tag is not None
        running = session_processes.leftovers(tag, pytest_pid)
        commands = [_command(pid) for pid in running]
        # the probe really has a Neo4j, a Redis and a worker up, so this test can fail
        assert any("io.ikg.neo4j.Launcher" in c for c in commands), commands
        assert any("redis-server" in c for c in commands), commands
        assert any(" worker " in f"{c} " for c in commands), commands
        assert _answers(neo4j_port) and _answers(redis_port)

        make.send_signal(signal.SIGTERM)
        make.wait(timeout=30)
        _wait(lambda: not session_processes.alive(pytest_pid), 180, "pytest did not stop", log)
        leftover = session_processes.leftovers(tag, pytest_pid) | running
        survivors = {pid: _command(pid) for pid in leftover if session_processes.alive(pid)}
        assert survivors == {}, log.read_text(errors="replace")[-3000:]
        assert not _answers(neo4j_port) and not _answers(redis_port)
    finally:
        if make.poll() is None:
            make.kill()
            make.wait()
