"""Reads the graph snapshot the quality checks need, then runs them off the event loop."""

from __future__ import annotations

import asyncio

from services.graph.client import GraphClient
from services.quality.checks import QualityReport, run_checks


async def quality_report(client: GraphClient) -> QualityReport:
    settings = client.settings
    nodes = await client.read_named("quality/nodes", limit=settings.quality_max_items)
    edges = await client.read_named("quality/edges", limit=settings.quality_max_items)
    return await asyncio.to_thread(
        run_checks,
        nodes,
        edges,
        client.queries.ontology,
        proposal_threshold=settings.extraction_proposal_threshold,
        merge_threshold=settings.extraction_merge_threshold,
        embedding_property=settings.extraction_embedding_property,
    )
