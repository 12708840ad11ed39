"""The worker fixtures live in ``tests/workers/fixtures.py``, a plugin of ``tests/conftest.py``
(so ``tests/security`` shares the same Redis and pool worker); the helpers the test
modules import are re-exported here."""

from __future__ import annotations

from tests.workers.fixtures import (
    FAST,
    IKG,
    RedisServer,
    StartWorker,
    WorkerProcess,
    launch_worker,
    pool_paused,
    settings_env,
    tiny_job,
    wait_for_job,
    wait_running,
)

__all__ = [
    "FAST",
    "IKG",
    "RedisServer",
    "StartWorker",
    "WorkerProcess",
    "launch_worker",
    "pool_paused",
    "settings_env",
    "tiny_job",
    "wait_for_job",
    "wait_running",
]
