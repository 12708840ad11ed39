"""The job endpoints against real Neo4j and real Redis (no worker: jobs stay queued)."""

from __future__ import annotations

import json

import redis
from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.jobs.queue import job_ids_in_redis
from tests.conftest import READ_KEY
from tests.workers.conftest import RedisServer, tiny_job

QueueOnly = tuple[Settings, redis.Redis]


def test_post_records_a_queued_job_and_enqueues_it(queue_api: TestClient, queue_only: QueueOnly) -> None:
    response = queue_api.post("/v1/jobs", json=tiny_job())
    assert response.status_code == 202, response.text
    job = response.json()
    assert job["state"] == "queued" and job["id"].startswith("job:")
    assert response.headers["location"] == f"/v1/jobs/{job['id']}"
    assert job["budget"]["timesteps"] == 200
    assert job_ids_in_redis(queue_only[1], "training") == {job["id"]}
    assert queue_api.get(f"/v1/jobs/{job['id']}").json()["state"] == "queued"


def test_same_id_is_idempotent(queue_api: TestClient, queue_only: QueueOnly) -> None:
    body = tiny_job(id="job:idem-1")
    first = queue_api.post("/v1/jobs", json=body)
    again = queue_api.post("/v1/jobs", json=body)
    assert (first.status_code, again.status_code) == (202, 200)
    assert again.json()["created_ts"] == first.json()["created_ts"]
    assert queue_only[1].llen("training") == 1


def test_list_filters_by_state_and_pages(queue_api: TestClient) -> None:
    ids = [queue_api.post("/v1/jobs", json=tiny_job()).json()["id"] for _ in range(3)]
    assert queue_api.delete(f"/v1/jobs/{ids[0]}").json()["state"] == "cancelled"
    queued = queue_api.get("/v1/jobs", params={"state": "queued"}).json()["items"]
    assert {j["id"] for j in queued} == set(ids[1:])
    page1 = queue_api.get("/v1/jobs", params={"limit": 2}).json()
    page2 = queue_api.get("/v1/jobs", params={"limit": 2, "cursor": page1["next_cursor"]}).json()
    seen = [j["id"] for j in page1["items"] + page2["items"]]
    assert sorted(seen) == sorted(ids) and page2["next_cursor"] is None
    assert seen == list(reversed(ids)), "newest first"
    bad = queue_api.get("/v1/jobs", params={"cursor": "nonsense"})
    assert bad.status_code == 422 and bad.json()["violations"][0]["path"] == "query.cursor"


def test_cancel_a_queued_job(queue_api: TestClient) -> None:
    job_id = queue_api.post("/v1/jobs", json=tiny_job()).json()["id"]
    cancelled = queue_api.delete(f"/v1/jobs/{job_id}")
    assert cancelled.status_code == 200 and cancelled.json()["state"] == "cancelled"
    assert queue_api.delete(f"/v1/jobs/{job_id}").status_code == 200, "cancelling twice is idempotent"
    assert queue_api.delete("/v1/jobs/job:nope").status_code == 404
    assert queue_api.get("/v1/jobs/job:nope").status_code == 404


def test_spec_may_not_name_paths_or_unknown_fields(queue_api: TestClient, queue_only: QueueOnly) -> None:
    body = tiny_job()
    body["spec"]["train"]["out_dir"] = "/etc"
    body["spec"]["train"]["init_policy"] = "/tmp/evil.zip"
    body["spec"]["env"]["seed"] = 3
    response = queue_api.post("/v1/jobs", json=body)
    assert response.status_code == 422
    text = json.dumps(response.json()["violations"])
    assert "out_dir" in text and "init_policy" in text and "seed" in text
    too_big = tiny_job(budget={"timesteps": queue_only[0].job_max_timesteps + 1, "wall_clock_s": 1e9})
    response = queue_api.post("/v1/jobs", json=too_big)
    assert response.status_code == 422
    assert {v["path"] for v in response.json()["violations"]} == {"body.budget.timesteps", "body.budget.wall_clock_s"}
    wrong_type = tiny_job()
    wrong_type["spec"]["env"]["action_mode"] = "teleport"
    assert queue_api.post("/v1/jobs", json=wrong_type).status_code == 422
    assert queue_api.get("/v1/jobs", params={"state": "lost"}).status_code == 422


def test_scopes(queue_api: TestClient) -> None:
    assert queue_api.post("/v1/jobs", json=tiny_job(), headers={"X-API-Key": READ_KEY}).status_code == 403
    assert queue_api.get("/v1/jobs", headers={"X-API-Key": READ_KEY}).status_code == 200
    assert queue_api.get("/v1/jobs", headers={"X-API-Key": ""}).status_code == 401


def test_redis_down_still_records_the_job(queue_api: TestClient, redis_up: RedisServer) -> None:
    redis_up.stop()
    try:
        response = queue_api.post("/v1/jobs", json=tiny_job())
        assert response.status_code == 202
        assert queue_api.get(f"/v1/jobs/{response.json()['id']}").json()["state"] == "queued"
    finally:
        redis_up.start()
