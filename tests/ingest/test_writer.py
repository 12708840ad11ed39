"""The writer under concurrency: parallel ingests of the same new ids converge."""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable

import neo4j

from services.core.settings import Settings
from services.graph.client import GraphClient
from services.ingest.models import IngestBatch, IngestResult
from services.ingest.writer import ingest, ingest_per_item
from tests.conftest import count_graph, wipe


def test_concurrent_ingests_of_the_same_batch_create_each_item_once(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    batch = IngestBatch.model_validate(
        {
            "nodes": [{"id": f"t{i}", "label": "Task", "properties": {"name": f"task {i}"}} for i in range(3000)],
            "edges": [{"source": f"t{i}", "target": f"t{i + 1}", "type": "HAS_SUBTASK"} for i in range(2999)],
        }
    )

    async def run() -> list[IngestResult]:
        client = GraphClient(neo4j_settings)
        try:
            return list(await asyncio.gather(*(ingest(client, batch) for _ in range(4))))
        finally:
            await client.close()

    results = asyncio.run(run())
    assert sum(r.nodes.created for r in results) == 3000
    assert sum(r.edges.created for r in results) == 2999
    for r in results:
        assert r.nodes.created + r.nodes.unchanged == 3000 and r.nodes.updated == 0
    assert count_graph(clean_graph) == (3000, 2999)


def test_per_item_baseline_writes_what_the_batched_path_writes(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """The benchmark's baseline runs the batched path's statements, one transaction per item:
    the same counts and the same graph, also for edges to nodes that already exist."""
    first = IngestBatch.model_validate(
        {"nodes": [{"id": f"t{i}", "label": "Task", "properties": {"name": f"task {i}"}} for i in range(6)]}
    )
    second = IngestBatch.model_validate(
        {
            "nodes": [{"id": f"u{i}", "label": "Task", "properties": {"name": f"task u{i}"}} for i in range(4)],
            "edges": [{"source": f"t{i}", "target": f"u{i}", "type": "HAS_SUBTASK"} for i in range(4)]
            + [{"source": "t4", "target": "t5", "type": "PRECEDES"}],
        }
    )

    async def run(write: Callable[[GraphClient, IngestBatch], Awaitable[IngestResult]]) -> list[IngestResult]:
        client = GraphClient(neo4j_settings)
        try:
            return [await write(client, first), await write(client, second), await write(client, second)]
        finally:
            await client.close()

    batched = asyncio.run(run(lambda c, b: ingest(c, b)))
    graph = _edges(clean_graph)
    wipe(clean_graph, neo4j_settings.neo4j_database)
    per_item = asyncio.run(run(lambda c, b: ingest_per_item(c, b)))
    assert per_item == batched
    assert batched[1].edges.created == 5
    assert _edges(clean_graph) == graph and len(graph) == 5
    # Re-posting through the batched path reports everything unchanged either way.
    assert batched[2].edges.unchanged == 5 and batched[2].nodes.unchanged == 4


def _edges(driver: neo4j.Driver) -> list[tuple[str, str, str]]:
    records, _, _ = driver.execute_query(
        "MATCH (a:IkgNode)-[r]->(b:IkgNode) RETURN a.id AS a, type(r) AS t, b.id AS b ORDER BY a, t, b"
    )
    return [(r["a"], r["t"], r["b"]) for r in records]
