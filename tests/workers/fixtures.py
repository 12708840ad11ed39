"""Real Redis and real Celery worker processes for the worker-pool and security tests.

A plugin of ``tests/conftest.py`` (``pytest_plugins``), so every test directory shares
one Redis server and one pool worker per session.

``redis_server`` starts ``redis-server`` on ``IKG_TEST_REDIS_PORT`` (no persistence,
so a restart loses every queued message, which is what the reliability tests need).
``start_worker`` launches ``ikg worker`` processes in their own process groups, with
short heartbeat / stale / reconcile intervals so failures are repaired in seconds.
Nothing here fakes Redis, Celery or Neo4j.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import neo4j
import pytest
import redis
from fastapi.testclient import TestClient

from services.core.settings import REPO_ROOT, Settings
from tests.conftest import WRITE_KEY

TEST_REDIS_PORT = int(os.environ.get("IKG_TEST_REDIS_PORT", "16379"))
IKG = str(Path(sys.executable).with_name("ikg"))
# Fast failure detection for tests; the defaults are in Settings.
FAST = {
    "job_heartbeat_s": 1.0,
    "job_stale_after_s": 10.0,
    "job_requeue_after_s": 1.0,
    "reconcile_every_s": 1.0,
    "broker_visibility_timeout_s": 3600,
}


class RedisServer:
    """A redis-server child process that can be stopped and started again (data lost)."""

    def __init__(self, port: int, workdir: Path) -> None:
        self.port = port
        self.workdir = workdir
        self.proc: subprocess.Popen[bytes] | None = None

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> None:
        binary = shutil.which("redis-server")
        if binary is None:
            pytest.fail("redis-server is not installed (apt-get install -y redis-server)")
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.proc = subprocess.Popen(
            [
                binary,
                "--port",
                str(self.port),
                "--bind",
                "127.0.0.1",
                "--save",
                "",
                "--appendonly",
                "no",
                "--dir",
                str(self.workdir),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        client = redis.Redis(port=self.port, socket_timeout=1)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            try:
                if client.ping():
                    return
            except redis.RedisError:
                time.sleep(0.1)
        raise RuntimeError(f"redis-server did not answer on port {self.port}")

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            self.proc.wait(timeout=20)
            self.proc = None

    def restart(self) -> None:
        self.stop()
        self.start()

    def client(self) -> redis.Redis:
        return redis.Redis(port=self.port, socket_timeout=5)


@pytest.fixture(scope="session")
def redis_server(neo4j_settings: Settings) -> Iterator[RedisServer]:
    server = RedisServer(TEST_REDIS_PORT, Path(neo4j_settings.var_dir) / "redis")
    server.start()
    yield server
    server.stop()


@pytest.fixture(scope="session")
def worker_settings(
    neo4j_settings: Settings, redis_server: RedisServer, tmp_path_factory: pytest.TempPathFactory
) -> Settings:
    """Settings shared by the in-process API and the worker processes (Redis database 0)."""
    root = tmp_path_factory.mktemp("workers")
    return neo4j_settings.model_copy(
        update={
            "redis_url": redis_server.url,
            "artifact_dir": root / "artifacts",
            "runs_dir": root / "runs",
            **FAST,
        }
    )


@pytest.fixture
def redis_up(redis_server: RedisServer) -> RedisServer:
    """Redis running (a test that stopped it may have failed before starting it again)."""
    if redis_server.proc is None:
        redis_server.start()
    return redis_server


def settings_env(settings: Settings) -> dict[str, str]:
    """The IKG_* environment that makes a child process see ``settings``."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("IKG_")}
    for name in (
        "env",
        "neo4j_uri",
        "neo4j_user",
        "neo4j_database",
        "redis_url",
        "var_dir",
        "artifact_dir",
        "runs_dir",
        "worker_torch_threads",
        "job_max_attempts",
        "job_max_timesteps",
        "job_max_wall_clock_s",
        "artifact_max_bytes",
        "training_soft_time_limit_s",
        *FAST,
    ):
        value = getattr(settings, name)
        if value is not None:
            env[f"IKG_{name.upper()}"] = str(value)
    env["IKG_NEO4J_PASSWORD"] = settings.neo4j_auth()[1]
    env["OMP_NUM_THREADS"] = "1"
    env["PYTHONUNBUFFERED"] = "1"
    return env


@dataclass
class WorkerProcess:
    name: str
    proc: subprocess.Popen[bytes]
    log: Path
    killed: bool = field(default=False)

    def log_text(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""

    def wait_ready(self, timeout: float = 300.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if " ready." in self.log_text():
                return
            if self.proc.poll() is not None:
                raise RuntimeError(f"worker {self.name} exited:\n{self.log_text()[-3000:]}")
            time.sleep(0.2)
        raise TimeoutError(f"worker {self.name} not ready after {timeout} s:\n{self.log_text()[-3000:]}")

    def pool_children(self) -> list[int]:
        out = subprocess.run(["pgrep", "-P", str(self.proc.pid)], capture_output=True, text=True, check=False)
        return [int(p) for p in out.stdout.split()]

    def kill(self) -> None:
        """SIGKILL the whole worker (main process and pool children): no clean shutdown."""
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(timeout=30)
        self.killed = True

    def stop(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=30)


StartWorker = Callable[..., WorkerProcess]


def launch_worker(settings: Settings, name: str, log_dir: Path, **overrides: Any) -> WorkerProcess:
    env = settings_env(settings.model_copy(update=overrides))
    log = log_dir / f"worker-{name}-{time.monotonic_ns()}.log"
    with log.open("wb") as fh:
        proc = subprocess.Popen(
            [IKG, "worker", f"--hostname={name}@%h", "--concurrency=1", "--loglevel=INFO"],
            stdout=fh,
            stderr=subprocess.STDOUT,
            env=env,
            cwd=REPO_ROOT,
            start_new_session=True,
        )
    return WorkerProcess(name, proc, log)


@pytest.fixture(scope="session")
def pool_worker(worker_settings: Settings, tmp_path_factory: pytest.TempPathFactory) -> Iterator[WorkerProcess]:
    """One real worker shared by the tests that do not kill it (started once: it imports
    torch, SB3 and MuJoCo, which takes a while on a busy machine)."""
    worker = launch_worker(worker_settings, "pool", tmp_path_factory.mktemp("pool-logs"))
    worker.wait_ready()
    yield worker
    worker.stop()


@pytest.fixture
def start_worker(worker_settings: Settings, tmp_path: Path) -> Iterator[StartWorker]:
    """Launch extra real ``ikg worker`` processes; all are stopped after the test."""
    started: list[WorkerProcess] = []

    def start(name: str, *, wait: bool = True, **overrides: Any) -> WorkerProcess:
        worker = launch_worker(worker_settings, name, tmp_path, **overrides)
        started.append(worker)
        if wait:
            worker.wait_ready()
        return worker

    yield start
    for worker in started:
        worker.stop()


@pytest.fixture
def jobs_api(worker_settings: Settings, redis_up: RedisServer, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    """The API over the real Neo4j, publishing to the test Redis that the workers consume."""
    from services.api.app import create_app

    with TestClient(create_app(worker_settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


@pytest.fixture
def queue_only(worker_settings: Settings, redis_up: RedisServer) -> tuple[Settings, redis.Redis]:
    """Settings on Redis database 1, which no worker consumes, emptied first: jobs stay queued."""
    settings = worker_settings.model_copy(update={"redis_url": redis_up.url.rsplit("/", 1)[0] + "/1"})
    client = redis.Redis(port=redis_up.port, db=1, socket_timeout=5)
    client.flushdb()
    return settings, client


@pytest.fixture
def queue_api(queue_only: tuple[Settings, redis.Redis], clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    """The API publishing to the unconsumed Redis database."""
    from services.api.app import create_app

    with TestClient(create_app(queue_only[0]), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


def _set_pool_consuming(settings: Settings, consuming: bool) -> None:
    """Make the shared pool worker consume the training queue, or stop, and check it did.

    A control broadcast is Redis pub/sub: one sent while the worker reconnects is lost,
    and under load the reply may not arrive (the connection is dropped), so it is sent
    again until the pool reports the queue state asked for."""
    from services.jobs.celery_app import TRAINING_QUEUE, make_celery

    celery = make_celery(settings)
    pool = f"pool@{socket.gethostname()}"
    deadline = time.monotonic() + 90
    while True:
        try:
            if consuming:
                celery.control.add_consumer(TRAINING_QUEUE, destination=[pool], reply=True, timeout=10)
            else:
                celery.control.cancel_consumer(TRAINING_QUEUE, destination=[pool], reply=True, timeout=10)
            queues = celery.control.inspect(destination=[pool], timeout=10).active_queues() or {}
            if pool in queues and any(q.get("name") == TRAINING_QUEUE for q in queues[pool]) == consuming:
                return
        except (redis.RedisError, OSError):
            pass
        if time.monotonic() > deadline:
            raise TimeoutError(f"the pool did not {'resume' if consuming else 'stop'} consuming {TRAINING_QUEUE}")
        time.sleep(1.0)


@contextmanager
def pool_paused(settings: Settings) -> Iterator[None]:
    """The shared pool worker stops taking training jobs (its reconciler keeps running),
    so a job goes to a worker a test started with settings of its own. It consumes again
    afterwards, whatever happened, so the next test has its pool."""
    try:
        _set_pool_consuming(settings, False)
        yield
    finally:
        _set_pool_consuming(settings, True)


def wait_for_job(
    api: TestClient, job_id: str, states: set[str], *, timeout: float = 180.0, worker: WorkerProcess | None = None
) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    job: dict[str, Any] = {}
    while time.monotonic() < deadline:
        job = api.get(f"/v1/jobs/{job_id}").json()
        if job.get("state") in states:
            return job
        time.sleep(0.3)
    tail = worker.log_text()[-4000:] if worker else ""
    raise TimeoutError(f"job {job_id} not in {states} after {timeout} s: {job}\n{tail}")


def tiny_job(n_arms: int = 2, timesteps: int = 200, **extra: Any) -> dict[str, Any]:
    """A training job small enough for a test: a few hundred transitions, one eval episode."""
    body: dict[str, Any] = {
        "spec": {
            "env": {"n_arms": n_arms, "horizon": 25},
            "train": {
                "learning_starts": 50,
                "batch_size": 32,
                "buffer_size": 5_000,
                "eval_every": 0,
                "checkpoint_every": 0,
                "report_every": 50,
                "net_arch": [32, 32],
            },
            "evaluation": {"episodes": 1},
        },
        "budget": {"timesteps": timesteps},
    }
    body.update(extra)
    return body


def wait_running(
    api: TestClient,
    job_id: str,
    *,
    min_timesteps: int = 1,
    timeout: float = 180.0,
    log: Callable[[], str] = lambda: "",
) -> dict[str, Any]:
    """The job, once it runs and has trained ``min_timesteps`` transitions; a job that ends
    first fails the test (``log``: a worker's log, for the time-out message)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = api.get(f"/v1/jobs/{job_id}").json()
        if job["state"] == "running" and job["progress"]["timesteps"] >= min_timesteps:
            return job
        assert job["state"] in ("queued", "running"), job
        time.sleep(0.3)
    raise TimeoutError(f"job {job_id} never reached {min_timesteps} transitions\n{log()[-3000:]}")
