"""Writes a validated batch in ONE transaction with batched ``UNWIND … MERGE``.

The reference checks run inside the same transaction, so what they saw is what gets
written, and any violation rolls everything back: a request is all or nothing.
Re-posting a batch is a no-op that reports every item as unchanged.
"""

from __future__ import annotations

from collections.abc import Collection, Iterator
from typing import Any, TypeVar

from neo4j import AsyncManagedTransaction
from neo4j.exceptions import ConstraintError

from services.graph.client import GraphClient
from services.graph.queries import named
from services.ingest.models import IngestBatch, IngestResult, WriteCounts
from services.ingest.validation import PreparedBatch, validate_batch, validate_references
from services.ontology import Ontology
from services.ontology.violations import BATCH_REJECTED, Violation, ViolationError

T = TypeVar("T")
_STATEMENTS = [
    named(n)
    for n in (
        "ingest/existing_nodes",
        "ingest/create_nodes",
        "ingest/merge_nodes",
        "ingest/create_edges",
        "ingest/merge_edges",
    )
]
# A concurrent request may create an id between our existence check and our CREATE.
_CONCURRENT_CREATE_ATTEMPTS = 3


class BatchTooLarge(ValueError):
    def __init__(self, size: int, limit: int) -> None:
        super().__init__(f"batch has {size} nodes+edges; the limit is {limit}")
        self.size = size
        self.limit = limit


def _chunks(rows: list[T], size: int) -> Iterator[list[T]]:
    for start in range(0, len(rows), size):
        yield rows[start : start + size]


async def ingest(
    client: GraphClient,
    batch: IngestBatch,
    *,
    ontology: Ontology | None = None,
    max_items: int | None = None,
    batch_size: int | None = None,
) -> IngestResult:
    """Validate ``batch`` and write it atomically; raise :class:`ViolationError` listing every violation."""
    ontology = ontology or client.queries.ontology
    limit = max_items if max_items is not None else client.settings.ingest_max_items
    if batch.size > limit:
        raise BatchTooLarge(batch.size, limit)
    prepared, violations = validate_batch(batch, ontology)
    size = batch_size or client.settings.ingest_batch_size
    referenced = sorted({n.id for n in batch.nodes} | prepared.external_ids)

    async def work(tx: AsyncManagedTransaction) -> IngestResult:
        # The graph-side checks run even when the batch already has violations, so the
        # client gets every problem at once; raising here rolls the transaction back.
        existing = await _existing_labels(tx, client, referenced)
        problems = violations + validate_references(batch, ontology, prepared, existing)
        if problems:
            raise rejected(problems)
        return await write_prepared(tx, client, prepared, size, existing.keys())

    for attempt in range(1, _CONCURRENT_CREATE_ATTEMPTS + 1):
        try:
            return await client.write(work)
        except ConstraintError:
            if attempt == _CONCURRENT_CREATE_ATTEMPTS:
                raise
    raise AssertionError("unreachable")


def rejected(violations: list[Violation]) -> ViolationError:
    """The 422 of an ingest: violations in batch order (nodes, then edges, each by index)."""

    def position(violation: Violation) -> tuple[int, int]:
        loc = violation.loc
        if len(loc) < 2 or loc[0] not in ("nodes", "edges") or not isinstance(loc[1], int):
            return (2, 0)
        return (0 if loc[0] == "nodes" else 1, loc[1])

    ordered = sorted(violations, key=position)
    return ViolationError(ordered, title=BATCH_REJECTED, detail=f"{len(ordered)} violation(s); nothing was written")


async def _existing_labels(tx: AsyncManagedTransaction, client: GraphClient, ids: list[str]) -> dict[str, str]:
    labels: dict[str, str] = {}
    statement = client.queries.get("ingest/existing_nodes")
    for chunk in _chunks(ids, 20_000):
        result = await tx.run(statement, ids=chunk)
        async for record in result:
            found = record["labels"]
            labels[record["id"]] = found[0] if found else ""
    return labels


async def write_prepared(
    tx: AsyncManagedTransaction,
    client: GraphClient,
    prepared: PreparedBatch,
    batch_size: int,
    existing: Collection[str],
) -> IngestResult:
    """Nodes first (edges MATCH their endpoints), each label/type in ``batch_size`` chunks.

    Rows for ids this transaction found absent are CREATEd, as are edges touching such a
    node; only the rest go through MERGE and the unchanged check. A concurrent writer that
    creates one of these ids first makes CREATE fail on the unique constraint, and the
    caller retries the whole transaction, which then sees the node as existing."""
    result = IngestResult()
    new_ids: set[str] = set()
    for label, rows in sorted(prepared.node_rows.items()):
        fresh = [row for row in rows if row["id"] not in existing]
        new_ids.update(row["id"] for row in fresh)
        await _run_chunks(
            tx, client.queries.render("ingest/create_nodes", label=label), fresh, batch_size, result.nodes
        )
        known = [row for row in rows if row["id"] in existing]
        await _run_chunks(tx, client.queries.render("ingest/merge_nodes", label=label), known, batch_size, result.nodes)
    for rel_type, rows in sorted(prepared.edge_rows.items()):
        fresh = [row for row in rows if row["source"] in new_ids or row["target"] in new_ids]
        await _run_chunks(
            tx, client.queries.render("ingest/create_edges", rel_type=rel_type), fresh, batch_size, result.edges
        )
        known = [row for row in rows if row["source"] not in new_ids and row["target"] not in new_ids]
        await _run_chunks(
            tx, client.queries.render("ingest/merge_edges", rel_type=rel_type), known, batch_size, result.edges
        )
    return result


async def _run_chunks(
    tx: AsyncManagedTransaction, statement: str, rows: list[dict[str, Any]], batch_size: int, counts: WriteCounts
) -> None:
    for chunk in _chunks(rows, batch_size):
        record = await (await tx.run(statement, rows=chunk)).single(strict=True)
        counts.add(record.data())
