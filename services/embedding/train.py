"""Training of the GCN + TransE model on an in-memory graph: pure, seeded, reproducible.

Neo4j access lives in :mod:`services.embedding.service`; this module only sees arrays,
so the same code trains on the IKG and on any triple files (``ikg embed eval``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from services.embedding.config import EmbeddingConfig
from services.embedding.features import FeatureSpace
from services.embedding.model import GCNTransE, identity_adjacency, normalised_adjacency, undirected
from services.embedding.optim import Adam

Progress = Callable[[int, float], None]
"""Called after every epoch with (epoch, mean loss)."""


@dataclass(frozen=True)
class GraphData:
    """A typed multigraph: nodes with label, text and numeric properties, and triples."""

    node_ids: list[str]
    labels: list[str]
    texts: list[str]
    numerics: list[dict[str, float]]
    relations: list[str]
    triples: np.ndarray
    """(E, 3) int64 rows ``(head index, relation index, tail index)``."""

    @property
    def num_nodes(self) -> int:
        return len(self.node_ids)

    def with_triples(self, triples: np.ndarray) -> GraphData:
        return GraphData(self.node_ids, self.labels, self.texts, self.numerics, self.relations, triples)


@dataclass
class TrainedEmbedding:
    """A trained model plus everything needed to embed new nodes later (inductive)."""

    config: EmbeddingConfig
    features: FeatureSpace
    relations: list[str]
    node_ids: list[str]
    model: GCNTransE
    embeddings: np.ndarray
    """(n, dim) unit-norm entity embeddings of the training nodes, row i = node_ids[i]."""
    train_seconds: float
    epoch_seconds: list[float] = field(default_factory=list)
    """Wall-clock seconds of each epoch."""
    epoch_cpu_seconds: list[float] = field(default_factory=list)
    """CPU seconds of each epoch (this process): robust to a busy shared machine."""
    losses: list[float] = field(default_factory=list)

    @property
    def relation_vectors(self) -> np.ndarray:
        vectors: np.ndarray = self.model.relations.weight.detach().numpy().copy()[: len(self.relations)]
        return vectors

    def relation_vector(self, relation: str) -> np.ndarray:
        return np.asarray(self.relation_vectors[self.relations.index(relation)], dtype=np.float32)

    def state(self) -> dict[str, Any]:
        """Serialisable form (torch.save) of the whole model."""
        return {
            "config": self.config.to_dict(),
            "features": self.features.to_dict(),
            "relations": self.relations,
            "node_ids": self.node_ids,
            "state_dict": self.model.state_dict(),
            "train_seconds": self.train_seconds,
        }

    @classmethod
    def from_state(cls, state: dict[str, Any], embeddings: np.ndarray | None = None) -> TrainedEmbedding:
        config = EmbeddingConfig.from_dict(state["config"])
        features = FeatureSpace.from_dict(state["features"])
        model = GCNTransE(features.dim, len(state["node_ids"]), len(state["relations"]), config)
        model.load_state_dict(state["state_dict"])
        model.eval()
        empty = np.zeros((0, config.dim), dtype=np.float32)
        return cls(
            config,
            features,
            list(state["relations"]),
            list(state["node_ids"]),
            model,
            embeddings if embeddings is not None else empty,
            float(state["train_seconds"]),
        )


def fit_features(data: GraphData, config: EmbeddingConfig, label_vocabulary: Sequence[str]) -> FeatureSpace:
    return FeatureSpace.fit(
        data.labels,
        data.numerics,
        label_vocabulary=label_vocabulary,
        text_buckets=config.text_buckets,
        ngram=config.ngram,
        use_text=config.use_text,
        text_encoder=config.text_encoder,
    )


def seed_everything(seed: int) -> torch.Generator:
    torch.manual_seed(seed)
    np.random.seed(seed % 2**32)
    return torch.Generator().manual_seed(seed)


def corrupt(triples: torch.Tensor, num_nodes: int, negatives: int, generator: torch.Generator) -> torch.Tensor:
    """``negatives`` copies of each triple with the head or the tail (half each, at
    random) replaced by a uniformly drawn node: TransE's negative sampling."""
    repeated = triples.repeat(negatives, 1)
    random_nodes = torch.randint(0, num_nodes, (repeated.shape[0],), generator=generator)
    replace_head = torch.rand(repeated.shape[0], generator=generator) < 0.5
    repeated[:, 0] = torch.where(replace_head, random_nodes, repeated[:, 0])
    repeated[:, 2] = torch.where(replace_head, repeated[:, 2], random_nodes)
    return repeated


def rows(z: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``z[index]`` by ``index_select``, whose backward is a plain ``index_add`` rather
    than advanced indexing's sort-then-accumulate (a third of an epoch at 100k edges)."""
    return z.index_select(0, index)


def train(
    data: GraphData,
    config: EmbeddingConfig,
    *,
    label_vocabulary: Sequence[str] = (),
    progress: Progress | None = None,
) -> TrainedEmbedding:
    """Train GCN (Eq. 1) + TransE (Eq. 2) with margin ranking over negative samples.

    Message passing uses ``data.triples`` (the training edges only, so held-out edges
    never leak). Each step encodes the whole graph and scores one batch of triples."""
    generator = seed_everything(config.seed)
    started = time.perf_counter()
    features = fit_features(data, config, label_vocabulary)
    x = features.transform(data.labels, data.texts, data.numerics)
    triples = torch.as_tensor(data.triples, dtype=torch.long).reshape(-1, 3)
    edge_index = undirected(triples[:, [0, 2]].t().contiguous())
    propagation = normalised_adjacency(edge_index, None, data.num_nodes)
    alone_propagation = identity_adjacency(data.num_nodes)
    node_index = torch.arange(data.num_nodes)
    model = GCNTransE(features.dim, data.num_nodes, len(data.relations), config)
    optimiser = Adam(model.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    epoch_seconds: list[float] = []
    epoch_cpu_seconds: list[float] = []
    losses: list[float] = []
    for epoch in range(config.epochs):
        tick, cpu_tick = time.perf_counter(), time.process_time()
        model.train()
        order = torch.randperm(triples.shape[0], generator=generator)
        total, steps = 0.0, 0
        for start in range(0, triples.shape[0], config.batch_size):
            batch = triples[order[start : start + config.batch_size]]
            negative = corrupt(batch, data.num_nodes, config.negatives, generator)
            optimiser.zero_grad()
            z = model.encode(x, edge_index, node_index, id_dropout=config.id_dropout, propagation=propagation)
            positive_d = model.distance(rows(z, batch[:, 0]), batch[:, 1], rows(z, batch[:, 2]))
            negative_d = model.distance(rows(z, negative[:, 0]), negative[:, 1], rows(z, negative[:, 2]))
            loss = torch.relu(config.margin + positive_d.repeat(config.negatives) - negative_d).mean()
            if config.inductive_weight > 0.0:
                alone = model.encode(x, edge_index, None, propagation=alone_propagation)
                consistency = (1.0 - (alone * z.detach()).sum(dim=-1)).mean()
                loss = loss + config.inductive_weight * consistency
            loss.backward()  # type: ignore[no-untyped-call]
            optimiser.step()
            total += float(loss.detach())
            steps += 1
        epoch_seconds.append(time.perf_counter() - tick)
        epoch_cpu_seconds.append(time.process_time() - cpu_tick)
        losses.append(total / max(steps, 1))
        if progress is not None:
            progress(epoch + 1, losses[-1])
    model.eval()
    with torch.no_grad():
        embeddings = model.encode(x, edge_index, node_index, propagation=propagation).numpy().copy()
    return TrainedEmbedding(
        config=config,
        features=features,
        relations=list(data.relations),
        node_ids=list(data.node_ids),
        model=model,
        embeddings=embeddings,
        train_seconds=time.perf_counter() - started,
        epoch_seconds=epoch_seconds,
        epoch_cpu_seconds=epoch_cpu_seconds,
        losses=losses,
    )


def encode_subgraph(
    trained: TrainedEmbedding,
    *,
    labels: Sequence[str],
    texts: Sequence[str],
    numerics: Sequence[dict[str, float]],
    node_ids: Sequence[str | None],
    edges: Sequence[tuple[int, int]],
    self_loops: Sequence[tuple[int, float]] = (),
) -> np.ndarray:
    """Inductive embedding: run the trained encoder on a small graph, no retraining.

    ``node_ids[i]`` is the IKG id of row ``i`` (its learned free vector is used when the
    model was trained with it) or ``None`` for a node or text the model never saw.
    ``self_loops`` are ``(row, weight)`` self-loops replacing GCN's unit one, so a node
    cut off at the subgraph's border keeps its true degree in D^-1/2 A D^-1/2."""
    index_of = {node_id: i for i, node_id in enumerate(trained.node_ids)}
    x = trained.features.transform(labels, texts, numerics)
    node_index = torch.tensor([index_of.get(n, -1) if n is not None else -1 for n in node_ids], dtype=torch.long)
    pairs = torch.tensor(list(edges), dtype=torch.long).reshape(-1, 2).t().contiguous()
    edge_index = undirected(pairs)
    weight = torch.ones(edge_index.shape[1])
    if self_loops:
        rows = torch.tensor([r for r, _ in self_loops], dtype=torch.long)
        edge_index = torch.cat([edge_index, torch.stack([rows, rows])], dim=1)
        weight = torch.cat([weight, torch.tensor([w for _, w in self_loops], dtype=torch.float32)])
    trained.model.eval()
    with torch.no_grad():
        return trained.model.encode(x, edge_index, node_index, edge_weight=weight).numpy().copy()
