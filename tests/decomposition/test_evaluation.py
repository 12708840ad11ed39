"""The task cases of tests/data/ run end to end and the paper's case is an exact match."""

from __future__ import annotations

import asyncio

from services.cli.decompose import DEFAULT_CASES
from services.core.settings import Settings
from services.decomposition.evaluation import evaluate, load_cases
from services.decomposition.semantic_index import cli_semantic_index
from services.graph.client import GraphClient


def test_cases_cover_every_required_path() -> None:
    cases = load_cases(DEFAULT_CASES)
    assert len(cases) >= 20
    covered = {c for case in cases for c in case.covers}
    required = {"rule", "semantic", "maxprob", "nothing_found", "conflict_fused", "conflict_unfusable", "all_unknown"}
    assert required | {"fallback"} <= covered


def test_evaluation_on_the_seed(seeded: Settings) -> None:
    async def run() -> object:
        client = GraphClient(seeded)
        try:
            return await evaluate(client, load_cases(DEFAULT_CASES), seeded, await cli_semantic_index(client))
        finally:
            await client.close()

    report = asyncio.run(run())
    by_name = {r.name: r for r in report.results}  # type: ignore[attr-defined]
    paper = by_name["paper example (section 4)"]
    assert paper.config_exact and paper.false_negatives == 0
    assert report.status_accuracy == 1.0  # type: ignore[attr-defined]
    # which semantic and max-prob hits occur depends on the trained embeddings (docs/decomposition.md)
    assert {"rule", "semantic"} <= set(report.methods_seen)  # type: ignore[attr-defined]
    assert report.precision >= 0.85 and report.recall >= 0.9  # type: ignore[attr-defined]
