"""Every job is bounded before any work starts (OWASP API4, unrestricted resource consumption).

One test per finding. Each drives the real API, the real Neo4j, the real Redis and,
where a worker is involved, real ``ikg worker`` processes killed with real SIGKILLs.
"""

from __future__ import annotations

import asyncio
import os
import signal
import time
from pathlib import Path
from typing import Any

import neo4j
import pytest
import redis
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.models import PAPER_EXAMPLE
from services.graph.sync_client import SyncGraph
from services.jobs.celery_app import TRAINING_QUEUE
from services.jobs.reconciler import reconcile
from services.jobs.runner import run_job
from services.seed.loader import seed_files
from tests.conftest import WRITE_KEY
from tests.workers.conftest import StartWorker, WorkerProcess, pool_paused, tiny_job, wait_for_job

FINAL = {"succeeded", "failed", "cancelled"}


def _count(driver: neo4j.Driver, label: str) -> int:
    records, _, _ = driver.execute_query(f"MATCH (n:{label}) RETURN count(n) AS n")
    return int(records[0]["n"])


def _paths(response: Any) -> set[str]:
    return {v["path"] for v in response.json()["violations"]}


def _wait_running(api: TestClient, job_id: str, *, after: str | None = None, timeout: float = 180.0) -> dict[str, Any]:
    """The job running in a process other than ``after`` (the previous attempt's worker)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = api.get(f"/v1/jobs/{job_id}").json()
        if job["state"] == "running" and job["worker"] != after and job["progress"]["timesteps"] > 0:
            return job
        assert job["state"] in ("queued", "running"), job
        time.sleep(0.2)
    raise TimeoutError(f"job {job_id} never trained")


def _pid(job: dict[str, Any]) -> int:
    return int(job["worker"].rsplit(":", 1)[1])


def _waiting(settings: Settings, job_id: str) -> bool:
    """A message for the job waits in the training queue (delivered ones are not counted)."""
    client = redis.Redis.from_url(settings.redis_url)
    return any(job_id.encode() in raw for raw in client.lrange(TRAINING_QUEUE, 0, -1))


@pytest.mark.parametrize("n_arms", [0, 31, 2_000_000, 100_000_000])
def test_n_arms_outside_1_to_30_is_a_422_before_any_work(
    queue_api: TestClient, clean_graph: neo4j.Driver, n_arms: int
) -> None:
    response = queue_api.post("/v1/jobs", json=tiny_job(n_arms=n_arms))
    assert response.status_code == 422, response.text
    assert _paths(response) == {"body.spec.env.n_arms"}
    assert _count(clean_graph, "Job") == 0


def test_training_fields_have_ranges(queue_api: TestClient, clean_graph: neo4j.Driver) -> None:
    body = tiny_job()
    body["spec"]["train"].update(
        {"buffer_size": 10**12, "net_arch": [10**7, 10**7], "batch_size": 0, "gradient_steps": 10**9}
    )
    response = queue_api.post("/v1/jobs", json=body)
    assert response.status_code == 422, response.text
    paths = _paths(response)
    for name in ("buffer_size", "batch_size", "gradient_steps"):
        assert f"body.spec.train.{name}" in paths
    assert any(p.startswith("body.spec.train.net_arch") for p in paths)
    assert _count(clean_graph, "Job") == 0


def test_replay_memory_is_capped_by_the_settings(
    queue_only: tuple[Settings, redis.Redis], clean_graph: neo4j.Driver
) -> None:
    from services.api.app import create_app

    settings = queue_only[0].model_copy(update={"job_max_replay_bytes": 64 * 2**20})
    body = tiny_job(timesteps=1_000_000)
    body["spec"]["train"]["buffer_size"] = 1_000_000  # in range, but ~800 MiB for 2 arms
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as api:
        response = api.post("/v1/jobs", json=body)
    assert response.status_code == 422 and _paths(response) == {"body.spec.train.buffer_size"}
    assert "IKG_JOB_MAX_REPLAY_BYTES" in response.text
    assert _count(clean_graph, "Job") == 0


def test_configure_with_train_obeys_the_budget_caps(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    request = {**PAPER_EXAMPLE, "train": True, "force_train": True, "budget": {"timesteps": 10**12}}
    response = jobs_api.post("/v1/configure", json=request)
    assert response.status_code == 422, response.text
    assert _paths(response) == {"body.budget.timesteps"} and "IKG_JOB_MAX_TIMESTEPS" in response.text
    forever = {**request, "budget": {"timesteps": 1_000, "wall_clock_s": 10**9}}
    assert _paths(jobs_api.post("/v1/configure", json=forever)) == {"body.budget.wall_clock_s"}
    assert _count(clean_graph, "Job") == 0


def test_a_job_past_lowered_caps_is_failed_not_re_enqueued(
    queue_api: TestClient, queue_only: tuple[Settings, redis.Redis], clean_graph: neo4j.Driver
) -> None:
    """The reconciler re-enqueues a job Redis lost only if it still fits the caps."""
    settings, queue = queue_only
    job_id = queue_api.post("/v1/jobs", json=tiny_job(timesteps=1_000)).json()["id"]
    queue.delete(TRAINING_QUEUE)  # Redis lost the message
    lowered = settings.model_copy(update={"job_max_timesteps": 500, "job_requeue_after_s": 0.0})
    graph = SyncGraph(lowered)
    enqueued: list[str] = []
    try:
        report = reconcile(graph=graph, redis_client=queue, enqueue=enqueued.append, settings=lowered, queue="training")
    finally:
        graph.close()
    assert report.failed_refused == [job_id] and enqueued == []
    job = queue_api.get(f"/v1/jobs/{job_id}").json()
    assert job["state"] == "failed" and "IKG_JOB_MAX_TIMESTEPS" in job["error"]


def test_a_poison_job_ends_failed_after_max_attempts(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess
) -> None:
    """Every attempt's worker process is SIGKILLed (as the OOM killer would): the job is
    started ``job_max_attempts`` times, then refused at the next claim, and not again."""
    job_id = jobs_api.post("/v1/jobs", json=tiny_job(budget={"timesteps": 200_000, "wall_clock_s": 120})).json()["id"]
    previous = None
    for attempt in range(1, worker_settings.job_max_attempts + 1):
        running = _wait_running(jobs_api, job_id, after=previous)
        assert running["attempts"] == attempt, running
        os.kill(_pid(running), signal.SIGKILL)
        previous = running["worker"]
    job = wait_for_job(jobs_api, job_id, FINAL, timeout=120, worker=pool_worker)
    assert job["state"] == "failed", job
    assert job["attempts"] == worker_settings.job_max_attempts
    assert "IKG_JOB_MAX_ATTEMPTS" in job["error"]
    time.sleep(3 * worker_settings.reconcile_every_s)
    again = jobs_api.get(f"/v1/jobs/{job_id}").json()
    assert (again["state"], again["attempts"]) == ("failed", worker_settings.job_max_attempts)
    assert not _waiting(worker_settings, job_id), "not delivered again"


def test_a_cancel_followed_by_a_lost_worker_ends_cancelled(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess, start_worker: StartWorker
) -> None:
    """The worker is frozen before it can read the cancel, then SIGKILLed with its pool
    child; the reconciler finds the stale job and ends it ``cancelled``."""
    lost = start_worker("lost")
    with pool_paused(worker_settings):
        job_id = jobs_api.post("/v1/jobs", json=tiny_job(budget={"timesteps": 200_000, "wall_clock_s": 120})).json()[
            "id"
        ]
        running = _wait_running(jobs_api, job_id)
        assert _pid(running) in lost.pool_children()
        os.killpg(lost.proc.pid, signal.SIGSTOP)  # no heartbeat can read the cancel now
        cancel = jobs_api.delete(f"/v1/jobs/{job_id}").json()
        assert cancel["state"] == "running" and cancel["cancel_requested"]
        lost.kill()
    job = wait_for_job(jobs_api, job_id, FINAL, timeout=120, worker=pool_worker)
    assert job["state"] == "cancelled" and job["policy_id"] is None, job
    time.sleep(3 * worker_settings.reconcile_every_s)
    assert jobs_api.get(f"/v1/jobs/{job_id}").json()["state"] == "cancelled", "and it stays cancelled"
    assert not _waiting(worker_settings, job_id), "never re-enqueued (the lost delivery stays unacknowledged)"


def test_job_ids_with_slash_or_dotdot_never_become_paths(
    queue_api: TestClient, queue_only: tuple[Settings, redis.Redis], clean_graph: neo4j.Driver, tmp_path: Path
) -> None:
    """The API refuses such ids; a Job node holding one anyway (not written by this
    service's create) is failed at claim, and no directory is made for it."""
    for bad in ("job:../../etc", "job:a/b", "job:..", "job:x%2F..%2Fy"):
        assert queue_api.post("/v1/jobs", json=tiny_job(id=bad)).status_code == 422
    settings = queue_only[0].model_copy(update={"runs_dir": tmp_path / "runs"})
    evil = "job:x/../../../escaped"
    clean_graph.execute_query(
        "CREATE (j:IkgNode:Job {id: $id, name: 'forged', kind: 'training', status: 'queued', spec_json: '{}',"
        " budget_json: '{}', created_ts: 0.0})",
        id=evil,
    )
    graph = SyncGraph(settings)
    try:
        outcome = run_job(evil, settings=settings, graph=graph)
    finally:
        graph.close()
    # A running worker's reconciler may have refused it first (the same check): then
    # this delivery finds it finished.
    assert outcome.outcome in ("failed", "duplicate"), outcome
    assert not any(tmp_path.rglob("*escaped*")) and not (tmp_path / "runs").exists()
    records, _, _ = clean_graph.execute_query("MATCH (j:Job {id: $id}) RETURN j.status AS s, j.error AS e", id=evil)
    assert records[0]["s"] == "failed" and "does not match" in records[0]["e"]


def test_queued_jobs_are_capped_with_429_and_retry_after(
    queue_only: tuple[Settings, redis.Redis], clean_graph: neo4j.Driver
) -> None:
    from services.api.app import create_app

    settings = queue_only[0].model_copy(update={"job_max_queued": 3, "job_queue_retry_after_s": 17})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as api:
        ids = [api.post("/v1/jobs", json=tiny_job()).json()["id"] for _ in range(3)]
        full = api.post("/v1/jobs", json=tiny_job())
        assert full.status_code == 429 and full.headers["retry-after"] == "17", full.text
        assert full.headers["content-type"].startswith("application/problem+json")
        assert _count(clean_graph, "Job") == 3
        assert api.post("/v1/jobs", json=tiny_job(id=ids[0])).status_code == 200, "an existing id is no new job"
        assert api.delete(f"/v1/jobs/{ids[0]}").json()["state"] == "cancelled"
        assert api.post("/v1/jobs", json=tiny_job()).status_code == 202, "room again"


def test_artifacts_are_size_capped(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess, start_worker: StartWorker
) -> None:
    small = start_worker("small-store", artifact_max_bytes=4096)
    with pool_paused(worker_settings):
        job_id = jobs_api.post("/v1/jobs", json=tiny_job()).json()["id"]
        job = wait_for_job(jobs_api, job_id, FINAL, timeout=240, worker=small)
    assert job["state"] == "failed" and job["policy_id"] is None, job
    assert "IKG_ARTIFACT_MAX_BYTES" in job["error"]
