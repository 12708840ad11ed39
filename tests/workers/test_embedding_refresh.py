"""The semantic steps stay on after ingests: an ingest marks what it touched stale and
queues one debounced refresh on the default queue, which a real worker runs.

Real Neo4j, real Redis, a real ``ikg worker`` process; the model is trained on the seed
graph as ``ikg seed`` does.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Iterator
from typing import Any

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.models import PAPER_EXAMPLE
from services.decomposition.semantic_index import ensure_embeddings
from services.embedding.refresh_schedule import PENDING_KEY, changes_graph
from services.graph.client import GraphClient
from services.ingest.models import IngestResult, WriteCounts
from services.seed.loader import seed_files
from tests.conftest import WRITE_KEY
from tests.workers.conftest import RedisServer, WorkerProcess

DEBOUNCE_S = 8.0
REFRESH_DONE = "ikg.embedding.refresh"


def _new_part(i: int) -> dict[str, Any]:
    return {
        "nodes": [
            {
                "id": f"object:refresh_probe_{i}",
                "label": "ObjectEntity",
                "properties": {"name": f"quartz spacer ring {i}", "description": "a small ring placed between plates"},
            }
        ],
        "edges": [{"source": f"object:refresh_probe_{i}", "target": "task:pick", "type": "HAS_PROPERTY"}],
    }


def _refreshes(worker: WorkerProcess) -> int:
    return sum(1 for line in worker.log_text().splitlines() if REFRESH_DONE in line and "succeeded" in line)


def _wait(condition: Any, timeout: float, what: str, worker: WorkerProcess) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.5)
    raise TimeoutError(f"{what} after {timeout} s\n{worker.log_text()[-3000:]}")


@pytest.fixture
def seeded_api(worker_settings: Settings, redis_up: RedisServer, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    settings = worker_settings.model_copy(
        update={"embedding_refresh_debounce_s": DEBOUNCE_S, "embedding_model_recheck_s": 0.0}
    )

    async def seed() -> None:
        await seed_files(default_seed_files(), settings=settings)
        client = GraphClient(settings)
        try:
            await ensure_embeddings(client, settings)
        finally:
            await client.close()

    asyncio.run(seed())
    redis_up.client().delete(PENDING_KEY)
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


def test_an_ingest_is_followed_by_one_refresh_and_semantic_search_stays_on(
    seeded_api: TestClient, pool_worker: WorkerProcess, redis_up: RedisServer, clean_graph: neo4j.Driver
) -> None:
    api = seeded_api
    assert api.get("/v1/embeddings").json()["stale_nodes"] == 0
    before = _refreshes(pool_worker)

    # A burst of three ingests inside the debounce window: one refresh for all of them.
    for i in range(3):
        assert api.post("/v1/ingest", json=_new_part(i)).status_code == 200
    assert redis_up.client().exists(PENDING_KEY)
    status = api.get("/v1/embeddings").json()
    assert status["stale_nodes"] >= 4  # three new nodes and task:pick, whose degree changed
    assert api.post("/v1/decompose", json=PAPER_EXAMPLE).json()["semantic_available"] is True

    _wait(lambda: api.get("/v1/embeddings").json()["stale_nodes"] == 0, 180, "still stale", pool_worker)
    _wait(lambda: _refreshes(pool_worker) > before, 60, "no refresh logged", pool_worker)
    assert _refreshes(pool_worker) == before + 1
    assert not redis_up.client().exists(PENDING_KEY)
    version = api.get("/v1/embeddings").json()["model"]["version"]
    records, _, _ = clean_graph.execute_query(
        "MATCH (n:ObjectEntity) WHERE n.id STARTS WITH 'object:refresh_probe_' "
        "RETURN n.embedding_version AS v, size(n.embedding) AS d"
    )
    assert len(records) == 3 and all(r["v"] == version and r["d"] > 0 for r in records)

    # The refreshed nodes are in the vector index: a text search finds the new object.
    found = api.post(
        "/v1/query/semantic",
        json={"source": {"text": "quartz spacer ring 1"}, "target_label": "ObjectEntity", "top_k": 5},
    ).json()
    assert "object:refresh_probe_1" in [hit["id"] for hit in found["results"]]
    assert api.post("/v1/decompose", json=PAPER_EXAMPLE).json()["semantic_available"] is True

    # Re-posting the same batch changes nothing, so it queues nothing.
    assert api.post("/v1/ingest", json=_new_part(0)).json()["nodes"]["unchanged"] == 1
    assert not redis_up.client().exists(PENDING_KEY)


def test_an_ingest_succeeds_when_the_refresh_cannot_be_queued(
    worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """Redis unreachable: the write is done and answered; only the refresh waits."""
    settings = worker_settings.model_copy(update={"redis_url": "redis://127.0.0.1:1/0"})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as api:
        response = api.post("/v1/ingest", json={"nodes": _new_part(9)["nodes"]})
    assert response.status_code == 200 and response.json()["nodes"]["created"] == 1


def test_only_a_write_that_changed_the_graph_asks_for_a_refresh() -> None:
    assert not changes_graph(None)
    assert not changes_graph(IngestResult(nodes=WriteCounts(unchanged=3), edges=WriteCounts(unchanged=1)))
    assert changes_graph(IngestResult(edges=WriteCounts(created=1)))
    assert changes_graph(IngestResult(nodes=WriteCounts(updated=1)))
