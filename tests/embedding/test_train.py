"""GCN + TransE training: reproducible, learns, and the inductive encoder is exact."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import link_prediction
from services.embedding.train import GraphData, TrainedEmbedding, encode_subgraph, train

torch.set_num_threads(1)


def ring_graph(n: int = 24) -> GraphData:
    """Two relations on a ring: NEXT i -> i+1 and SKIP i -> i+2, labels alternate."""
    triples = [(i, 0, (i + 1) % n) for i in range(n)] + [(i, 1, (i + 2) % n) for i in range(n)]
    return GraphData(
        node_ids=[f"n{i:02d}" for i in range(n)],
        labels=["Task" if i % 2 else "Resource" for i in range(n)],
        texts=[f"node {i}" for i in range(n)],
        numerics=[{"order": float(i)} for i in range(n)],
        relations=["NEXT", "SKIP"],
        triples=np.array(triples, dtype=np.int64),
    )


def test_same_seed_same_embeddings_other_seed_differs() -> None:
    config = EmbeddingConfig(epochs=5, seed=3)
    a, b = train(ring_graph(), config), train(ring_graph(), config)
    assert np.array_equal(a.embeddings, b.embeddings)
    c = train(ring_graph(), EmbeddingConfig(epochs=5, seed=4))
    assert not np.allclose(a.embeddings, c.embeddings)
    assert np.allclose(np.linalg.norm(a.embeddings, axis=1), 1.0, atol=1e-5)


def test_training_reduces_loss_and_ranks_true_edges_well() -> None:
    data = ring_graph()
    trained = train(data, EmbeddingConfig(epochs=150, seed=0))
    assert trained.losses[-1] < 0.5 * trained.losses[0]
    metrics = link_prediction(trained.embeddings, trained.relation_vectors, data.triples, data.triples)
    assert metrics["mrr"] > 0.3  # random ranking over 24 nodes gives about 0.16


def _full_encode(trained: TrainedEmbedding, data: GraphData) -> np.ndarray:
    edges = [(int(h), data.relations[r], int(t)) for h, r, t in data.triples]
    return encode_subgraph(
        trained, labels=data.labels, texts=data.texts, numerics=data.numerics, node_ids=data.node_ids, edges=edges
    )


@pytest.mark.parametrize("encoder", ["compgcn", "gcn"])
def test_encode_subgraph_on_the_whole_graph_reproduces_training_output(encoder: str) -> None:
    data = ring_graph()
    trained = train(data, EmbeddingConfig(epochs=3, seed=1, encoder=encoder))  # type: ignore[arg-type]
    assert np.allclose(_full_encode(trained, data), trained.embeddings, atol=1e-5)


@pytest.mark.parametrize("encoder", ["compgcn", "gcn"])
def test_ego_subgraph_with_degree_padding_is_exact_for_its_center(encoder: str) -> None:
    """A 2-layer encoder's output at the center needs the 1-hop ring's full edges and only
    the degrees of the 2-hop ring, which the weighted self-loops carry."""
    data = ring_graph()
    trained = train(data, EmbeddingConfig(epochs=3, seed=1, encoder=encoder))  # type: ignore[arg-type]
    center = 5
    typed = [(int(h), data.relations[r], int(t)) for h, r, t in data.triples]
    undirected = [(h, t) for h, _, t in typed]
    neighbours = {center} | {t for h, t in undirected if h == center} | {h for h, t in undirected if t == center}
    inner_edges = sorted({(h, r, t) for h, r, t in typed if h in neighbours or t in neighbours})
    nodes = sorted({n for h, _, t in inner_edges for n in (h, t)})
    pos = {n: i for i, n in enumerate(nodes)}
    degree = np.bincount(np.array(undirected).ravel(), minlength=data.num_nodes)
    seen = np.bincount(np.array([(pos[h], pos[t]) for h, _, t in inner_edges]).ravel(), minlength=len(nodes))
    loops = [(pos[n], 1.0 + degree[n] - seen[pos[n]]) for n in nodes if degree[n] > seen[pos[n]]]
    assert loops  # the outer ring really is cut
    kwargs = {
        "labels": [data.labels[n] for n in nodes],
        "texts": [data.texts[n] for n in nodes],
        "numerics": [data.numerics[n] for n in nodes],
        "node_ids": [data.node_ids[n] for n in nodes],
        "edges": [(pos[h], r, pos[t]) for h, r, t in inner_edges],
    }
    padded = encode_subgraph(trained, self_loops=loops, **kwargs)  # type: ignore[arg-type]
    assert np.allclose(padded[pos[center]], trained.embeddings[center], atol=1e-5)
    unpadded = encode_subgraph(trained, **kwargs)  # type: ignore[arg-type]
    assert not np.allclose(unpadded[pos[center]], trained.embeddings[center], atol=1e-4)


def test_unseen_node_is_embedded_from_features_without_its_free_vector() -> None:
    data = ring_graph()
    trained = train(data, EmbeddingConfig(epochs=30, seed=0))
    args = {"labels": ["Task"], "texts": ["node 7"], "numerics": [{"order": 7.0}], "edges": []}
    known = encode_subgraph(trained, node_ids=["n07"], **args)  # type: ignore[arg-type]
    unseen = encode_subgraph(trained, node_ids=[None], **args)  # type: ignore[arg-type]
    assert unseen.shape == (1, trained.config.dim) and np.isfinite(unseen).all()
    assert not np.allclose(known, unseen)
