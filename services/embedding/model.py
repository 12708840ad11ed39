"""The GCN encoder (Eq. 1) with a TransE head (Eq. 2).

Encoder, Eq. 1 of the paper::

    H^(l+1) = sigma( D~^(-1/2) A~ D~^(-1/2) H^(l) W^(l) ),   A~ = A + I

over the IKG's edges taken in both directions. The normalised adjacency is built once
per graph (:func:`normalised_adjacency`) as a sparse CSR matrix, so each layer is one
dense product and one sparse-dense product, in plain torch: no graph library is imported
on the serving or seeding path. ``H^(0)`` is a linear projection of the node features
(label one-hot, text block, numeric properties), plus an optional free vector per
training node. Outputs are L2-normalised, the entity-norm constraint of TransE; with
unit targets ``||q - t||^2 = ||q||^2 + 1 - 2 q.t``, so the translation argmin over t is
exactly a cosine search for ``q = h + e_r`` and can use the Neo4j cosine vector index.

Head, Eq. 2: a vector ``e_r`` per relationship type, distance ``||h + e_r - t||_p``.
"""

from __future__ import annotations

import warnings

import torch
import torch.nn.functional as F
from torch import nn

from services.embedding.config import EmbeddingConfig


class GCNLayer(nn.Module):
    """One propagation of Eq. 1 before the non-linearity: ``A_hat (H W) + b``, with
    ``A_hat`` the precomputed :func:`normalised_adjacency`. Glorot-initialised ``W``, zero
    bias added after the propagation (as in Kipf and Welling's GCN)."""

    def __init__(self, in_dim: int, out_dim: int) -> None:
        super().__init__()
        self.weight = nn.Parameter(torch.empty(in_dim, out_dim))
        self.bias = nn.Parameter(torch.zeros(out_dim))
        nn.init.xavier_uniform_(self.weight)

    def forward(self, h: torch.Tensor, propagation: torch.Tensor) -> torch.Tensor:
        return propagation @ (h @ self.weight) + self.bias


class GCNTransE(nn.Module):
    def __init__(self, in_dim: int, num_nodes: int, num_relations: int, config: EmbeddingConfig) -> None:
        super().__init__()
        self.config = config
        self.project = nn.Linear(in_dim, config.hidden)
        self.node_vectors = nn.Embedding(num_nodes, config.hidden) if config.id_embedding and num_nodes else None
        if self.node_vectors is not None:
            nn.init.normal_(self.node_vectors.weight, std=0.1)
        widths = [config.hidden] * config.layers + [config.dim]
        self.convs = nn.ModuleList(GCNLayer(widths[i], widths[i + 1]) for i in range(config.layers))
        self.skip = nn.Linear(config.hidden, config.dim, bias=False) if config.residual else None
        self.relations = nn.Embedding(max(num_relations, 1), config.dim)
        nn.init.uniform_(self.relations.weight, -6.0 / config.dim**0.5, 6.0 / config.dim**0.5)

    def encode(
        self,
        x: torch.Tensor,
        edge_index: torch.Tensor,
        node_index: torch.Tensor | None = None,
        id_dropout: float = 0.0,
        edge_weight: torch.Tensor | None = None,
        propagation: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """Unit-norm entity embeddings for the nodes of ``x``.

        ``node_index[i]`` is the training index of row ``i`` (its free vector), or -1 for
        a node the model never saw (features and neighbours only). ``edge_weight`` (1 per
        edge by default) lets a subgraph carry each boundary node's true degree.
        ``propagation`` is a precomputed :func:`normalised_adjacency` of the same graph."""
        if propagation is None:
            propagation = normalised_adjacency(edge_index, edge_weight, x.shape[0])
        h = self.project(x)
        if self.node_vectors is not None and node_index is not None:
            known = node_index >= 0
            if id_dropout > 0.0 and self.training:
                known = known & (torch.rand(known.shape[0]) >= id_dropout)
            ids = node_index.clamp(min=0)
            h = h + self.node_vectors(ids) * known.unsqueeze(1).to(h.dtype)
        h0 = h
        for i, conv in enumerate(self.convs):
            h = conv(h, propagation)
            if i < len(self.convs) - 1:
                h = F.relu(h)
        if self.skip is not None:
            h = h + self.skip(h0)
        return F.normalize(h, p=2.0, dim=-1)

    def distance(self, head: torch.Tensor, rel: torch.Tensor, tail: torch.Tensor) -> torch.Tensor:
        """||h + e_r - t||_p for aligned rows (Eq. 2)."""
        distance: torch.Tensor = torch.linalg.vector_norm(
            head + self.relations(rel) - tail, ord=self.config.p_norm, dim=-1
        )
        return distance


def undirected(edge_index: torch.Tensor) -> torch.Tensor:
    """Both directions of every edge: GCN propagation ignores edge direction (Eq. 1's A)."""
    return torch.cat([edge_index, edge_index.flip(0)], dim=1)


def normalised_adjacency(edge_index: torch.Tensor, edge_weight: torch.Tensor | None, num_nodes: int) -> torch.Tensor:
    """D~^-1/2 (A + I) D~^-1/2 of Eq. 1 as a sparse CSR matrix.

    A node that already has a self-loop keeps its weight (how a cut subgraph carries a
    border node's true degree, see ``encode_subgraph``); every other node gets a unit one.
    Row i of the matrix aggregates the messages into node i. As a matrix, each layer is
    one sparse-dense product instead of per-edge messages gathered and scattered: about
    5x faster at 100k edges (``bench/bench_embedding_scale.py``)."""
    row, col = edge_index[0], edge_index[1]
    weight = edge_weight if edge_weight is not None else torch.ones(row.shape[0])
    has_loop = torch.zeros(num_nodes, dtype=torch.bool)
    has_loop[row[row == col]] = True
    missing = torch.nonzero(~has_loop).flatten()
    row, col = torch.cat([row, missing]), torch.cat([col, missing])
    weight = torch.cat([weight.to(torch.float32), torch.ones(missing.shape[0])])
    degree = torch.zeros(num_nodes).index_add_(0, col, weight)
    inv_sqrt = degree.pow(-0.5).masked_fill(degree == 0, 0.0)
    return sparse_matrix(torch.stack([col, row]), inv_sqrt[row] * weight * inv_sqrt[col], num_nodes)


def identity_adjacency(num_nodes: int) -> torch.Tensor:
    """Every node alone with its unit self-loop: the encoder's features-only view."""
    loops = torch.arange(num_nodes)
    return sparse_matrix(torch.stack([loops, loops]), torch.ones(num_nodes), num_nodes)


def sparse_matrix(index: torch.Tensor, values: torch.Tensor, num_nodes: int) -> torch.Tensor:
    """(n, n) CSR matrix with ``values`` at ``index``; duplicate entries are summed, as
    message passing over a multigraph sums parallel edges."""
    coo = torch.sparse_coo_tensor(index, values, (num_nodes, num_nodes), check_invariants=False).coalesce()
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Sparse CSR tensor support is in beta")
        return coo.to_sparse_csr()
