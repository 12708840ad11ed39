"""Embedding service functions: train from Neo4j, search, compare, embed, refresh.

Keyword-only, typed verbs over a :class:`GraphClient`. See the package docstring of
:mod:`services.embedding` for the map from the paper's equations to these functions.
"""

from __future__ import annotations

import asyncio
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any, Literal

import numpy as np
import torch

from services.core.settings import Settings
from services.embedding import artifacts, store
from services.embedding.artifacts import ModelArtifactInvalid, ModelArtifactMissing, ModelUnusable
from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import link_prediction
from services.embedding.features import numeric_properties
from services.embedding.store import MODEL_LABEL, NodeRow, NoEmbeddingModel
from services.embedding.train import GraphData, Progress, TrainedEmbedding, encode_subgraph, train
from services.graph.client import GraphClient
from services.offload.pool import run_cpu

Method = Literal["translation", "cosine"]
INDEX_OVERSAMPLE = 4
"""The vector index is asked for top_k times this many candidates (approximate search,
and hits of an older version or the source itself are dropped before rescoring)."""


class UnknownRelation(ValueError):
    """The relation has no TransE vector in the current model (not in its training graph)."""


class ModelRecordInvalid(ModelUnusable):
    """The ``EmbeddingModel`` node is not one this service wrote (a property is missing or
    has the wrong type)."""


@dataclass(frozen=True)
class ModelInfo:
    """An ``EmbeddingModel`` node, decoded. What it says is a description only: the
    weights, the relation vectors and the features are read from the verified artifact
    named by ``sha256`` (:func:`trained_model`)."""

    id: str
    version: int
    trained_at: str
    train_seconds: float
    params: dict[str, Any]
    metrics: dict[str, Any]
    snapshot_hash: str
    n_nodes: int
    n_edges: int
    dim: int
    relation_types: list[str]
    sha256: str

    @classmethod
    def from_props(cls, props: Mapping[str, Any]) -> ModelInfo:
        """:class:`ModelRecordInvalid` (never a bare KeyError or ValueError) for a node the
        service did not write."""
        try:
            params = json.loads(props.get("params_json") or "{}")
            metrics = json.loads(props.get("metrics_json") or "{}")
            if not isinstance(params, dict) or not isinstance(metrics, dict):
                raise TypeError("params_json and metrics_json must be JSON objects")
            return cls(
                id=str(props["id"]),
                version=int(props["version"]),
                trained_at=str(props.get("trained_at", "")),
                train_seconds=float(props.get("train_seconds", 0.0)),
                params=params,
                metrics=metrics,
                snapshot_hash=str(props.get("snapshot_hash", "")),
                n_nodes=int(props.get("n_nodes", 0)),
                n_edges=int(props.get("n_edges", 0)),
                dim=int(props.get("dim", 0)),
                relation_types=[str(r) for r in props.get("relation_types") or []],
                sha256=str(props.get("sha256", "")),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise ModelRecordInvalid(f"the embedding model node {props.get('id')!r} is malformed: {exc}") from exc


@dataclass(frozen=True)
class Hit:
    """One ranked target. ``score`` is the cosine score (1 + cos) / 2 in [0, 1]; for a
    translation search ``distance`` is ||h + e_r - t|| (Eq. 2)."""

    id: str
    name: str | None
    score: float
    distance: float | None = None


@dataclass(frozen=True)
class SearchResult:
    method: Method
    version: int
    hits: list[Hit]
    threshold: float | None = None
    matched: bool | None = None
    """Find_maxprob_task: whether the best score reaches the threshold lambda."""
    source_inductive: bool = False
    """The source had no stored embedding and was embedded from features/neighbours."""


@dataclass(frozen=True)
class EmbeddingStatus:
    model: ModelInfo
    stale_nodes: int
    """Nodes with no embedding from this model: added (or not refreshed) since it was trained."""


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


# --- models ------------------------------------------------------------------------------


async def current_model(client: GraphClient) -> ModelInfo:
    """The newest ready model; :class:`NoEmbeddingModel` if none was trained yet."""
    return ModelInfo.from_props(await store.latest_model_props(client))


async def status(client: GraphClient) -> EmbeddingStatus:
    model = await current_model(client)
    return EmbeddingStatus(model=model, stale_nodes=await store.stale_count(client, version=model.version))


def load_trained(settings: Settings, model: ModelInfo) -> TrainedEmbedding:
    """The encoder of ``model`` from the embedding store, verified against its sha256 and
    loaded with ``weights_only=True`` (cached per process by digest); blocking."""
    return artifacts.load(artifacts.model_store(settings), model.sha256, version=model.version)


async def trained_model(client: GraphClient, model: ModelInfo) -> TrainedEmbedding:
    """:func:`load_trained` off the event loop (reading and hashing the weights is I/O and CPU)."""
    return await asyncio.to_thread(load_trained, client.settings, model)


def relation_vector(trained: TrainedEmbedding, relation: str, *, version: int) -> np.ndarray:
    """e_r of Eq. 2 from the verified weights; :class:`UnknownRelation` when the model has none."""
    if relation not in trained.relations:
        raise UnknownRelation(f"relation {relation!r} has no vector in embedding model v{version}")
    return trained.relation_vector(relation)


def holdout_split(data: GraphData, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Hold out ``fraction`` of the edges whose endpoints keep another edge (so every
    test entity is still in the training graph)."""
    rng = np.random.default_rng(seed)
    order = rng.permutation(data.triples.shape[0])
    degree = np.bincount(data.triples[:, [0, 2]].ravel(), minlength=data.num_nodes)
    budget = int(round(fraction * data.triples.shape[0]))
    test_rows: list[int] = []
    for row in order:
        if len(test_rows) >= budget:
            break
        h, _, t = data.triples[row]
        if degree[h] > 1 and degree[t] > 1:
            degree[h] -= 1
            degree[t] -= 1
            test_rows.append(int(row))
    mask = np.zeros(data.triples.shape[0], dtype=bool)
    mask[test_rows] = True
    return data.triples[~mask], data.triples[mask]


def evaluate_holdout(
    data: GraphData, config: EmbeddingConfig, *, fraction: float, label_vocabulary: Sequence[str] = ()
) -> dict[str, float]:
    """Train on all but ``fraction`` of the edges and rank the held-out ones (filtered
    MRR, Hits@1/3/10 over heads and tails)."""
    train_triples, test_triples = holdout_split(data, fraction, config.seed)
    trained = train(data.with_triples(train_triples), config, label_vocabulary=label_vocabulary)
    metrics = link_prediction(
        trained.embeddings, trained.relation_vectors, test_triples, data.triples, p_norm=config.p_norm
    )
    return {**metrics, "n_test_edges": int(test_triples.shape[0])}


async def train_model(
    client: GraphClient,
    settings: Settings,
    *,
    config: EmbeddingConfig | None = None,
    evaluate: bool = False,
    progress: Progress | None = None,
) -> ModelInfo:
    """Pull the IKG from Neo4j, train GCN + TransE (Eq. 1-2), write every embedding back,
    index them (cosine vector index per label) and record the ``EmbeddingModel`` node.

    With ``evaluate`` a first run holds out ``settings.embedding_holdout_fraction`` of the
    edges to measure link prediction; the served model is then trained on all edges.
    Deterministic for a given graph and ``config.seed``."""
    config = config or EmbeddingConfig()
    torch.set_num_threads(settings.embedding_torch_threads)
    data, snapshot = await store.pull_graph(client, page_size=settings.embedding_page_size)
    vocabulary = [label for label in client.queries.ontology.labels if label != MODEL_LABEL]
    metrics: dict[str, Any] = {}
    if evaluate and data.triples.shape[0] >= 10:
        metrics["holdout"] = await asyncio.to_thread(
            evaluate_holdout, data, config, fraction=settings.embedding_holdout_fraction, label_vocabulary=vocabulary
        )
    trained = await asyncio.to_thread(train, data, config, label_vocabulary=vocabulary, progress=progress)
    metrics["final_loss"] = trained.losses[-1] if trained.losses else None
    metrics["seconds_per_epoch"] = float(np.mean(trained.epoch_seconds)) if trained.epoch_seconds else None
    version = await store.next_version(client)
    model_id = f"embedding-model-v{version}"
    digest = await asyncio.to_thread(artifacts.save, artifacts.model_store(settings), trained)
    holdout = metrics.get("holdout", {})
    props: dict[str, Any] = {
        "name": f"GCN+TransE embedding v{version}",
        "version": version,
        "status": "writing",
        "trained_at": datetime.now(UTC).isoformat(timespec="seconds"),
        "train_seconds": trained.train_seconds,
        "params_json": json.dumps(config.to_dict(), sort_keys=True),
        "features_json": json.dumps(trained.features.to_dict(), sort_keys=True),
        "metrics_json": json.dumps(metrics, sort_keys=True),
        "snapshot_hash": snapshot,
        "n_nodes": data.num_nodes,
        "n_edges": int(data.triples.shape[0]),
        "dim": config.dim,
        "relation_types": trained.relations,
        "relation_vectors_json": json.dumps(trained.relation_vectors.round(6).tolist()),
        "artifact_uri": f"sha256:{digest}",
        "sha256": digest,
        "source": "embedding service",
    }
    if "mrr" in holdout:
        props["mrr"] = holdout["mrr"]
        props["hits_at_10"] = holdout["hits_at_10"]
    await store.create_model_node(client, model_id=model_id, props=props)
    await store.write_embeddings(
        client, ids=data.node_ids, vectors=trained.embeddings, version=version, page_size=settings.embedding_page_size
    )
    # Every label gets its index, even one with no node yet: a search on it finds nothing
    # instead of failing, and nodes of that label ingested later are indexed on refresh.
    await store.ensure_vector_indexes(client, labels=vocabulary, dim=config.dim)
    await store.mark_ready(client, model_id=model_id)
    return ModelInfo.from_props({**props, "id": model_id, "status": "ready"})


# --- embeddings of nodes and texts --------------------------------------------------------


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


def cosine(a: np.ndarray, b: np.ndarray) -> float:
    denominator = float(np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.dot(a, b) / denominator) if denominator > 0 else 0.0


def cosine_score(value: float) -> float:
    """Cosine in [-1, 1] as a score in [0, 1]: (1 + cos) / 2, the Neo4j vector score."""
    return max(0.0, min(1.0, (1.0 + value) / 2.0))


async def semantic_similarity(client: GraphClient, a: str, b: str, *, model: ModelInfo | None = None) -> float:
    """SEM_D of Eq. 4: the cosine (Eq. 3) between two nodes' embeddings, in [-1, 1].

    :class:`services.nodes.service.NodeNotFound` if either id is not in the graph."""
    from services.nodes.service import NodeNotFound

    model = model or await current_model(client)
    vectors, _ = await node_vectors(client, [a, b], model=model)
    for node_id in (a, b):
        if node_id not in vectors:
            raise NodeNotFound(node_id)
    return cosine(vectors[a], vectors[b])


# --- search -------------------------------------------------------------------------------


async def nearest(
    client: GraphClient,
    vector: np.ndarray,
    *,
    target_label: str,
    top_k: int,
    model: ModelInfo,
    exact: bool = False,
    exclude: Sequence[str] = (),
    oversample: int = INDEX_OVERSAMPLE,
) -> list[Hit]:
    """The ``top_k`` nodes of ``target_label`` with the highest cosine to ``vector``.

    Candidates come from the label's Neo4j vector index (approximate, HNSW; asked for
    ``top_k * oversample``) and are rescored exactly, or with ``exact`` from a brute-force
    scan of every embedding of the label."""
    client.queries.ontology.require_label(target_label)
    query_norm = float(np.linalg.norm(vector))
    unit = vector / query_norm if query_norm > 0 else vector
    skip = set(exclude)
    if exact:
        rows = await store.label_embeddings(client, label=target_label, version=model.version)
    else:
        # The index proposes candidates; they are rescored exactly (the index quantises).
        k = top_k * max(oversample, 1) + len(skip)
        rows = await store.query_index(client, label=target_label, vector=unit.tolist(), k=k, version=model.version)
    rows = [r for r in rows if r["id"] not in skip]
    if not rows:
        return []
    matrix = np.asarray([r["embedding"] for r in rows], dtype=np.float32)
    norms = np.linalg.norm(matrix, axis=1)
    cos = matrix @ unit / np.where(norms > 0, norms, 1.0)
    order = np.lexsort((np.array([r["id"] for r in rows]), -cos))[:top_k]
    scored = [(rows[i]["id"], rows[i]["name"], cosine_score(float(cos[i]))) for i in order]
    hits = []
    for node_id, name, score in scored:
        cos_value = 2.0 * score - 1.0
        # ||q - t|| for a unit t: sqrt(|q|^2 + 1 - 2 |q| cos).
        distance = math.sqrt(max(query_norm**2 + 1.0 - 2.0 * query_norm * cos_value, 0.0))
        hits.append(Hit(id=node_id, name=name, score=score, distance=distance))
    return hits


@dataclass(frozen=True)
class Source:
    """What a search starts from: an IKG node id, or a bare text (embedded inductively)."""

    node_id: str | None = None
    text: str | None = None
    label: str = ""
    """Optional label of the text, used as its label feature."""


async def _source_vector(client: GraphClient, source: Source, model: ModelInfo) -> tuple[np.ndarray, bool]:
    from services.nodes.service import NodeNotFound

    if source.node_id is not None:
        vectors, computed = await node_vectors(client, [source.node_id], model=model)
        if source.node_id not in vectors:
            raise NodeNotFound(source.node_id)
        return vectors[source.node_id], bool(computed)
    return await embed_text(client, source.text or "", label=source.label, model=model), True


async def translation_search(
    client: GraphClient,
    *,
    source: Source,
    relation: str,
    target_label: str,
    top_k: int,
    exact: bool = False,
    model: ModelInfo | None = None,
) -> SearchResult:
    """Task_search_semantic (Eq. 2): argmin over ``target_label`` nodes t of
    ||h + e_relation - t||, e.g. source a Component, relation HAS_PROPERTY, label Task.

    Entity embeddings are unit-norm, so the argmin is the cosine nearest neighbour of
    h + e_r and runs on the vector index; hits carry the distance and the cosine score."""
    model = model or await current_model(client)
    e_r = relation_vector(await trained_model(client, model), relation, version=model.version)
    head, inductive = await _source_vector(client, source, model)
    exclude = [source.node_id] if source.node_id else []
    hits = await nearest(
        client, head + e_r, target_label=target_label, top_k=top_k, model=model, exact=exact, exclude=exclude
    )
    return SearchResult(method="translation", version=model.version, hits=hits, source_inductive=inductive)


async def maxprob_search(
    client: GraphClient,
    *,
    source: Source,
    target_label: str,
    top_k: int,
    threshold: float,
    exact: bool = False,
    model: ModelInfo | None = None,
) -> SearchResult:
    """Find_maxprob_task (Eq. 3): the ``target_label`` nodes most cosine-similar to the
    source, scored (1 + cos) / 2 in [0, 1]; ``matched`` tells whether the best score
    reaches the threshold lambda."""
    model = model or await current_model(client)
    vector, inductive = await _source_vector(client, source, model)
    exclude = [source.node_id] if source.node_id else []
    hits = await nearest(
        client, vector, target_label=target_label, top_k=top_k, model=model, exact=exact, exclude=exclude
    )
    matched = bool(hits) and hits[0].score >= threshold
    return SearchResult(
        method="cosine",
        version=model.version,
        hits=[Hit(h.id, h.name, h.score) for h in hits],
        threshold=threshold,
        matched=matched,
        source_inductive=inductive,
    )


# --- incremental refresh ------------------------------------------------------------------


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
            client, ids=ids, vectors=matrix, version=model.version, page_size=settings.embedding_page_size
        )
    labels = {row[0].label for row in (await store.nodes_by_id(client, sorted(seeds))).values() if row[0].label}
    if labels:
        await store.ensure_vector_indexes(client, labels=sorted(labels), dim=model.dim)
    return RefreshResult(version=model.version, refreshed=refreshed, stale_before=len(stale))


__all__ = [
    "EmbeddingStatus",
    "Hit",
    "ModelArtifactInvalid",
    "ModelArtifactMissing",
    "ModelInfo",
    "ModelRecordInvalid",
    "ModelUnusable",
    "NewNode",
    "NoEmbeddingModel",
    "RefreshResult",
    "SearchResult",
    "Source",
    "UnknownRelation",
    "cosine",
    "cosine_score",
    "current_model",
    "embed_around",
    "embed_new",
    "embed_text",
    "maxprob_search",
    "nearest",
    "node_vectors",
    "refresh",
    "semantic_similarity",
    "status",
    "train_model",
    "trained_model",
    "translation_search",
]
