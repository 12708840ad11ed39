"""The whole local stack for the worker benchmarks: Neo4j, Redis, one ``ikg worker`` and
the API (uvicorn), each a real process started here and stopped on exit."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import redis

from bench.bench_ingest_throughput import BENCH_VAR, bench_neo4j, free_port
from bench.helpers import REPO_ROOT
from services.core.settings import Settings

API_KEY = "bench-write-key"
IKG = str(Path(sys.executable).with_name("ikg"))


@dataclass
class Stack:
    settings: Settings
    api: str
    neo4j: str
    worker_log: Path

    @property
    def headers(self) -> dict[str, str]:
        return {"X-API-Key": API_KEY}


def child_env(settings: Settings) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("IKG_")}
    env.update(
        {
            "IKG_ENV": "dev",
            "IKG_API_KEYS": f"{API_KEY}:write",
            "IKG_NEO4J_URI": settings.neo4j_uri,
            "IKG_NEO4J_USER": settings.neo4j_user,
            "IKG_NEO4J_PASSWORD": settings.neo4j_auth()[1],
            "IKG_NEO4J_DATABASE": settings.neo4j_database,
            "IKG_REDIS_URL": settings.redis_url,
            "IKG_VAR_DIR": str(settings.var_dir),
            "OMP_NUM_THREADS": "1",
            "PYTHONUNBUFFERED": "1",
        }
    )
    return env


def _stop(proc: subprocess.Popen[bytes], name: str) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)
    print(f"[{name}] stopped", flush=True)


@contextlib.contextmanager
def redis_server(workdir: Path) -> Iterator[str]:
    binary = shutil.which("redis-server")
    if binary is None:
        raise SystemExit("redis-server is not installed (apt-get install -y redis-server)")
    port = free_port()
    proc = subprocess.Popen(
        [binary, "--port", str(port), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no", "--dir", str(workdir)],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
    )  # fmt: skip
    url = f"redis://127.0.0.1:{port}/0"
    try:
        client = redis.Redis(port=port, socket_timeout=1)
        deadline = time.monotonic() + 20
        while True:
            with contextlib.suppress(redis.RedisError):
                if client.ping():
                    break
            if time.monotonic() > deadline:
                raise RuntimeError("redis-server did not start")
            time.sleep(0.1)
        print(f"[redis] pid {proc.pid} on {port}", flush=True)
        yield url
    finally:
        _stop(proc, "redis")


@contextlib.contextmanager
def worker_process(settings: Settings, log: Path) -> Iterator[subprocess.Popen[bytes]]:
    with log.open("wb") as fh:
        proc = subprocess.Popen(
            [IKG, "worker", "--hostname=bench@%h", "--concurrency=1", "--loglevel=INFO"],
            stdout=fh, stderr=subprocess.STDOUT, env=child_env(settings), cwd=REPO_ROOT, start_new_session=True,
        )  # fmt: skip
    try:
        t0 = time.perf_counter()
        deadline = time.monotonic() + 300
        while " ready." not in log.read_text(errors="replace"):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"worker did not start: {log.read_text(errors='replace')[-2000:]}")
            time.sleep(0.2)
        print(f"[worker] pid {proc.pid} ready in {time.perf_counter() - t0:.1f}s", flush=True)
        yield proc
    finally:
        _stop(proc, "worker")


@contextlib.contextmanager
def api_server(settings: Settings, log: Path) -> Iterator[str]:
    port = free_port()
    cmd = [
        sys.executable, "-m", "uvicorn", "services.api.app:create_app", "--factory", "--host", "127.0.0.1",
        "--port", str(port), "--workers", "1", "--no-access-log", "--log-level", "warning",
    ]  # fmt: skip
    with log.open("wb") as fh:
        proc = subprocess.Popen(cmd, cwd=REPO_ROOT, env=child_env(settings), stdout=fh, stderr=subprocess.STDOUT,
                                start_new_session=True)  # fmt: skip
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 120
        while True:
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"API did not start: {log.read_text(errors='replace')[-2000:]}")
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(f"{base}/readyz", timeout=2).status_code == 200:
                    break
            time.sleep(0.3)
        print(f"[api] pid {proc.pid} on {base}", flush=True)
        yield base
    finally:
        _stop(proc, "api")


@contextlib.contextmanager
def stack(tag: str) -> Iterator[Stack]:
    """Neo4j (dedicated, or ``IKG_NEO4J_URI``), Redis, a worker and the API."""
    BENCH_VAR.mkdir(parents=True, exist_ok=True)
    with bench_neo4j(tag) as (neo4j_settings, how):
        var_dir = Path(tempfile.mkdtemp(prefix=f"{tag}-stack-", dir=BENCH_VAR))
        with redis_server(var_dir) as redis_url:
            settings = neo4j_settings.model_copy(update={"redis_url": redis_url, "var_dir": var_dir})
            log = var_dir / "worker.log"
            with worker_process(settings, log), api_server(settings, var_dir / "api.log") as api:
                yield Stack(settings=settings, api=api, neo4j=how, worker_log=log)
