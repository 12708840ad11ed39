"""Training of the encoder + TransE model on an in-memory graph: pure, seeded, reproducible.

Neo4j access lives in :mod:`services.embedding.store`; this module only sees arrays, so
the same code trains on the IKG and on any triple files (``ikg embed eval``).
:mod:`services.embedding.model` (and so PyTorch Geometric, a few CPU-seconds to import)
is imported by the functions that build, train or run a model, not by this module: the
modules that only carry ``GraphData`` or stored vectors stay light.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
import torch.nn.functional as F

from services.embedding.config import EmbeddingConfig
from services.embedding.features import FeatureSpace

if TYPE_CHECKING:
    from services.embedding.model import GraphTransE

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
    model: GraphTransE
    embeddings: np.ndarray
    """(n, dim) unit-norm entity embeddings of the training nodes, row i = node_ids[i]."""
    train_seconds: float
    epoch_seconds: list[float] = field(default_factory=list)
    """Wall-clock seconds of each epoch."""
    epoch_cpu_seconds: list[float] = field(default_factory=list)
    """CPU seconds of each epoch (this process): robust to a busy shared machine."""
    losses: list[float] = field(default_factory=list)
    text_blocks: np.ndarray | None = None
    """(n, text_dim) text blocks of the training nodes' features, row i = node_ids[i]
    (None without text features, or for a model loaded from its weights)."""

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
        from services.embedding.model import GraphTransE

        config = EmbeddingConfig.from_dict(state["config"])
        features = FeatureSpace.from_dict(state["features"])
        model = GraphTransE(features.dim, len(state["node_ids"]), len(state["relations"]), config)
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


def rows(z: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``z[index]`` by ``index_select``, whose backward is a plain ``index_add`` rather
    than advanced indexing's sort-then-accumulate."""
    return z.index_select(0, index)


def candidate_nodes(num_nodes: int, count: int, generator: torch.Generator) -> torch.Tensor:
    """The step's shared negative candidates: every node when the graph has at most
    ``count`` (1-N scoring), else ``count`` drawn uniformly."""
    if num_nodes <= count:
        return torch.arange(num_nodes)
    return torch.randint(0, num_nodes, (count,), generator=generator)


def corrupt(triples: torch.Tensor, num_nodes: int, negatives: int, generator: torch.Generator) -> torch.Tensor:
    """``negatives`` copies of each triple with the head or the tail (half each, at
    random) replaced by a uniformly drawn node: TransE's negative sampling."""
    repeated = triples.repeat(negatives, 1)
    random_nodes = torch.randint(0, num_nodes, (repeated.shape[0],), generator=generator)
    replace_head = torch.rand(repeated.shape[0], generator=generator) < 0.5
    repeated[:, 0] = torch.where(replace_head, random_nodes, repeated[:, 0])
    repeated[:, 2] = torch.where(replace_head, repeated[:, 2], random_nodes)
    return repeated


def corrupted_margin_loss(
    model: GraphTransE, z: torch.Tensor, batch: torch.Tensor, negative: torch.Tensor, config: EmbeddingConfig
) -> torch.Tensor:
    """TransE's margin ranking max(0, gamma + d(h,r,t) - d(h',r,t')) over per-triple corruptions."""
    positive_d = model.distance(rows(z, batch[:, 0]), batch[:, 1], rows(z, batch[:, 2]))
    negative_d = model.distance(rows(z, negative[:, 0]), negative[:, 1], rows(z, negative[:, 2]))
    return torch.relu(config.margin + positive_d.repeat(config.negatives) - negative_d).mean()


def ranking_loss(
    model: GraphTransE, z: torch.Tensor, batch: torch.Tensor, candidates: torch.Tensor, config: EmbeddingConfig
) -> torch.Tensor:
    """Both-direction loss of a batch of triples against shared candidates (Eq. 2 distances)."""
    relation = model.relations(batch[:, 1])
    heads, tails = rows(z, batch[:, 0]), rows(z, batch[:, 2])
    pool = rows(z, candidates)
    total = torch.zeros(())
    for query, true, true_index in ((heads + relation, tails, batch[:, 2]), (tails - relation, heads, batch[:, 0])):
        positive = torch.linalg.vector_norm(query - true, ord=config.p_norm, dim=-1)
        negative = torch.cdist(query, pool, p=config.p_norm)
        same = candidates.unsqueeze(0) == true_index.unsqueeze(1)
        total = total + LOSSES[config.loss](positive, negative, same, config)
    return total / 2.0


def softmax_loss(
    positive: torch.Tensor, negative: torch.Tensor, same: torch.Tensor, config: EmbeddingConfig
) -> torch.Tensor:
    logits = -config.scale * torch.cat([positive.unsqueeze(1), negative.masked_fill(same, float("inf"))], dim=1)
    return F.cross_entropy(logits, torch.zeros(logits.shape[0], dtype=torch.long))


def adversarial_loss(
    positive: torch.Tensor, negative: torch.Tensor, same: torch.Tensor, config: EmbeddingConfig
) -> torch.Tensor:
    pos = -F.logsigmoid(config.scale * (config.margin - positive))
    neg_logit = config.scale * (negative - config.margin)
    weights = torch.softmax(
        (-config.adversarial_temperature * neg_logit).masked_fill(same, float("-inf")), dim=1
    ).detach()
    neg = -(weights * F.logsigmoid(neg_logit)).sum(dim=1)
    return (pos + neg).mean()


LOSSES = {"softmax": softmax_loss, "adversarial": adversarial_loss}
"""The losses over shared candidates; ``"margin"`` corrupts each triple on its own
(:func:`corrupted_margin_loss`)."""


def train(
    data: GraphData,
    config: EmbeddingConfig,
    *,
    label_vocabulary: Sequence[str] = (),
    progress: Progress | None = None,
) -> TrainedEmbedding:
    """Train the encoder (Eq. 1) + TransE (Eq. 2) on ``data.triples``.

    Message passing uses the training edges only, so held-out edges never leak. Each step
    encodes the whole graph and scores one batch of triples."""
    from services.embedding.model import GraphTransE, relational_graph

    generator = seed_everything(config.seed)
    started = time.perf_counter()
    features = fit_features(data, config, label_vocabulary)
    x = features.transform(data.labels, data.texts, data.numerics)
    triples = torch.as_tensor(data.triples, dtype=torch.long).reshape(-1, 3)
    num_relations = max(len(data.relations), 1)
    graph = relational_graph(triples[:, [0, 2]].t().contiguous(), triples[:, 1], data.num_nodes, num_relations)
    alone_count = min(data.num_nodes, config.inductive_sample)
    alone_graph = relational_graph(
        torch.zeros((2, 0), dtype=torch.long), torch.zeros(0, dtype=torch.long), alone_count, num_relations
    )
    node_index = torch.arange(data.num_nodes)
    model = GraphTransE(features.dim, data.num_nodes, len(data.relations), config)
    optimiser = torch.optim.Adam(model.parameters(), lr=config.lr, weight_decay=config.weight_decay)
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
            if config.loss == "margin":
                negative = corrupt(batch, data.num_nodes, config.negatives, generator)
            else:
                candidates = candidate_nodes(data.num_nodes, config.negatives, generator)
            optimiser.zero_grad()
            z = model.encode(x, graph, node_index, id_dropout=config.id_dropout)
            if config.loss == "margin":
                loss = corrupted_margin_loss(model, z, batch, negative, config)
            else:
                loss = ranking_loss(model, z, batch, candidates, config)
            if config.inductive_weight > 0.0 and alone_count:
                sample = torch.randperm(data.num_nodes, generator=generator)[:alone_count]
                alone = model.encode(rows(x, sample), alone_graph)
                consistency = (1.0 - (alone * rows(z, sample).detach()).sum(dim=-1)).mean()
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
        embeddings = model.encode(x, graph, node_index).numpy().copy()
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
        text_blocks=x[:, features.text_columns].numpy().copy() if features.text_dim else None,
    )


def encode_subgraph(
    trained: TrainedEmbedding,
    *,
    labels: Sequence[str],
    texts: Sequence[str],
    numerics: Sequence[dict[str, float]],
    node_ids: Sequence[str | None],
    edges: Sequence[tuple[int, str | None, int]],
    self_loops: Sequence[tuple[int, float]] = (),
) -> np.ndarray:
    """Inductive embedding: run the trained encoder on a small graph, no retraining.

    ``node_ids[i]`` is the IKG id of row ``i`` (its learned free vector is used when the
    model was trained with it) or ``None`` for a node or text the model never saw.
    ``edges`` are ``(head row, relationship type, tail row)``; a type the model never saw
    (or ``None``) is propagated without a relation vector. ``self_loops`` are ``(row, weight)``
    self-loops replacing the unit one, so a node cut off at the subgraph's border keeps
    its true degree in D^-1/2 A D^-1/2."""
    from services.embedding.model import UNKNOWN_RELATION, relational_graph

    index_of = {node_id: i for i, node_id in enumerate(trained.node_ids)}
    relation_of = {relation: i for i, relation in enumerate(trained.relations)}
    x = trained.features.transform(labels, texts, numerics)
    node_index = torch.tensor([index_of.get(n, -1) if n is not None else -1 for n in node_ids], dtype=torch.long)
    pairs = torch.tensor([(h, t) for h, _, t in edges], dtype=torch.long).reshape(-1, 2).t().contiguous()
    types = torch.tensor(
        [UNKNOWN_RELATION if r is None else relation_of.get(r, UNKNOWN_RELATION) for _, r, _ in edges],
        dtype=torch.long,
    )
    loop_weight = torch.ones(len(labels))
    for row, weight in self_loops:
        loop_weight[row] = weight
    graph = relational_graph(pairs, types, len(labels), trained.model.num_relations, loop_weight=loop_weight)
    trained.model.eval()
    with torch.no_grad():
        return trained.model.encode(x, graph, node_index).numpy().copy()
