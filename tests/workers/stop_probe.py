"""Run only by tests/test_stop_cleanly.py, through `make test` (the file name keeps it out of the
normal collection):
brings up the test Neo4j, Redis and a worker, says so, and waits to be stopped."""

from __future__ import annotations

import os
import time
from pathlib import Path

from tests.workers.conftest import RedisServer, WorkerProcess


def test_wait_to_be_stopped(pool_worker: WorkerProcess, redis_server: RedisServer) -> None:
    Path(os.environ["STOP_PROBE_READY"]).write_text(
        f"{pool_worker.proc.pid} {redis_server.proc.pid if redis_server.proc else 0}\n", encoding="utf-8"
    )
    time.sleep(600)
