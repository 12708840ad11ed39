"""Run one named statement inside a write transaction of the async client."""

from __future__ import annotations

from typing import Any

from services.graph.client import GraphClient


async def write_named(client: GraphClient, name: str, /, **params: Any) -> list[dict[str, Any]]:
    """The rows of ``cypher/<name>.cypher`` run in one write transaction (all or nothing)."""
    statement = client.queries.get(name)

    async def work(tx: Any) -> list[dict[str, Any]]:
        result = await tx.run(statement, params)
        return [record.data() async for record in result]

    rows: list[dict[str, Any]] = await client.write(work)
    return rows
