"""At write-back a real worker renders the last evaluation episode and exports the actor
as ONNX, next to the artifact in the store; the API serves both, verified."""

from __future__ import annotations

import hashlib
import io
import math

import neo4j
import numpy as np
import onnxruntime as ort
from fastapi.testclient import TestClient
from PIL import Image

from services.sim.render import EPISODE_EVERY, EPISODE_SIZE
from tests.workers.conftest import WorkerProcess, tiny_job, wait_for_job


def test_a_trained_policy_comes_with_its_episode_and_its_onnx_actor(
    jobs_api: TestClient, pool_worker: WorkerProcess, clean_graph: neo4j.Driver
) -> None:
    body = tiny_job()
    job_id = jobs_api.post("/v1/jobs", json=body).json()["id"]
    job = wait_for_job(jobs_api, job_id, {"succeeded", "failed"}, worker=pool_worker)
    assert job["state"] == "succeeded", job.get("error")
    policy = jobs_api.get(f"/v1/policies/{job['policy_id']}").json()
    assert policy["episode_available"] and policy["onnx_available"], pool_worker.log_text()[-3000:]

    episode = jobs_api.get(f"/v1/policies/{policy['id']}/episode")
    assert episode.status_code == 200 and episode.headers["content-type"] == "image/gif"
    assert episode.headers["x-content-sha256"] == hashlib.sha256(episode.content).hexdigest()
    image = Image.open(io.BytesIO(episode.content))
    horizon = body["spec"]["env"]["horizon"]
    assert image.size == EPISODE_SIZE and image.n_frames == math.ceil(horizon / EPISODE_EVERY)

    onnx = jobs_api.get(f"/v1/policies/{policy['id']}/onnx")
    assert onnx.status_code == 200 and onnx.headers["x-content-sha256"] == hashlib.sha256(onnx.content).hexdigest()
    session = ort.InferenceSession(onnx.content, providers=["CPUExecutionProvider"])
    (obs_input,) = session.get_inputs()
    obs = np.zeros((3, obs_input.shape[1]), dtype=np.float32)
    (actions,) = session.run(None, {obs_input.name: obs})
    assert actions.shape[0] == 3 and np.all(np.abs(actions) <= 1.0)
