"""Failure cases with real processes: two workers at once, SIGKILLed workers and pool
children, a Redis restart that loses queued messages, cancelling a running job."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.jobs.celery_app import TRAINING_QUEUE
from tests.workers.conftest import (
    RedisServer,
    WorkerProcess,
    launch_worker,
    pool_paused,
    tiny_job,
    wait_for_job,
    wait_running,
)

FINAL = {"succeeded", "failed", "cancelled"}


@pytest.fixture(scope="module")
def second_worker(
    worker_settings: Settings, pool_worker: WorkerProcess, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[WorkerProcess]:
    worker = launch_worker(worker_settings, "second", tmp_path_factory.mktemp("second-logs"))
    worker.wait_ready()
    yield worker
    worker.stop()


def _long_job(wall_clock_s: float = 6) -> dict[str, Any]:
    """Trains until its wall-clock budget ends; the timesteps cap is far away."""
    return tiny_job(timesteps=200_000, budget={"timesteps": 200_000, "wall_clock_s": wall_clock_s})


def _runner(job: dict[str, Any], *workers: WorkerProcess) -> WorkerProcess:
    pid = int(job["worker"].rsplit(":", 1)[1])
    return next(w for w in workers if pid in w.pool_children())


def test_two_workers_train_two_jobs_at_once(
    jobs_api: TestClient, pool_worker: WorkerProcess, second_worker: WorkerProcess, clean_graph: neo4j.Driver
) -> None:
    ids = [jobs_api.post("/v1/jobs", json=_long_job(8)).json()["id"] for _ in range(2)]
    jobs = [wait_for_job(jobs_api, i, FINAL, timeout=300, worker=second_worker) for i in ids]
    assert [j["state"] for j in jobs] == ["succeeded", "succeeded"]
    assert {_runner(j, pool_worker, second_worker).name for j in jobs} == {"pool", "second"}, "one job each"
    first, last = sorted(jobs, key=lambda j: j["started_ts"])
    assert last["started_ts"] < first["finished_ts"], "the two trainings overlapped in time"
    assert all(j["attempts"] == 1 for j in jobs), "each finished once"
    records, _, _ = clean_graph.execute_query("MATCH (j:Job)-[:PRODUCED]->(p:Policy) RETURN j.id AS j, count(p) AS n")
    assert {r["j"]: r["n"] for r in records} == {i: 1 for i in ids}


def test_sigkilled_pool_child_is_taken_over_at_once(
    jobs_api: TestClient, pool_worker: WorkerProcess, second_worker: WorkerProcess
) -> None:
    job_id = jobs_api.post("/v1/jobs", json=_long_job()).json()["id"]
    running = wait_running(jobs_api, job_id)
    worker = _runner(running, pool_worker, second_worker)
    os.kill(int(running["worker"].rsplit(":", 1)[1]), signal.SIGKILL)  # the main process survives
    job = wait_for_job(jobs_api, job_id, FINAL, timeout=240, worker=worker)
    assert job["state"] == "succeeded" and job["attempts"] == 2, job
    assert job["worker"] != running["worker"]


def test_sigkilled_worker_job_is_redelivered_and_finishes(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess, second_worker: WorkerProcess
) -> None:
    with pool_paused(worker_settings):  # resumed even if a step fails, so the next tests have a pool
        job_id = jobs_api.post("/v1/jobs", json=_long_job()).json()["id"]
        running = wait_running(jobs_api, job_id)
        assert _runner(running, second_worker) is second_worker
        second_worker.kill()  # main process and pool child, SIGKILL: no ack, no clean shutdown
        assert jobs_api.get(f"/v1/jobs/{job_id}").json()["state"] == "running"
    job = wait_for_job(jobs_api, job_id, FINAL, timeout=240, worker=pool_worker)
    assert job["state"] == "succeeded", job
    assert job["attempts"] == 2 and job["policy_id"]
    assert job["worker"] != running["worker"]


def test_redis_restart_loses_no_job_and_cancel_keeps_checkpoint(
    jobs_api: TestClient, redis_up: RedisServer, pool_worker: WorkerProcess
) -> None:
    long_id = jobs_api.post("/v1/jobs", json=_long_job(120)).json()["id"]
    wait_running(jobs_api, long_id, min_timesteps=20)
    waiting = [jobs_api.post("/v1/jobs", json={"kind": "noop"}).json()["id"] for _ in range(2)]
    assert redis_up.client().llen(TRAINING_QUEUE) == 2, "the busy worker leaves them queued in Redis"
    run_id = redis_up.client().info("server")["run_id"]
    redis_up.restart()  # no persistence: the queued messages are gone
    # A fresh server holds nothing; the reconciler (every second here) may already have
    # re-enqueued the two jobs from Neo4j, so the queue's length is not asserted.
    assert redis_up.client().info("server")["run_id"] != run_id

    response = jobs_api.delete(f"/v1/jobs/{long_id}")
    assert response.status_code == 200 and response.json()["cancel_requested"]
    cancelled = wait_for_job(jobs_api, long_id, FINAL, timeout=120, worker=pool_worker)
    assert cancelled["state"] == "cancelled" and cancelled["policy_id"] is None
    assert 0 < cancelled["progress"]["timesteps"] < 200_000
    checkpoint = Path(cancelled["checkpoint_path"])
    assert (checkpoint / "policy.zip").is_file() and (checkpoint / "policy.json").is_file()
    assert jobs_api.delete(f"/v1/jobs/{long_id}").status_code == 200, "cancelling again is a no-op"

    for job_id in waiting:  # the reconciler re-enqueues them from Neo4j
        assert wait_for_job(jobs_api, job_id, FINAL, timeout=120, worker=pool_worker)["state"] == "succeeded"
