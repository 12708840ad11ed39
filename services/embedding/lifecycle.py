"""The embedding model's life: train from Neo4j with the weights persisted, then load
and activate it (Eq. 1-2).

:func:`train_model` streams the graph out, trains, keeps the weights in the
content-addressed store and records the ``EmbeddingModel`` node; :func:`current_model`
is the newest ready one and :func:`trained_model` its verified encoder.
"""

from __future__ import annotations

import asyncio
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from typing import Any

import numpy as np
import torch

from services.core.settings import Settings
from services.embedding import artifacts, store
from services.embedding.config import EmbeddingConfig
from services.embedding.errors import ModelRecordInvalid
from services.embedding.evaluate import link_prediction
from services.embedding.store import MODEL_LABEL
from services.embedding.train import GraphData, Progress, TrainedEmbedding, train
from services.graph.client import GraphClient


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
    text_dim: int = 0
    """Width of the text blocks written as ``text_embedding`` with this model's embeddings
    and indexed per label (0: none, a model without text features or written before
    text blocks were stored; a bare-text search then ranks on the embeddings)."""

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
                text_dim=int(props.get("text_dim", 0)),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise ModelRecordInvalid(f"the embedding model node {props.get('id')!r} is malformed: {exc}") from exc


@dataclass(frozen=True)
class EmbeddingStatus:
    model: ModelInfo
    stale_nodes: int
    """Nodes with no embedding from this model: added (or not refreshed) since it was trained."""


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
        "text_dim": trained.features.text_dim,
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
        client,
        ids=data.node_ids,
        vectors=trained.embeddings,
        version=version,
        page_size=settings.embedding_page_size,
        text_blocks=trained.text_blocks,
    )
    # Every label gets its index, even one with no node yet: a search on it finds nothing
    # instead of failing, and nodes of that label ingested later are indexed on refresh.
    await store.ensure_vector_indexes(client, labels=vocabulary, dim=config.dim, text_dim=trained.features.text_dim)
    await store.mark_ready(client, model_id=model_id)
    return ModelInfo.from_props({**props, "id": model_id, "status": "ready"})
