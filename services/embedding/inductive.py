"""Inductive encoding (Eq. 1 with the trained weights, no retraining): nodes added
after training, bare texts and new nodes embedded from their features and current
neighbourhood, and :func:`refresh`, which writes such embeddings back.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from services.core.settings import Settings
from services.embedding import store
from services.embedding.features import numeric_properties
from services.embedding.lifecycle import ModelInfo, current_model, load_trained, trained_model
from services.embedding.store import NodeRow
from services.embedding.train import encode_subgraph
from services.graph.client import GraphClient
from services.offload.pool import run_cpu


@dataclass(frozen=True)
class NewNode:
    """A node (or bare text) not in the graph, for the inductive path."""

    label: str = ""
    properties: Mapping[str, Any] = field(default_factory=dict)
    neighbor_ids: Sequence[str] = ()


@dataclass(frozen=True)
class RefreshResult:
    version: int
    refreshed: int
    stale_before: int


async def _expand(client: GraphClient, seeds: set[str], hops: int) -> set[str]:
    frontier, seen = set(seeds), set(seeds)
    for _ in range(hops):
        if not frontier:
            break
        edges = await store.incident_edges(client, sorted(frontier))
        reached = {s for s, _, _ in edges} | {t for _, _, t in edges}
        frontier = reached - seen
        seen |= reached
    return seen


def encode_with(
    settings: Settings,
    model: ModelInfo,
    labels: list[str],
    texts: list[str],
    numerics: list[Any],
    node_ids: list[str | None],
    edges: list[tuple[int, str | None, int]],
    self_loops: list[tuple[int, float]],
) -> np.ndarray:
    """Eq. 1 over one subgraph with ``model``'s weights, in a pool worker (the weights are
    read there once per digest, so a call carries only the subgraph)."""
    torch.set_num_threads(settings.embedding_torch_threads)
    return encode_subgraph(
        load_trained(settings, model),
        labels=labels,
        texts=texts,
        numerics=numerics,
        node_ids=node_ids,
        edges=edges,
        self_loops=self_loops,
    )


async def embed_around(
    client: GraphClient,
    model: ModelInfo,
    *,
    centers: Sequence[str] = (),
    new_nodes: Sequence[NewNode] = (),
) -> tuple[dict[str, np.ndarray], list[np.ndarray]]:
    """Inductive GCN encoding (Eq. 1) of existing ``centers`` and of ``new_nodes`` from
    their features and current neighbourhood in Neo4j, with the trained weights.

    Exact for a ``layers``-layer GCN: every node within ``layers - 1`` hops has all its
    edges; the outermost ring gets its true degree through a weighted self-loop, so the
    symmetric normalisation D^-1/2 A D^-1/2 matches the full graph."""
    layers = (await trained_model(client, model)).config.layers
    new_neighbors = {n for node in new_nodes for n in node.neighbor_ids}
    inner = await _expand(client, set(centers) | new_neighbors, layers - 1) if layers > 1 else set(centers)
    inner |= set(centers) | new_neighbors
    edges = await store.incident_edges(client, sorted(inner)) if inner else []
    everything = inner | {s for s, _, _ in edges} | {t for _, _, t in edges}
    rows = await store.nodes_by_id(client, sorted(everything))
    ids = sorted(rows)
    position = {node_id: i for i, node_id in enumerate(ids)}
    labels = [rows[i][0].label for i in ids] + [n.label for n in new_nodes]
    texts = [rows[i][0].text for i in ids] + [NodeRow("", n.label, dict(n.properties)).text for n in new_nodes]
    numerics = [rows[i][0].numeric for i in ids] + [numeric_properties(dict(n.properties)) for n in new_nodes]
    node_ids: list[str | None] = [*ids, *([None] * len(new_nodes))]
    typed: list[tuple[int, str | None, int]] = [
        (position[s], r, position[t]) for s, r, t in edges if s in position and t in position
    ]
    seen_degree = np.zeros(len(node_ids), dtype=np.float64)
    for s, _, t in typed:
        seen_degree[s] += 1
        seen_degree[t] += 1
    for k, node in enumerate(new_nodes):
        for neighbor in node.neighbor_ids:
            if neighbor in position:
                # A named neighbour has no relationship type: no relation vector to compose.
                typed.append((len(ids) + k, None, position[neighbor]))
                seen_degree[len(ids) + k] += 1
                seen_degree[position[neighbor]] += 1
    # The outer ring: pad its degree to the true one (+1 per new node it touches).
    extra_degree = {position[n]: 0 for n in new_neighbors if n in position}
    for n in new_neighbors:
        if n in position:
            extra_degree[position[n]] += 1
    loops: list[tuple[int, float]] = []
    for node_id in ids:
        i = position[node_id]
        true_degree = rows[node_id][1] + extra_degree.get(i, 0)
        deficit = true_degree - seen_degree[i]
        if deficit > 0:
            loops.append((i, 1.0 + deficit))
    vectors = await run_cpu(
        encode_with,
        client.settings,
        model,
        labels,
        texts,
        numerics,
        node_ids,
        typed,
        loops,
        timeout_s=client.settings.embedding_inference_timeout_s,
        first_stage="inductive embedding",
    )
    known = {c: vectors[position[c]] for c in centers if c in position}
    return known, [vectors[len(ids) + k] for k in range(len(new_nodes))]


async def embed_new(client: GraphClient, node: NewNode, *, model: ModelInfo | None = None) -> np.ndarray:
    """Inductive embedding of a node that is not in the graph (or a bare text as its
    ``name``): features + whatever neighbours it names, no retraining."""
    model = model or await current_model(client)
    _, vectors = await embed_around(client, model, new_nodes=[node])
    return vectors[0]


async def embed_text(client: GraphClient, text: str, *, label: str = "", model: ModelInfo | None = None) -> np.ndarray:
    """A bare text (e.g. a new object name the robots encounter) as an embedding."""
    return await embed_new(client, NewNode(label=label, properties={"name": text}), model=model)


def text_blocks_with(settings: Settings, model: ModelInfo, texts: list[str]) -> np.ndarray:
    """The text blocks of ``texts`` in ``model``'s feature space, in a pool worker."""
    return load_trained(settings, model).features.encode_texts(texts)


async def text_block(client: GraphClient, text: str, *, model: ModelInfo) -> np.ndarray:
    """The text block of a bare text, as the model's features encode a node's name: what a
    bare-text search ranks on with ``IKG_SEMANTIC_TEXT_FEATURES=text``. Hashed n-grams are
    encoded here (microseconds); MiniLM runs in a pool worker, off the event loop."""
    trained = await trained_model(client, model)
    texts = [NodeRow("", "", {"name": text}).text]
    if trained.features.text_encoder == "hashed":
        return np.asarray(trained.features.encode_texts(texts)[0])
    return np.asarray((await _text_blocks_in_pool(client, model, texts))[0])


async def _text_blocks(client: GraphClient, model: ModelInfo, ids: Sequence[str]) -> np.ndarray | None:
    """The current text blocks of nodes ``ids`` (None when the model stores none)."""
    if not model.text_dim:
        return None
    rows = await store.nodes_by_id(client, list(ids))
    texts = [rows[i][0].text if i in rows else "" for i in ids]
    blocks = await _text_blocks_in_pool(client, model, texts)
    return blocks.astype(np.float32, copy=False).reshape(len(ids), -1)


async def _text_blocks_in_pool(client: GraphClient, model: ModelInfo, texts: list[str]) -> np.ndarray:
    """The text blocks of ``texts``, one row each, encoded in a pool worker (MiniLM is torch)."""
    blocks = await run_cpu(
        text_blocks_with,
        client.settings,
        model,
        texts,
        timeout_s=client.settings.embedding_inference_timeout_s,
        first_stage="text features",
    )
    return np.asarray(blocks)


async def node_vectors(
    client: GraphClient, ids: Sequence[str], *, model: ModelInfo
) -> tuple[dict[str, np.ndarray], set[str]]:
    """Stored embeddings of existing nodes; nodes without a current one (added since the
    model was trained) are embedded inductively. Returns the vectors and the ids that
    were computed rather than read. Ids that are not in the graph are absent."""
    rows = await store.node_embeddings(client, ids, version=model.version)
    vectors = {i: np.asarray(r["embedding"], dtype=np.float32) for i, r in rows.items() if r["embedding"] is not None}
    missing = [i for i in rows if i not in vectors]
    if missing:
        computed, _ = await embed_around(client, model, centers=missing)
        vectors.update(computed)
    return vectors, set(missing)


async def refresh(
    client: GraphClient, settings: Settings, *, node_ids: Sequence[str] = (), model: ModelInfo | None = None
) -> RefreshResult:
    """After an ingest: (re)embed the stale nodes (``embedding/stale_nodes``: no current
    embedding, properties changed by an ingest, or a degree other than the stored one),
    the given ``node_ids`` and their neighbours, whose GCN neighbourhood changed, with
    the current weights (no retraining), and write them back."""
    model = model or await current_model(client)
    torch.set_num_threads(settings.embedding_torch_threads)
    await trained_model(client, model)  # a missing or altered model fails here, before any work
    stale = await store.stale_ids(client, version=model.version, page_size=settings.embedding_page_size)
    seeds = set(stale) | set(node_ids)
    if not seeds:
        return RefreshResult(version=model.version, refreshed=0, stale_before=0)
    affected = sorted(await _expand(client, seeds, 1))
    refreshed = 0
    chunk = max(1, settings.embedding_page_size // 4)
    for start in range(0, len(affected), chunk):
        centers = affected[start : start + chunk]
        vectors, _ = await embed_around(client, model, centers=centers)
        ids = sorted(vectors)
        matrix = np.asarray([vectors[i] for i in ids], dtype=np.float32).reshape(len(ids), -1)
        refreshed += await store.write_embeddings(
            client,
            ids=ids,
            vectors=matrix,
            version=model.version,
            page_size=settings.embedding_page_size,
            text_blocks=await _text_blocks(client, model, ids),
        )
    labels = {row[0].label for row in (await store.nodes_by_id(client, sorted(seeds))).values() if row[0].label}
    if labels:
        await store.ensure_vector_indexes(client, labels=sorted(labels), dim=model.dim, text_dim=model.text_dim)
    return RefreshResult(version=model.version, refreshed=refreshed, stale_before=len(stale))
