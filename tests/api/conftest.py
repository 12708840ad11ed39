"""A real uvicorn server over the test Neo4j, for what an in-process client cannot show
(sockets, concurrency, the server's memory)."""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

from services.core.settings import Settings
from tests.conftest import WRITE_KEY

GIB = 1 << 30


@dataclass(frozen=True)
class LiveServer:
    port: int
    pid: int

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def rss_kib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError("no VmRSS")


@contextlib.contextmanager
def serve(settings: Settings, **env: str) -> Iterator[LiveServer]:
    """uvicorn serving the app over the test Neo4j; ``env`` adds IKG_* settings."""
    port = free_port()
    full_env = {
        **os.environ,
        "IKG_ENV": "test",
        "IKG_API_KEYS": f"{WRITE_KEY}:write",
        "IKG_NEO4J_URI": settings.neo4j_uri,
        "IKG_NEO4J_PASSWORD": settings.neo4j_auth()[1],
        **env,
    }
    cmd = [sys.executable, "-m", "uvicorn", "services.api.app:create_app", "--factory", "--port", str(port)]
    proc = subprocess.Popen(cmd, env=full_env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 240  # the app imports torch and spaCy; the machine may be busy
        while True:
            try:
                httpx.get(f"http://127.0.0.1:{port}/healthz", timeout=2)
                break
            except httpx.TransportError:
                assert proc.poll() is None and time.monotonic() < deadline, "server did not come up"
                time.sleep(0.3)
        yield LiveServer(port, proc.pid)
    finally:
        proc.terminate()
        proc.wait(timeout=30)


@pytest.fixture(scope="session")
def live_server(neo4j_settings: Settings) -> Iterator[LiveServer]:
    """One server for the session: starting the app costs tens of seconds."""
    with serve(neo4j_settings, IKG_MAX_BODY_BYTES=str(2 * GIB)) as server:
        yield server
