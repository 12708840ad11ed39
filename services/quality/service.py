"""Reads the graph snapshot the quality checks need, then runs them off the event loop.

Bounded before any work: the graph's size is read from the count store first, and a graph
larger than ``IKG_QUALITY_MAX_ITEMS`` is refused; ``IKG_QUALITY_CONCURRENCY`` checks run at
once (another is refused with 429); the checks run in a pool worker within
``IKG_QUALITY_TIMEOUT_S``.
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Sequence
from contextlib import asynccontextmanager
from typing import Any

from services.core.settings import Settings
from services.graph.client import GraphClient
from services.graph.queries import named
from services.offload.pool import PoolBusy, run_cpu
from services.ontology import get_ontology
from services.quality.checks import Check, QualityReport, narrowed, run_checks

COUNT = named("quality/count")
NODES = named("quality/nodes")
EDGES = named("quality/edges")


class QualityTooLarge(ValueError):
    def __init__(self, nodes: int, edges: int, limit: int) -> None:
        super().__init__(
            f"the graph holds {nodes} nodes and {edges} relationships; one quality check reads at most "
            f"{limit} of each (IKG_QUALITY_MAX_ITEMS)"
        )


class QualityGate:
    """At most ``slots`` quality checks at once in this process; one more is refused at once."""

    def __init__(self, slots: int, retry_after_s: int) -> None:
        self.free = slots
        self.retry_after_s = retry_after_s

    @asynccontextmanager
    async def enter(self) -> AsyncIterator[None]:
        if self.free <= 0:
            raise PoolBusy(self.retry_after_s)
        self.free -= 1
        try:
            yield
        finally:
            self.free += 1


def checked_report(
    nodes: list[dict[str, Any]],
    edges: list[dict[str, Any]],
    settings: Settings,
    checks: Sequence[Check] | None,
    limit: int,
) -> bytes:
    """The checks and the answer's JSON, in a pool worker. ``checks`` narrows the issues,
    ``summary`` and ``text``; ``limit`` caps the issues listed (``summary`` counts them all)."""
    report = run_checks(
        nodes,
        edges,
        get_ontology(),
        proposal_threshold=settings.extraction_proposal_threshold,
        merge_threshold=settings.extraction_merge_threshold,
        embedding_property=settings.extraction_embedding_property,
    )
    if checks:
        report = narrowed(report, checks)
    return report.model_copy(update={"issues": report.issues[:limit]}).model_dump_json().encode()


async def read_snapshot(client: GraphClient) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Every IKG node and relationship, after checking that there are not too many."""
    limit = client.settings.quality_max_items
    size = (await client.read_named(COUNT))[0]
    if size["nodes"] > limit or size["edges"] > limit:
        raise QualityTooLarge(size["nodes"], size["edges"], limit)
    nodes = await client.read_named(NODES, limit=limit)
    edges = await client.read_named(EDGES, limit=limit)
    return nodes, edges


async def quality_json(client: GraphClient, *, checks: Sequence[Check] | None = None, limit: int = 1_000) -> bytes:
    """The JSON of a :class:`QualityReport`, computed in the process's pool (the API)."""
    nodes, edges = await read_snapshot(client)
    return await run_cpu(
        checked_report,
        nodes,
        edges,
        client.settings,
        checks,
        limit,
        timeout_s=client.settings.quality_timeout_s,
        first_stage="checks",
    )


async def quality_report(client: GraphClient) -> QualityReport:
    """The whole report (every issue), for the CLI."""
    body = await quality_json(client, limit=10**9)
    return QualityReport.model_validate_json(body)
