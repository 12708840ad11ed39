"""A redelivered job resumes from its checkpoint: a real worker is SIGKILLed mid-training,
the reconciler re-enqueues the job, and the next worker goes on from the checkpoint's
transition count instead of from zero."""

from __future__ import annotations

from pathlib import Path

from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.marl.checkpoint import CHECKPOINT_DIR, read_manifest
from tests.workers.conftest import StartWorker, WorkerProcess, pool_paused, tiny_job, wait_for_job, wait_running

BUDGET = 1_500
CHECKPOINT_EVERY = 200


def test_sigkilled_job_resumes_from_its_last_checkpoint(
    jobs_api: TestClient, worker_settings: Settings, pool_worker: WorkerProcess, start_worker: StartWorker
) -> None:
    body = tiny_job(timesteps=BUDGET)
    body["spec"]["train"]["checkpoint_every"] = CHECKPOINT_EVERY
    with pool_paused(worker_settings):  # the job goes to the worker that is killed
        doomed = start_worker("doomed")
        job_id = jobs_api.post("/v1/jobs", json=body).json()["id"]
        running = wait_running(
            jobs_api, job_id, min_timesteps=2 * CHECKPOINT_EVERY + 50, timeout=300, log=doomed.log_text
        )
        doomed.kill()  # SIGKILL, main process and pool child: no ack, no clean shutdown
        checkpoint = read_manifest(Path(running["checkpoint_path"]) / CHECKPOINT_DIR)
        assert checkpoint is not None and checkpoint.timesteps >= 2 * CHECKPOINT_EVERY
        assert jobs_api.get(f"/v1/jobs/{job_id}").json()["state"] == "running"

    job = wait_for_job(jobs_api, job_id, {"succeeded", "failed", "cancelled"}, timeout=300, worker=pool_worker)
    assert job["state"] == "succeeded" and job["attempts"] == 2, job
    assert job["checkpoint_path"] != running["checkpoint_path"], "the second attempt has its own run directory"
    assert job["progress"]["resumed_from_timesteps"] == checkpoint.timesteps > 0
    assert job["progress"]["timesteps"] == BUDGET, "the count went on to the budget, not past it"
    policy = jobs_api.get(f"/v1/policies/{job['policy_id']}").json()
    assert policy["metrics"]["trained_steps"] == BUDGET, policy["metrics"]
    assert not (Path(running["checkpoint_path"]) / CHECKPOINT_DIR).exists(), "checkpoints go once the policy is in"
