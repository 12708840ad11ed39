"""The claim and the reconciler decide, before any work, whether a delivery may run.

Real Neo4j, no worker: each case ends before training starts, so ``run_job`` returns
without importing the trainer.
"""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from typing import Any

import neo4j
import pytest
import redis

from services.core.settings import Settings
from services.graph.sync_client import SyncGraph
from services.jobs.reconciler import reconcile
from services.jobs.runner import InvalidJobId, job_run_dir, run_job

STALE_AFTER_S = 1.0
"""Here a heartbeat is stale after 1 s. The shared test worker's reconciler, which may be
running on the same Neo4j, waits 10 s (``tests/workers/fixtures.FAST``), so the jobs of
these tests, 3 s old, are this module's alone."""


@pytest.fixture
def graph(neo4j_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Any) -> Iterator[SyncGraph]:
    g = SyncGraph(neo4j_settings.model_copy(update={"runs_dir": tmp_path / "runs", "job_stale_after_s": STALE_AFTER_S}))
    yield g
    g.close()


def _stale() -> float:
    return time.time() - 3 * STALE_AFTER_S


def _job(driver: neo4j.Driver, job_id: str, **props: Any) -> None:
    base = {
        "name": job_id,
        "kind": "training",
        "status": "queued",
        "spec_json": json.dumps({"env": {"n_arms": 2}}),
        "budget_json": json.dumps({"timesteps": 100}),
        "created_ts": time.time(),
        "attempts": 0,
    }
    driver.execute_query("CREATE (j:IkgNode:Job {id: $id}) SET j += $props", id=job_id, props={**base, **props})


def _state(driver: neo4j.Driver, job_id: str) -> dict[str, Any]:
    records, _, _ = driver.execute_query("MATCH (j:Job {id: $id}) RETURN properties(j) AS p", id=job_id)
    return dict(records[0]["p"])


def test_out_of_attempts_is_failed_at_claim(graph: SyncGraph, clean_graph: neo4j.Driver) -> None:
    settings = graph.settings
    stale = _stale()
    _job(clean_graph, "job:poison", status="running", attempts=settings.job_max_attempts, heartbeat_ts=stale)
    outcome = run_job("job:poison", settings=settings, graph=graph)
    state = _state(clean_graph, "job:poison")
    assert outcome.outcome == state["status"] == "failed"
    assert state["attempts"] == settings.job_max_attempts and "IKG_JOB_MAX_ATTEMPTS" in state["error"]
    assert "claim" not in state


def test_a_pending_cancel_ends_cancelled_at_claim(graph: SyncGraph, clean_graph: neo4j.Driver) -> None:
    stale = _stale()
    _job(clean_graph, "job:cancelled", status="running", attempts=1, heartbeat_ts=stale, cancel_requested=True)
    assert run_job("job:cancelled", settings=graph.settings, graph=graph).outcome == "cancelled"
    state = _state(clean_graph, "job:cancelled")
    assert state["status"] == "cancelled" and state["attempts"] == 1 and state["finished_ts"]


def test_a_job_past_the_caps_is_refused_at_claim(graph: SyncGraph, clean_graph: neo4j.Driver) -> None:
    _job(clean_graph, "job:huge", budget_json=json.dumps({"timesteps": graph.settings.job_max_timesteps + 1}))
    assert run_job("job:huge", settings=graph.settings, graph=graph).outcome == "failed"
    state = _state(clean_graph, "job:huge")
    assert "IKG_JOB_MAX_TIMESTEPS" in state["error"] and state["attempts"] == 0


def test_the_reconciler_ends_a_lost_cancelled_job_cancelled(
    graph: SyncGraph, clean_graph: neo4j.Driver, tmp_path: Any
) -> None:
    settings = graph.settings
    stale = _stale()
    _job(clean_graph, "job:lost", status="running", attempts=1, heartbeat_ts=stale, cancel_requested=True)
    _job(clean_graph, "job:retry", status="running", attempts=1, heartbeat_ts=stale)
    enqueued: list[str] = []
    idle = redis.Redis(port=1, socket_connect_timeout=0.1)  # never reached: nothing is queued
    report = reconcile(graph=graph, redis_client=idle, enqueue=enqueued.append, settings=settings, queue="training")
    assert report.cancelled_stale == ["job:lost"] and report.requeued_stale == ["job:retry"]
    assert enqueued == ["job:retry"]
    assert _state(clean_graph, "job:lost")["status"] == "cancelled"
    assert _state(clean_graph, "job:retry")["status"] == "queued"


@pytest.mark.parametrize("job_id", ["job:../x", "job:a/b", "job:..", "policy:x", "job:"])
def test_run_dirs_are_only_built_from_valid_job_ids(neo4j_settings: Settings, job_id: str) -> None:
    with pytest.raises(InvalidJobId):
        job_run_dir(neo4j_settings, job_id)
    assert job_run_dir(neo4j_settings, "job:ab-1_c").parent == neo4j_settings.job_runs_dir.resolve()
