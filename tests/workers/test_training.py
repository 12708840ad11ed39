"""A real worker trains a tiny job through real Redis and writes the Policy back (Step 4)."""

from __future__ import annotations

import hashlib
import json

import neo4j
from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.jobs.celery_app import RUN_JOB_TASK, TRAINING_QUEUE, make_celery
from services.policies.loader import load_model
from services.policies.store import ArtifactStore
from tests.workers.conftest import StartWorker, WorkerProcess, pool_paused, tiny_job, wait_for_job


def _links(driver: neo4j.Driver, policy_id: str) -> set[tuple[str, str]]:
    records, _, _ = driver.execute_query(
        "MATCH (a:IkgNode)-[r]-(p:Policy {id: $id}) RETURN type(r) AS t, a.id AS other", id=policy_id
    )
    return {(r["t"], r["other"]) for r in records}


def test_job_trains_and_writes_back_a_policy(
    jobs_api: TestClient, pool_worker: WorkerProcess, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    jobs_api.post(
        "/v1/ingest",
        json={
            "nodes": [
                {"id": "task:reach2", "label": "Task", "properties": {"name": "2 UR5 reach"}},
                {"id": "resource:ur5", "label": "Resource", "properties": {"name": "UR5"}},
            ]
        },
    ).raise_for_status()
    worker = pool_worker
    body = tiny_job(task_id="task:reach2", resource_ids=["resource:ur5"])
    job_id = jobs_api.post("/v1/jobs", json=body).json()["id"]
    job = wait_for_job(jobs_api, job_id, {"succeeded", "failed"}, worker=worker)
    assert job["state"] == "succeeded", job
    assert job["attempts"] == 1 and job["progress"]["timesteps"] >= 200
    assert job["progress"]["curve_point"] is not None
    assert all(job["phases"][k] is not None for k in ("queue_wait_s", "train_s", "eval_s", "writeback_s"))

    policy_id = job["policy_id"]
    policy = jobs_api.get(f"/v1/policies/{policy_id}").json()
    assert policy["artifact_available"] and policy["job_id"] == job_id
    evaluation = policy["evaluation"]
    assert evaluation["episodes"] == 1 and evaluation["seed"] == 10_000 and evaluation["n_arms"] == 2
    assert evaluation["target_distribution"] == "contested" and 0.0 <= evaluation["success_rate"] <= 1.0
    assert policy["metrics"]["trained_steps"] >= 200 and policy["task_id"] == "task:reach2"
    assert policy["n_agents"] == 2 and policy["config_hash"] == job["config_hash"]
    assert policy["versions"]["stable_baselines3"]
    links = _links(clean_graph, policy_id)
    config_id = policy["configurations"][0]
    assert ("TRAINED_WITH", config_id) in links and ("PRODUCED", job_id) in links
    solves = evaluation["success_rate"] >= 0.8 and evaluation["collision_rate"] <= 0.02  # the settings' thresholds
    solved_by = {("SOLVED_BY", "task:reach2"), ("SOLVED_BY", "resource:ur5"), ("SOLVED_BY", config_id)}
    assert (solved_by <= links) if solves else not any(t == "SOLVED_BY" for t, _ in links), (evaluation, links)

    artifact = jobs_api.get(f"/v1/policies/{policy_id}/artifact")
    assert artifact.status_code == 200 and artifact.headers["content-type"] == "application/zip"
    assert hashlib.sha256(artifact.content).hexdigest() == policy["sha256"] == artifact.headers["x-content-sha256"]
    curve = jobs_api.get(f"/v1/policies/{policy_id}/curve.png")
    assert curve.status_code == 200 and curve.content.startswith(b"\x89PNG")
    model = load_model(ArtifactStore(worker_settings.artifact_store_dir), policy["sha256"])
    assert model.observation_space.shape is not None

    # A duplicate delivery of the same job (Celery redelivery) changes nothing.
    celery = make_celery(worker_settings)
    celery.send_task(RUN_JOB_TASK, args=[{"job_id": job_id}], queue=TRAINING_QUEUE).get(timeout=120)
    again = jobs_api.get(f"/v1/jobs/{job_id}").json()
    assert again["attempts"] == 1 and again["finished_ts"] == job["finished_ts"]
    assert again["state"] == "succeeded" and again["policy_id"] == policy_id
    records, _, _ = clean_graph.execute_query("MATCH (p:Policy) RETURN count(p) AS n")
    assert records[0]["n"] == 1
    assert json.loads(json.dumps(again["progress"])) == job["progress"]


def test_failed_training_is_recorded_and_shown(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess, start_worker: StartWorker
) -> None:
    """A training that fails inside the worker (here: past its time limit) ends ``failed``
    with the reason, and writes no policy."""
    short = start_worker("short", training_soft_time_limit_s=2)
    with pool_paused(worker_settings):
        job_id = jobs_api.post("/v1/jobs", json=tiny_job(budget={"timesteps": 200_000, "wall_clock_s": 600})).json()[
            "id"
        ]
        job = wait_for_job(jobs_api, job_id, {"succeeded", "failed"}, worker=short)
    assert job["state"] == "failed" and job["policy_id"] is None
    assert "SoftTimeLimitExceeded" in job["error"], job["error"]
