"""Neo4j side of the embeddings: stream the graph out, write embeddings and models back.

Every statement is a named file under ``cypher/embedding/``; labels come only from the
ontology (through :meth:`QueryLibrary.render`).
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from neo4j import AsyncManagedTransaction

from services.embedding.errors import NoEmbeddingModel
from services.embedding.features import node_text, numeric_properties
from services.embedding.train import GraphData
from services.graph.client import GraphClient
from services.graph.shared_read import SHARED_READS

MODEL_LABEL = "EmbeddingModel"
INDEX_QUERY = "embedding/index_vector"
TEXT_INDEX_QUERY = "embedding/index_text_vector"


def vector_index_name(label: str, *, text: bool = False) -> str:
    """The name ``QueryLibrary.render`` gives the label's index of ``embedding`` (or, with
    ``text``, of ``text_embedding``)."""
    suffix = "_text_vector" if text else "_vector"
    return "ikg_" + re.sub(r"(?<!^)(?=[A-Z])", "_", label).lower() + suffix


@dataclass(frozen=True)
class NodeRow:
    id: str
    label: str
    properties: dict[str, Any]

    @property
    def text(self) -> str:
        return node_text(self.properties)

    @property
    def numeric(self) -> dict[str, float]:
        return numeric_properties(self.properties)


def _clean(properties: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in properties.items() if v is not None}


def graph_from_rows(nodes: Sequence[NodeRow], edges: Sequence[tuple[str, str, str]]) -> GraphData:
    """Index nodes and typed edges ``(source, type, target)`` into a :class:`GraphData`
    (edges to unknown nodes are dropped). The same for Neo4j pulls and batch files."""
    index = {node.id: i for i, node in enumerate(nodes)}
    relations = sorted({rel for _, rel, _ in edges})
    rel_index = {rel: i for i, rel in enumerate(relations)}
    triples = np.array(
        [(index[s], rel_index[r], index[t]) for s, r, t in edges if s in index and t in index],
        dtype=np.int64,
    ).reshape(-1, 3)
    return GraphData(
        node_ids=[n.id for n in nodes],
        labels=[n.label for n in nodes],
        texts=[n.text for n in nodes],
        numerics=[n.numeric for n in nodes],
        relations=relations,
        triples=triples,
    )


async def pull_graph(client: GraphClient, *, page_size: int) -> tuple[GraphData, str]:
    """The whole IKG (minus the embedding models), streamed page by page, and the
    sha256 of what was read (the graph snapshot hash recorded with the model)."""
    digest = hashlib.sha256()
    nodes: list[NodeRow] = []
    raw_edges: list[tuple[str, str, str]] = []
    after: str | None = None
    while True:
        rows = await client.read_named("embedding/pull_nodes", after=after, limit=page_size)
        if not rows:
            break
        page = [NodeRow(r["id"], r["label"] or "", _clean(r["properties"])) for r in rows]
        for node in page:
            line = json.dumps([node.id, node.label, node.properties], sort_keys=True, default=str)
            digest.update(b"N" + line.encode() + b"\n")
        edges = await client.read_named("embedding/pull_edges", ids=[n.id for n in page])
        page_edges = sorted((e["source"], e["type"], e["target"]) for e in edges)
        for edge in page_edges:
            digest.update(b"E" + "\t".join(edge).encode() + b"\n")
        nodes.extend(page)
        raw_edges.extend(page_edges)
        after = page[-1].id
        if len(rows) < page_size:
            break
    return graph_from_rows(nodes, raw_edges), digest.hexdigest()


def _text_row(block: np.ndarray | None) -> list[float] | None:
    """A text block as stored: None when there is none or it is all zeros (no text), which
    a cosine index could not rank anyway."""
    if block is None or not np.any(block):
        return None
    return [float(v) for v in block]


async def write_embeddings(
    client: GraphClient,
    *,
    ids: Sequence[str],
    vectors: np.ndarray,
    version: int,
    page_size: int,
    text_blocks: np.ndarray | None = None,
) -> int:
    """Write embeddings back as ``n.embedding`` (+ ``n.embedding_version``) and the text
    blocks, row for row, as ``n.text_embedding``, one transaction per page so a large
    graph never builds one huge transaction."""
    query = client.queries.get("embedding/write_embeddings")
    written = 0
    for start in range(0, len(ids), page_size):
        rows = [
            {
                "id": node_id,
                "embedding": [float(v) for v in vectors[start + i]],
                "text_embedding": _text_row(None if text_blocks is None else text_blocks[start + i]),
            }
            for i, node_id in enumerate(ids[start : start + page_size])
        ]

        async def work(tx: AsyncManagedTransaction, rows: list[dict[str, Any]] = rows) -> int:
            record = await (await tx.run(query, rows=rows, version=version)).single()
            return int(record["written"]) if record else 0

        written += await client.write(work)
    return written


async def ensure_vector_indexes(
    client: GraphClient, *, labels: Sequence[str], dim: int, text_dim: int = 0
) -> list[str]:
    """A cosine vector index of dimension ``dim`` on each label's ``embedding`` and, when
    the model has text features (``text_dim`` > 0), one of ``text_dim`` on its
    ``text_embedding``; an index of another dimension (an older model) is dropped first."""
    existing = {row["name"]: row for row in await client.read_named("embedding/vector_indexes")}
    wanted = [(INDEX_QUERY, False, dim)] + ([(TEXT_INDEX_QUERY, True, text_dim)] if text_dim > 0 else [])
    names = []
    for label in sorted(set(labels)):
        for query, text, width in wanted:
            name = vector_index_name(label, text=text)
            row = existing.get(name)
            if row is not None and int(row["dim"] or 0) != width:
                await _run_text(client, client.queries.get("embedding/drop_index"), name=name)
            await _run_text(client, client.queries.render(query, label=label), dim=width)
            names.append(name)
    await client.run_auto_commit("ddl/await_indexes")
    return names


async def _run_text(client: GraphClient, statement: str, **params: Any) -> None:
    async def work(tx: AsyncManagedTransaction) -> None:
        await (await tx.run(statement, params)).consume()

    await client.write(work)


async def next_version(client: GraphClient) -> int:
    rows = await client.read_named("embedding/max_version")
    current = rows[0]["version"] if rows else None
    return int(current or 0) + 1


async def create_model_node(client: GraphClient, *, model_id: str, props: dict[str, Any]) -> None:
    query = client.queries.get("embedding/create_model")

    async def work(tx: AsyncManagedTransaction) -> None:
        await (await tx.run(query, id=model_id, props=props)).consume()

    await client.write(work)


async def mark_ready(client: GraphClient, *, model_id: str) -> None:
    query = client.queries.get("embedding/mark_ready")

    async def work(tx: AsyncManagedTransaction) -> None:
        await (await tx.run(query, id=model_id)).consume()

    await client.write(work)


async def latest_model_props(client: GraphClient) -> dict[str, Any]:
    rows = await client.read_named("embedding/latest_model")
    if not rows:
        raise NoEmbeddingModel("no embedding model has been trained yet; run `ikg embed train`")
    props: dict[str, Any] = rows[0]["model"]
    return props


async def stale_count(client: GraphClient, *, version: int) -> int:
    """Nodes whose embedding is not current. The statement scans every node and its edges:
    concurrent callers share one run of it (:mod:`services.graph.shared_read`), and the read
    timeout bounds it (504 past it)."""

    async def scan() -> int:
        rows = await client.read_named("embedding/stale_count", version=version)
        return int(rows[0]["stale"]) if rows else 0

    return await SHARED_READS.run((client, "embedding/stale_count", version), scan)


async def stale_ids(client: GraphClient, *, version: int, page_size: int) -> list[str]:
    ids: list[str] = []
    after: str | None = None
    while True:
        rows = await client.read_named("embedding/stale_nodes", version=version, after=after, limit=page_size)
        ids.extend(r["id"] for r in rows)
        if len(rows) < page_size:
            return ids
        after = rows[-1]["id"]


async def incident_edges(client: GraphClient, ids: Sequence[str]) -> list[tuple[str, str, str]]:
    rows = await client.read_named("embedding/incident_edges", ids=list(ids))
    return sorted({(r["source"], r["type"], r["target"]) for r in rows})


async def nodes_by_id(client: GraphClient, ids: Sequence[str]) -> dict[str, tuple[NodeRow, int]]:
    """Node rows with their full degree in the IKG."""
    rows = await client.read_named("embedding/nodes_by_id", ids=list(ids))
    return {r["id"]: (NodeRow(r["id"], r["label"] or "", _clean(r["properties"])), int(r["degree"])) for r in rows}


async def node_embeddings(client: GraphClient, ids: Sequence[str], *, version: int) -> dict[str, dict[str, Any]]:
    rows = await client.read_named("embedding/node_embeddings", ids=list(ids), version=version)
    return {r["id"]: r for r in rows}


async def query_index(
    client: GraphClient, *, label: str, vector: Sequence[float], k: int, version: int, text: bool = False
) -> list[dict[str, Any]]:
    """Candidates from the label's index of ``embedding`` (or, with ``text``, of
    ``text_embedding``), rows with ``id``, ``name`` and the vector as ``embedding``."""
    if label == MODEL_LABEL:
        # The model's own node is never embedded, so it has no index: nothing to find.
        return []
    return await client.read_named(
        "embedding/query_text_vector" if text else "embedding/query_vector",
        index=vector_index_name(label, text=text),
        k=k,
        vector=list(vector),
        version=version,
    )


async def label_embeddings(
    client: GraphClient, *, label: str, version: int, text: bool = False
) -> list[dict[str, Any]]:
    """Every current ``embedding`` (or, with ``text``, ``text_embedding``) of one label."""
    name = "embedding/label_text_embeddings" if text else "embedding/label_embeddings"
    return await client.read_cypher(client.queries.render(name, label=label), version=version)
