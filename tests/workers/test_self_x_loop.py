"""End to end, the paper's Self-X loop: configure -> train on a real worker -> Policy -> reuse.

1. ``POST /v1/configure`` with the paper's 4-UR5 task, ``train: true`` and a tiny budget
   queues a job (``reused: false`` + ``job_id``);
2. a real worker trains it through real Redis; the Policy lands in the graph with its
   evaluation and artifact (below the service's reuse thresholds: no SOLVED_BY links);
3. the identical request, accepting any evaluation, is answered by reuse (``reused:
   true`` + the same ``policy_id``), with no new job;
4. ``POST /v1/jobs`` takes the answer's ``marl_spec`` as it is and carries its hash.
"""

from __future__ import annotations

import asyncio
import time

import neo4j
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.models import PAPER_EXAMPLE
from services.seed.loader import seed_files
from tests.conftest import READ_KEY
from tests.workers.conftest import WorkerProcess, wait_for_job

TRAIN = {
    **PAPER_EXAMPLE,
    "train": True,
    "min_success_rate": 0.0,  # a tiny budget learns little; any evaluation counts here
    "max_collision_rate": 1.0,
    "budget": {"timesteps": 400},
    "training": {
        "train": {
            "learning_starts": 100,
            "batch_size": 32,
            "net_arch": [32, 32],
            "eval_every": 0,
            "checkpoint_every": 0,
        },
        "evaluation": {"episodes": 1},
    },
}


def _count(driver: neo4j.Driver, label: str) -> int:
    records, _, _ = driver.execute_query(f"MATCH (n:{label}) RETURN count(n) AS n")
    return int(records[0]["n"])


def test_configure_trains_once_then_reuses(
    jobs_api: TestClient, pool_worker: WorkerProcess, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    assert jobs_api.post("/v1/configure", json=TRAIN, headers={"X-API-Key": READ_KEY}).status_code == 403

    t0 = time.perf_counter()
    response = jobs_api.post("/v1/configure", json=TRAIN)
    first = response.json()
    assert response.status_code == 200, first
    assert first["reused"] is False and first["job_id"] and first["training_needed"] is True
    assert first["policy_id"] is None
    again_while_queued = jobs_api.post("/v1/configure", json=TRAIN).json()
    assert again_while_queued["job_id"] == first["job_id"], "the same configuration joins the queued job"

    job = wait_for_job(jobs_api, first["job_id"], {"succeeded", "failed", "cancelled"}, timeout=400, worker=pool_worker)
    trained_s = time.perf_counter() - t0
    assert job["state"] == "succeeded", job
    assert job["config_hash"] == first["config_hash"]
    policy = jobs_api.get(f"/v1/policies/{job['policy_id']}").json()
    assert policy["artifact_available"] and policy["metrics"]["trained_steps"] >= 400
    assert policy["n_agents"] == 4 and policy["evaluation"]["episodes"] == 1
    assert policy["evaluation"]["target_distribution"] == first["marl_spec"]["targets"]["distribution"]
    assert policy["evaluation"]["seed"] == 10_000 and policy["task_id"] == "task:multi_robot_reaching"
    assert policy["evaluation"]["success_rate"] < 0.8, "a 400-step policy is below the default threshold"
    assert policy["solved_for"] == [] and policy["configurations"], "stored and TRAINED_WITH, solving nothing"

    t1 = time.perf_counter()
    second = jobs_api.post("/v1/configure", json=TRAIN).json()
    reuse_s = time.perf_counter() - t1
    assert second["reused"] is True and second["policy_id"] == job["policy_id"] and second["job_id"] is None
    assert second["training_needed"] is False and second["reuse"]["method"] == "config_hash"
    assert _count(clean_graph, "Job") == 1, "reuse queued nothing"
    assert reuse_s < trained_s

    deadline = time.monotonic() + 120  # the Eq. 13 complement runs after write-back, on the default queue
    while jobs_api.get(f"/v1/jobs/{job['id']}").json()["complement"] is None and time.monotonic() < deadline:
        time.sleep(0.5)
    complement = jobs_api.get(f"/v1/jobs/{job['id']}").json()["complement"]
    assert complement is not None and (complement["skipped"] or complement["refreshed"] > 0), complement

    default = jobs_api.post("/v1/configure", json=PAPER_EXAMPLE).json()  # the service's thresholds
    assert default["reused"] is False
    why = {r["id"]: " | ".join(r["reasons"]) for r in default["reuse"]["rejected"]}
    assert "(min_success_rate)" in why[job["policy_id"]] and "config_hash" not in why[job["policy_id"]]

    from_spec = jobs_api.post("/v1/jobs", json={"marl_spec": first["marl_spec"], "budget": {"timesteps": 400}})
    assert from_spec.status_code == 202, from_spec.text
    assert from_spec.json()["config_hash"] == first["config_hash"]
    assert jobs_api.delete(f"/v1/jobs/{from_spec.json()['id']}").status_code == 200

    forced = jobs_api.post("/v1/configure", json={**TRAIN, "force_train": True}).json()
    assert forced["reused"] is False and forced["job_id"] not in (None, first["job_id"])
    assert jobs_api.delete(f"/v1/jobs/{forced['job_id']}").status_code == 200
    without_train = jobs_api.post("/v1/configure", json={**PAPER_EXAMPLE, "min_success_rate": 1.0}).json()
    assert without_train["reused"] is False and without_train["job_id"] is None
