"""Writes a validated batch in ONE transaction with batched ``UNWIND … MERGE``.

The reference checks run inside the same transaction, so what they saw is what gets
written, and any violation rolls everything back: a request is all or nothing.
Re-posting a batch is a no-op that reports every item as unchanged.
"""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable, Iterator
from dataclasses import dataclass, field
from typing import Any, TypeVar

from neo4j import AsyncManagedTransaction
from neo4j.exceptions import ConstraintError

from services.graph.client import GraphClient
from services.graph.queries import named
from services.ingest.models import IngestBatch, IngestResult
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
# A concurrent request may create an id between our existence check and our CREATE, or
# delete an endpoint between our look-up and our edge.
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
    size = batch_size or client.settings.ingest_batch_size
    # Validation is CPU work in Python and the statements are work in Neo4j: overlap them.
    # A worker thread checks the nodes while Neo4j looks up the referenced ids (which needs
    # only the ids), then the edges while Neo4j writes the nodes.
    loop = asyncio.get_running_loop()
    nodes_checked: asyncio.Future[tuple[PreparedBatch, bool]] = loop.create_future()

    def settle(result: tuple[PreparedBatch, bool]) -> None:
        if not nodes_checked.done():  # the request may have been cancelled meanwhile
            nodes_checked.set_result(result)

    def on_nodes(prepared: PreparedBatch, had_violations: bool) -> None:
        loop.call_soon_threadsafe(settle, (prepared, had_violations))

    validation = asyncio.ensure_future(asyncio.to_thread(validate_batch, batch, ontology, on_nodes))
    referenced = sorted(referenced_ids(batch))

    async def work(tx: AsyncManagedTransaction) -> IngestResult:
        # The graph-side checks run even when the batch already has violations, so the
        # client gets every problem at once; raising here rolls the transaction back,
        # nodes written meanwhile included.
        existing = await _existing(tx, client, referenced)
        run = in_transaction(tx)
        written = None
        # The node pass ends first; if validation fails before it, `await validation` raises.
        await asyncio.wait((nodes_checked, validation), return_when=asyncio.FIRST_COMPLETED)
        if nodes_checked.done():
            nodes, node_violations = nodes_checked.result()
            if not node_violations:
                written = await write_nodes(run, client, nodes, size, existing)
        prepared, violations = await validation
        problems = violations + validate_references(batch, ontology, prepared, existing.labels)
        if problems:
            raise rejected(problems)
        if written is None:
            written = await write_nodes(run, client, prepared, size, existing)
        return await write_edges(run, client, prepared, size, written)

    for attempt in range(1, _CONCURRENT_CREATE_ATTEMPTS + 1):
        try:
            return await client.write(work)
        except (ConstraintError, EndpointVanished):
            if attempt == _CONCURRENT_CREATE_ATTEMPTS:
                raise
    raise AssertionError("unreachable")


def referenced_ids(batch: IngestBatch) -> set[str]:
    """Every id the batch names: its nodes and both ends of its edges."""
    ids = {n.id for n in batch.nodes}
    for edge in batch.edges:
        ids.add(edge.source)
        ids.add(edge.target)
    return ids


def rejected(violations: list[Violation]) -> ViolationError:
    """The 422 of an ingest: violations in batch order (nodes, then edges, each by index)."""

    def position(violation: Violation) -> tuple[int, int]:
        loc = violation.loc
        if len(loc) < 2 or loc[0] not in ("nodes", "edges") or not isinstance(loc[1], int):
            return (2, 0)
        return (0 if loc[0] == "nodes" else 1, loc[1])

    ordered = sorted(violations, key=position)
    return ViolationError(ordered, title=BATCH_REJECTED, detail=f"{len(ordered)} violation(s); nothing was written")


@dataclass
class Existing:
    """What the transaction found for the ids a batch references."""

    labels: dict[str, str] = field(default_factory=dict)
    """Ontology label of each id that exists (``""`` if it has none)."""
    refs: dict[str, Any] = field(default_factory=dict)
    """Neo4j's internal id of each such node, valid for the rest of this transaction."""


async def _existing(tx: AsyncManagedTransaction, client: GraphClient, ids: list[str]) -> Existing:
    found = Existing()
    statement = client.queries.get("ingest/existing_nodes")
    for chunk in _chunks(ids, 20_000):
        result = await tx.run(statement, ids=chunk)
        async for record in result:
            labels = record["labels"]
            found.labels[record["id"]] = labels[0] if labels else ""
            found.refs[record["id"]] = record["ref"]
    return found


class EndpointVanished(RuntimeError):
    """An edge endpoint seen by this transaction was deleted by another one before the edge
    was written; the whole transaction is retried (and then reports a dangling reference)."""


RunStatement = Callable[[str, list[dict[str, Any]]], Awaitable[dict[str, Any]]]
"""Runs one statement with ``$rows`` bound to a chunk and returns its single summary row."""


def in_transaction(tx: AsyncManagedTransaction) -> RunStatement:
    """Every statement in the one transaction ``tx`` (the service's path)."""

    async def run(statement: str, rows: list[dict[str, Any]]) -> dict[str, Any]:
        record = await (await tx.run(statement, rows=rows)).single(strict=True)
        # Raw values: the summary holds only counts and [id, internal id] pairs, so the
        # recursive transform of record.data() would only copy up to 20k lists per chunk.
        return dict(zip(record.keys(), record.values(), strict=True))

    return run


async def write_prepared(
    run: RunStatement,
    client: GraphClient,
    prepared: PreparedBatch,
    batch_size: int,
    existing: Existing,
) -> IngestResult:
    """Nodes first, then edges, each label/type in ``batch_size`` chunks.

    Rows for ids this transaction found absent are CREATEd, as are edges touching such a
    node; only the rest go through MERGE and the unchanged check. A concurrent writer that
    creates one of these ids first makes CREATE fail on the unique constraint, and the
    caller retries the whole transaction, which then sees the node as existing.

    Endpoints are resolved once: the node statements and the existence look-up return
    each node's internal id, and the edge statements MATCH on it (a direct record
    access) instead of seeking the unique ``id`` index twice per edge, which took most of
    the edge statements' time (profile in docs/performance.md).

    ``run`` decides the transaction boundaries: the service passes :func:`in_transaction`
    (everything in one); ``ingest_per_item`` passes one transaction per chunk with
    ``batch_size=1``, so the per-item baseline runs exactly these statements."""
    written = await write_nodes(run, client, prepared, batch_size, existing)
    return await write_edges(run, client, prepared, batch_size, written)


@dataclass
class NodesWritten:
    """What the node statements leave for the edge statements of the same transaction."""

    result: IngestResult
    refs: dict[str, Any]
    """Internal id of every node the batch references (written now or found existing)."""
    new_ids: set[str]
    """Ids created by this transaction: their edges cannot exist yet, so they are CREATEd."""


async def write_nodes(
    run: RunStatement, client: GraphClient, prepared: PreparedBatch, batch_size: int, existing: Existing
) -> NodesWritten:
    """The node half of :func:`write_prepared`."""
    written = NodesWritten(IngestResult(), dict(existing.refs), set())
    for label, rows in sorted(prepared.node_rows.items()):
        fresh = [row for row in rows if row["id"] not in existing.labels]
        written.new_ids.update(row["id"] for row in fresh)
        known = [row for row in rows if row["id"] in existing.labels]
        for name, part in (("ingest/create_nodes", fresh), ("ingest/merge_nodes", known)):
            statement = client.queries.render(name, label=label)
            for chunk in _chunks(part, batch_size):
                summary = await run(statement, chunk)
                written.refs.update(summary.pop("refs"))
                written.result.nodes.add(summary)
    return written


async def write_edges(
    run: RunStatement, client: GraphClient, prepared: PreparedBatch, batch_size: int, written: NodesWritten
) -> IngestResult:
    """The edge half of :func:`write_prepared`; returns the counts of both halves."""
    refs, new_ids, result = written.refs, written.new_ids, written.result
    for rel_type, rows in sorted(prepared.edge_rows.items()):
        resolved = [{"s": refs[row["source"]], "t": refs[row["target"]], "props": row["props"]} for row in rows]
        touches_new = [row["source"] in new_ids or row["target"] in new_ids for row in rows]
        fresh = [r for r, new in zip(resolved, touches_new, strict=True) if new]
        known = [r for r, new in zip(resolved, touches_new, strict=True) if not new]
        for name, part in (("ingest/create_edges", fresh), ("ingest/merge_edges", known)):
            statement = client.queries.render(name, rel_type=rel_type)
            for chunk in _chunks(part, batch_size):
                summary = await run(statement, chunk)
                if sum(summary.values()) != len(chunk):
                    raise EndpointVanished(f"{len(chunk) - sum(summary.values())} {rel_type} endpoint(s) vanished")
                result.edges.add(summary)
    return result


async def ingest_per_item(client: GraphClient, batch: IngestBatch, *, ontology: Ontology | None = None) -> IngestResult:
    """The same work as :func:`ingest`, but one write transaction per item: the baseline of
    ``bench_ingest_throughput``. Validation and the reference check are those of
    :func:`ingest`; every node and edge then runs the very statement the batched path picks
    for it (``CREATE`` for absent rows), as a one-row ``UNWIND`` in its own transaction.
    Not atomic, so not for the API."""
    ontology = ontology or client.queries.ontology
    prepared, violations = validate_batch(batch, ontology)
    referenced = sorted({n.id for n in batch.nodes} | prepared.external_ids)
    existing = await client.write(lambda tx: _existing(tx, client, referenced))
    problems = violations + validate_references(batch, ontology, prepared, existing.labels)
    if problems:
        raise rejected(problems)

    async def own_transaction(statement: str, rows: list[dict[str, Any]]) -> dict[str, Any]:
        return await client.write(lambda tx: in_transaction(tx)(statement, rows))

    return await write_prepared(own_transaction, client, prepared, 1, existing)
