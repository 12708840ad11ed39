"""Finding (code review): ``GET /v1/embeddings`` counts the stale embeddings by scanning
every node and its edges, once per request, with no throttle.

Now concurrent requests share one scan (``services/graph/shared_read.py``): a burst costs
the database one run of the statement, every caller gets its count, and the next request
after the run starts a fresh one. The scan stays bounded by the read timeout (504 past it).
"""

from __future__ import annotations

import asyncio
from collections import Counter
from typing import Any

import neo4j

from services.core.settings import Settings
from services.embedding import store
from services.graph.client import GraphClient
from services.graph.shared_read import SHARED_READS

BURST = 8


class CountingClient(GraphClient):
    """The real client, counting the named statements it sends to Neo4j."""

    def __init__(self, settings: Settings) -> None:
        super().__init__(settings)
        self.sent: Counter[str] = Counter()

    async def read_named(self, name: str, /, **params: Any) -> list[dict[str, Any]]:
        self.sent[name] += 1
        return await super().read_named(name, **params)


def test_a_burst_of_stale_counts_runs_one_scan_and_each_caller_gets_the_count(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    clean_graph.execute_query(
        "UNWIND range(1, 5000) AS i CREATE (:IkgNode:Resource {id: 'resource:s' + i, name: 'arm ' + i})"
    )

    async def main() -> tuple[list[int], int, int]:
        client = CountingClient(neo4j_settings)
        try:
            burst = await asyncio.gather(*(store.stale_count(client, version=1) for _ in range(BURST)))
            after_burst = client.sent["embedding/stale_count"]
            assert SHARED_READS.in_flight() == 0  # nothing kept once the run ended
            await store.stale_count(client, version=1)
            return list(burst), after_burst, client.sent["embedding/stale_count"]
        finally:
            await client.close()

    counts, after_burst, after_next = asyncio.run(main())
    assert counts == [5000] * BURST
    assert after_burst == 1, f"{after_burst} scans for a burst of {BURST}"
    assert after_next == 2  # a later request scans again: no answer outlives its run
