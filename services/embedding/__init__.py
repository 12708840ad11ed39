"""Graph embeddings of the IKG: a relation-aware GCN encoder (Eq. 1, PyTorch Geometric) with a TransE head (Eq. 2),
written back to Neo4j with a cosine vector index, and the semantic searches built on
them (Eq. 2 translation search, Eq. 3 cosine max-probability match, SEM_D).

Service API (all ``async``, keyword-only after the client)
----------------------------------------------------------

Three modules: ``lifecycle`` (train with persistence, load and activate a model),
``inductive`` (encode nodes and texts the model has not seen, refresh) and ``search``
(the semantic searches).

Training and status::

    model = await train_model(client, settings, config=EmbeddingConfig(seed=0, epochs=150),
                              evaluate=False, progress=None)   # -> ModelInfo
    model = await current_model(client)     # newest ready model, or raises NoEmbeddingModel
    st = await status(client)               # EmbeddingStatus(model, stale_nodes)

``train_model`` streams the graph out of Neo4j page by page (``cypher/embedding/``),
trains (seeded, deterministic, ``settings.embedding_torch_threads`` threads; a couple of
seconds on the seed graphs), writes ``n.embedding`` + ``n.embedding_version`` on every
node, keeps one cosine vector index per label (``ikg_<label>_vector``) and records an
``(:IkgNode:EmbeddingModel {id: 'embedding-model-v<N>'})`` node with version, params,
metrics, snapshot hash, training time and the sha256 of its weights. The weights are kept
in a content-addressed store (``services.embedding.artifacts``) and loaded from verified
bytes with ``weights_only=True``; ``ModelInfo`` exposes ``version``, ``sha256``,
``metrics``, ``params``..., and ``trained_model(client, model)`` the verified encoder.

Searches (``Source(node_id=...)`` or ``Source(text=..., label=...)``)::

    # Task_search_semantic: argmin_t ||h + e_r - t|| over target_label (Eq. 2)
    res = await translation_search(client, source=Source(node_id="component:x"),
                                   relation="HAS_PROPERTY", target_label="Task", top_k=5)
    # Find_maxprob_task: best cosine (Eq. 3), ranked by the score (1 + cos) / 2 in [0, 1]
    res = await maxprob_search(client, source=Source(node_id="task:y"), target_label="Task",
                               top_k=5, threshold=settings.semantic_lambda)
    res.hits            # [Hit(id, name, score in [0, 1], distance or None)], best first; hit.cosine in [-1, 1]
    res.matched         # maxprob only: best hit's cosine >= threshold (lambda, raw cosine)
    res.version         # embedding model version used
    # SEM_D of Eq. 4: cosine in [-1, 1] of two nodes' embeddings
    cos = await semantic_similarity(client, "task:a", "task:b")

Both searches use the Neo4j vector index by default; ``exact=True`` is brute force over
the label. They exclude the source node itself. Errors: ``NoEmbeddingModel`` (no model
yet), ``services.nodes.service.NodeNotFound`` (unknown id), ``UnknownRelation`` (no
vector for that type), ``ValueError`` (label not in the ontology), ``ModelUnusable``
(the current model's record or weights are malformed, missing from the store, or not a
model this service saved: ``ModelRecordInvalid``, ``ModelArtifactMissing``,
``ModelArtifactInvalid``).

Inductive (no retraining)::

    vec = await embed_text(client, "lithium battery module", label="ObjectEntity")
    vec = await embed_new(client, NewNode(label="ObjectEntity", properties={...},
                                          neighbor_ids=["task:unscrew"]))
    vectors, computed = await node_vectors(client, ids, model=model)  # stored, else inductive

A node added after training (no current embedding) is embedded on the fly from its
features and its neighbourhood with the trained weights; ``refresh`` writes such
embeddings back::

    result = await refresh(client, settings, node_ids=ingested_ids)   # RefreshResult

It re-embeds the stale nodes (no embedding from the current model, properties changed
by an ingest, or a degree that differs from the one stored with the embedding, i.e. an
edge added or deleted by any writer), the given ids, and their neighbours.

Pure parts (no Neo4j): ``train.train(GraphData, EmbeddingConfig)``,
``evaluate.link_prediction`` (filtered, both directions, realistic ties) and
``features.FeatureSpace`` (label one-hot + hashed n-grams or MiniLM text features, per
``EmbeddingConfig.text_encoder``, + normalised numbers).
"""

from importlib import import_module
from typing import Any

# Imported on first use (PEP 562): the API and CLI import this package at start-up, and
# torch takes seconds to import, which only the embedding code paths should pay.
_MODULES = {
    "services.embedding.config": ["EmbeddingConfig"],
    "services.embedding.errors": [
        "ModelArtifactInvalid",
        "ModelArtifactMissing",
        "ModelRecordInvalid",
        "ModelUnusable",
        "NoEmbeddingModel",
        "UnknownRelation",
    ],
    "services.embedding.lifecycle": [
        "EmbeddingStatus",
        "ModelInfo",
        "current_model",
        "status",
        "train_model",
        "trained_model",
    ],
    "services.embedding.inductive": ["NewNode", "RefreshResult", "embed_new", "embed_text", "node_vectors", "refresh"],
    "services.embedding.search": [
        "Hit",
        "SearchResult",
        "Source",
        "cosine",
        "cosine_score",
        "maxprob_search",
        "nearest",
        "semantic_similarity",
        "translation_search",
    ],
}
_LAZY = {name: module for module, names in _MODULES.items() for name in names}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'services.embedding' has no attribute {name!r}")


__all__ = sorted(_LAZY)
