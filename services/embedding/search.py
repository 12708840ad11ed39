"""Semantic search over the embeddings: Task_search_semantic (Eq. 2, translation),
Find_maxprob_task (Eq. 3, cosine against the threshold lambda) and SEM_D (Eq. 4).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from services.embedding import store
from services.embedding.errors import UnknownRelation
from services.embedding.inductive import embed_text, node_vectors, text_block
from services.embedding.lifecycle import ModelInfo, current_model, trained_model
from services.embedding.train import TrainedEmbedding
from services.graph.client import GraphClient

Method = Literal["translation", "cosine"]
Features = Literal["embedding", "text"]
"""What the source and the targets were compared on: the trained embeddings, or the text
blocks of their names (``Settings.semantic_text_features``)."""
INDEX_OVERSAMPLE = 4
"""The vector index is asked for top_k times this many candidates (approximate search,
and hits of an older version or the source itself are dropped before rescoring)."""


@dataclass(frozen=True)
class Hit:
    """One ranked target. ``score`` is the cosine score (1 + cos) / 2 in [0, 1]; for a
    translation search ``distance`` is ||h + e_r - t|| (Eq. 2)."""

    id: str
    name: str | None
    score: float
    distance: float | None = None

    @property
    def cosine(self) -> float:
        """The raw cosine in [-1, 1], the scale lambda is on."""
        return 2.0 * self.score - 1.0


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
    features: Features = "embedding"


@dataclass(frozen=True)
class Source:
    """What a search starts from: an IKG node id, or a bare text (embedded inductively)."""

    node_id: str | None = None
    text: str | None = None
    label: str = ""
    """Optional label of the text, used as its label feature."""


def relation_vector(trained: TrainedEmbedding, relation: str, *, version: int) -> np.ndarray:
    """e_r of Eq. 2 from the verified weights; :class:`UnknownRelation` when the model has none."""
    if relation not in trained.relations:
        raise UnknownRelation(f"relation {relation!r} has no vector in embedding model v{version}")
    return trained.relation_vector(relation)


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
    text: bool = False,
) -> list[Hit]:
    """The ``top_k`` nodes of ``target_label`` with the highest cosine to ``vector``.

    Candidates come from the label's Neo4j vector index (approximate, HNSW; asked for
    ``top_k * oversample``) and are rescored exactly, or with ``exact`` from a brute-force
    scan of every embedding of the label. With ``text`` the nodes' text blocks are
    compared instead of their embeddings."""
    client.queries.ontology.require_label(target_label)
    query_norm = float(np.linalg.norm(vector))
    if query_norm == 0.0:
        return []  # no direction (a text with no word in it): nothing is similar to it
    unit = vector / query_norm
    skip = set(exclude)
    if exact:
        rows = await store.label_embeddings(client, label=target_label, version=model.version, text=text)
    else:
        # The index proposes candidates; they are rescored exactly (the index quantises).
        k = top_k * max(oversample, 1) + len(skip)
        rows = await store.query_index(
            client, label=target_label, vector=unit.tolist(), k=k, version=model.version, text=text
        )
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
    source, scored (1 + cos) / 2 in [0, 1]; ``matched`` tells whether the best hit's
    raw cosine reaches the threshold lambda (``Settings.semantic_lambda``'s scale).
    A bare text is compared on the features :func:`source_features` picks."""
    model = model or await current_model(client)
    features = source_features(client, source, model)
    if features == "text":
        vector, inductive = await text_block(client, source.text or "", model=model), True
    else:
        vector, inductive = await _source_vector(client, source, model)
    exclude = [source.node_id] if source.node_id else []
    hits = await nearest(
        client,
        vector,
        target_label=target_label,
        top_k=top_k,
        model=model,
        exact=exact,
        exclude=exclude,
        text=features == "text",
    )
    matched = bool(hits) and hits[0].cosine >= threshold
    return SearchResult(
        method="cosine",
        version=model.version,
        hits=[Hit(h.id, h.name, h.score) for h in hits],
        threshold=threshold,
        matched=matched,
        source_inductive=inductive,
        features=features,
    )


def source_features(client: GraphClient, source: Source, model: ModelInfo) -> Features:
    """What Find_maxprob_task compares ``source`` on: a bare text on its text block when
    ``IKG_SEMANTIC_TEXT_FEATURES`` says so and the model stored text blocks, anything
    else on the embeddings."""
    bare_text = source.node_id is None
    if bare_text and model.text_dim and client.settings.semantic_text_features == "text":
        return "text"
    return "embedding"
