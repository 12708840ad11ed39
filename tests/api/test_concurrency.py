"""Two real, concurrent HTTP ingests of the same 20k Tasks in opposite orders: both
succeed, every id exists once, and together they created each item exactly once."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any

import httpx
import neo4j

from tests.api.conftest import LiveServer
from tests.conftest import WRITE_KEY, count_graph

N = 20_000


def _batch(order: range) -> dict[str, Any]:
    ids = [f"task:{i:05d}" for i in order]
    return {
        "nodes": [{"id": i, "label": "Task", "properties": {"name": i}} for i in ids],
        "edges": [{"source": a, "target": b, "type": "HAS_SUBTASK"} for a, b in zip(ids, ids[1:], strict=False)],
    }


def test_parallel_ingests_in_opposite_orders_create_each_id_once(
    live_server: LiveServer, clean_graph: neo4j.Driver
) -> None:
    ascending, descending = _batch(range(N)), _batch(range(N - 1, -1, -1))

    def post(body: dict[str, Any]) -> httpx.Response:
        return httpx.post(f"{live_server.url}/v1/ingest", json=body, headers={"X-API-Key": WRITE_KEY}, timeout=120)

    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(post, [ascending, descending]))
    assert [r.status_code for r in results] == [200, 200], [r.text[:1000] for r in results]
    bodies = [r.json() for r in results]
    assert sum(b["nodes"]["created"] for b in bodies) == N
    for b in bodies:
        assert b["nodes"]["created"] + b["nodes"]["unchanged"] == N and b["nodes"]["updated"] == 0
    records, _, _ = clean_graph.execute_query(
        "MATCH (n:IkgNode) WITH n.id AS id, count(*) AS copies WHERE copies > 1 RETURN count(id) AS duplicated"
    )
    assert records[0]["duplicated"] == 0
    nodes, edges = count_graph(clean_graph)
    assert nodes == N
    # The two chains run in opposite directions: each edge exists once per direction.
    assert edges == 2 * (N - 1)
