"""The graph encoder (Eq. 1, made relation-aware) with a TransE head (Eq. 2), on PyTorch Geometric.

Encoder. Eq. 1 of the paper propagates ``H^(l+1) = sigma(D~^-1/2 A~ D~^-1/2 H^(l) W^(l))``
over ``A~ = A + I``, blind to the edge type. The default encoder keeps that symmetric
normalisation, ``c_uv = 1 / sqrt(d~_u d~_v)`` over the edges taken in both directions plus a
self-loop (PyG's ``gcn_norm``), and makes the message relation-aware in the way of
CompGCN (Vashishth et al., ICLR 2020): a neighbour ``u`` reached over an edge of type
``r`` sends ``h_u - z_r``, the subtraction composition with a vector per relation, and
the messages get one weight matrix per edge direction::

    h_v' = sum_{dir in (forward, backward, self)} W_dir sum_{(u, r) in N_dir(v)} c_uv (h_u - z_r)
    z'   = z W_rel

``forward`` are the edges ``u -r-> v`` (composed with ``z_r``), ``backward`` the same edges
seen from their head (``z_{r^-1}``, a vector of its own), ``self`` the self-loop
(``z_self``). Since the composition is linear, each direction's sum is
``A_dir H - M_dir Z``: one sparse product over the nodes and one over the relations
(``M_dir[v, r]`` sums ``c_uv`` over v's ``r``-edges), then a single dense product with
the stacked ``W``. :class:`CompGCNConv` is a PyG ``MessagePassing`` layer with that fused
path (``message_and_aggregate``) and the per-edge ``message`` it equals.

``encoder="gcn"`` is Eq. 1 as written, with PyG's ``GCNConv`` over the same normalised
adjacency (the ablation the benchmarks compare with).

``H^(0)`` is a linear projection of the node features (label one-hot, text block,
numeric properties), plus an optional free vector per training node. Outputs are
L2-normalised, the entity-norm constraint of TransE; with unit targets
``||q - t||^2 = ||q||^2 + 1 - 2 q.t``, so the translation argmin over t is exactly a cosine
search for ``q = h + e_r`` and can use the Neo4j cosine vector index.

Head, Eq. 2: a vector ``e_r`` per relationship type, distance ``||h + e_r - t||_p``.

PyTorch Geometric is imported by this module only: importing it costs a few CPU-seconds
(``bench/bench_seed.py``), so the modules that merely describe or serve stored vectors do
not import this one at start-up, and the API imports it off its event loop.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property

import torch
import torch.nn.functional as F
from torch import nn
from torch_geometric.nn import GCNConv, MessagePassing
from torch_geometric.nn.conv.gcn_conv import gcn_norm
from torch_geometric.utils import spmm

from services.embedding.config import EmbeddingConfig

DIRECTIONS = ("forward", "backward", "self")
UNKNOWN_RELATION = -1
"""Edge type of an edge whose relationship type the model never saw: its messages are
propagated (it counts in the degree) without a relation vector to subtract."""


@dataclass(frozen=True)
class RelationalGraph:
    """Eq. 1's normalised adjacency of one graph, split by edge direction, built once.

    ``adjacency[d]`` is the (n, n) CSR matrix of direction ``d`` (row = receiving node,
    value ``c_uv``); their sum is ``D~^-1/2 (A + I) D~^-1/2``. ``relation_mass[d]`` is the
    (n, 2R + 1) CSR matrix ``M_d``: row v, column of the composition vector, the sum of
    ``c_uv`` over the messages v receives through it. The per-edge form (``edge_index``,
    ``edge_type``, ``edge_weight``, ``direction``) is kept for :meth:`CompGCNConv.messages`."""

    num_nodes: int
    num_relations: int
    adjacency: tuple[torch.Tensor, torch.Tensor, torch.Tensor]
    relation_mass: tuple[torch.Tensor, torch.Tensor, torch.Tensor]
    edge_index: torch.Tensor
    edge_type: torch.Tensor
    edge_weight: torch.Tensor
    direction: torch.Tensor

    @cached_property
    def plain(self) -> torch.Tensor:
        """The relation-blind ``D~^-1/2 (A + I) D~^-1/2`` of Eq. 1 (for ``GCNConv``)."""
        index = self.edge_index.flip(0)  # row = receiving node
        return sparse_matrix(index, self.edge_weight, (self.num_nodes, self.num_nodes))


def relational_graph(
    edge_index: torch.Tensor,
    edge_type: torch.Tensor,
    num_nodes: int,
    num_relations: int,
    *,
    loop_weight: torch.Tensor | None = None,
) -> RelationalGraph:
    """The :class:`RelationalGraph` of the directed typed edges ``edge_index[0] -r-> edge_index[1]``.

    Every edge is propagated both ways (forward with ``z_r``, backward with ``z_{r^-1}``)
    and every node gets one self-loop of weight ``loop_weight[v]`` (1 by default): how a
    subgraph cut at its border carries a node's true degree (``encode_subgraph``). The
    coefficients are PyG's ``gcn_norm`` over that undirected list, i.e. Eq. 1's
    ``D~^-1/2 A~ D~^-1/2``."""
    head, tail = edge_index[0], edge_index[1]
    loops = torch.arange(num_nodes)
    weights = torch.ones(num_nodes) if loop_weight is None else loop_weight.to(torch.float32)
    source = torch.cat([head, tail, loops])
    target = torch.cat([tail, head, loops])
    known = edge_type >= 0
    relation = torch.cat(
        [
            torch.where(known, edge_type, UNKNOWN_RELATION),
            torch.where(known, edge_type + num_relations, UNKNOWN_RELATION),
            torch.full((num_nodes,), 2 * num_relations, dtype=torch.long),
        ]
    )
    direction = torch.cat(
        [torch.zeros_like(head), torch.ones_like(head), torch.full((num_nodes,), 2, dtype=torch.long)]
    )
    ones = torch.ones(head.shape[0] * 2)
    index, weight = gcn_norm(torch.stack([source, target]), torch.cat([ones, weights]), num_nodes, add_self_loops=False)
    shape = (num_nodes, num_nodes)
    mass_shape = (num_nodes, 2 * num_relations + 1)
    adjacency, mass = [], []
    for d in range(len(DIRECTIONS)):
        mask = direction == d
        adjacency.append(sparse_matrix(index[:, mask].flip(0), weight[mask], shape))
        typed = mask & (relation >= 0)
        mass.append(sparse_matrix(torch.stack([index[1, typed], relation[typed]]), weight[typed], mass_shape))
    return RelationalGraph(
        num_nodes=num_nodes,
        num_relations=num_relations,
        adjacency=(adjacency[0], adjacency[1], adjacency[2]),
        relation_mass=(mass[0], mass[1], mass[2]),
        edge_index=index,
        edge_type=relation,
        edge_weight=weight,
        direction=direction,
    )


def sparse_matrix(index: torch.Tensor, values: torch.Tensor, shape: tuple[int, int]) -> torch.Tensor:
    """CSR matrix with ``values`` at ``index`` (row, column); duplicates are summed, as
    message passing over a multigraph sums parallel edges."""
    coo = torch.sparse_coo_tensor(index, values, shape, check_invariants=False).coalesce()
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Sparse CSR tensor support is in beta")
        return coo.to_sparse_csr()


class CompGCNConv(MessagePassing):  # type: ignore[misc]  # PyG ships no type information
    """One relation-aware propagation (the module docstring's ``h_v'`` and ``z'``)."""

    def __init__(self, in_dim: int, out_dim: int) -> None:
        super().__init__(aggr="add")
        self.weight = nn.Parameter(torch.empty(len(DIRECTIONS), in_dim, out_dim))
        self.relation_weight = nn.Parameter(torch.empty(in_dim, out_dim))
        self.bias = nn.Parameter(torch.zeros(out_dim))
        for matrix in (*self.weight, self.relation_weight):
            nn.init.xavier_uniform_(matrix)

    def forward(
        self, x: torch.Tensor, relations: torch.Tensor, graph: RelationalGraph
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Node and relation representations of the next layer (fused sparse path)."""
        unused = torch.zeros(0)
        sums = [
            self._direction(adjacency, x, relations, mass, unused, unused, graph.num_nodes)
            for adjacency, mass in zip(graph.adjacency, graph.relation_mass, strict=True)
        ]
        return self._combine(sums), relations @ self.relation_weight

    def _direction(
        self,
        edge_index: torch.Tensor,
        x: torch.Tensor,
        relations: torch.Tensor,
        mass: torch.Tensor,
        edge_type: torch.Tensor,
        edge_weight: torch.Tensor,
        num_nodes: int,
    ) -> torch.Tensor:
        """One direction's sum. PyG compiles ``propagate`` from its one call site, so both
        paths share it: a sparse ``edge_index`` takes ``message_and_aggregate`` (``mass``),
        an edge list ``message`` (``edge_type``, ``edge_weight``)."""
        out: torch.Tensor = self.propagate(
            edge_index,
            x=x,
            relations=relations,
            mass=mass,
            edge_type=edge_type,
            edge_weight=edge_weight,
            size=(num_nodes, num_nodes),
        )
        return out

    def message_and_aggregate(  # type: ignore[override]
        self, edge_index: torch.Tensor, x: torch.Tensor, relations: torch.Tensor, mass: torch.Tensor
    ) -> torch.Tensor:
        """``A_dir H - M_dir Z``: the sum of ``c_uv (h_u - z_r)`` over a direction's edges."""
        out: torch.Tensor = spmm(edge_index, x) - spmm(mass, relations)
        return out

    def message(  # type: ignore[override]
        self, x_j: torch.Tensor, relations: torch.Tensor, edge_type: torch.Tensor, edge_weight: torch.Tensor
    ) -> torch.Tensor:
        """One edge's message ``c_uv (h_u - z_r)`` (no vector for an unknown relation)."""
        composed = relations.index_select(0, edge_type.clamp(min=0)) * (edge_type >= 0).unsqueeze(1)
        return edge_weight.unsqueeze(1) * (x_j - composed)

    def messages(self, x: torch.Tensor, relations: torch.Tensor, graph: RelationalGraph) -> torch.Tensor:
        """The same layer from per-edge messages (gather, compose, scatter): what the
        fused path computes, and the reference the tests hold it to."""
        unused = torch.zeros(0)
        sums = []
        for d in range(len(DIRECTIONS)):
            mask = graph.direction == d
            index, types, weights = graph.edge_index[:, mask], graph.edge_type[mask], graph.edge_weight[mask]
            sums.append(self._direction(index, x, relations, unused, types, weights, graph.num_nodes))
        return self._combine(sums)

    def _combine(self, sums: list[torch.Tensor]) -> torch.Tensor:
        stacked = self.weight.reshape(-1, self.weight.shape[-1])
        return torch.cat(sums, dim=1) @ stacked + self.bias


class GraphTransE(nn.Module):
    """Encoder (``config.encoder``) + TransE head; see the module docstring."""

    def __init__(self, in_dim: int, num_nodes: int, num_relations: int, config: EmbeddingConfig) -> None:
        super().__init__()
        self.config = config
        self.num_relations = max(num_relations, 1)
        self.project = nn.Linear(in_dim, config.hidden)
        self.node_vectors = nn.Embedding(num_nodes, config.hidden) if config.id_embedding and num_nodes else None
        if self.node_vectors is not None:
            nn.init.normal_(self.node_vectors.weight, std=0.1)
        widths = [config.hidden] * config.layers + [config.dim]
        self.convs = nn.ModuleList(
            CompGCNConv(widths[i], widths[i + 1])
            if config.encoder == "compgcn"
            else GCNConv(widths[i], widths[i + 1], normalize=False)
            for i in range(config.layers)
        )
        self.composition = (
            nn.Parameter(torch.empty(2 * self.num_relations + 1, config.hidden).normal_(std=0.1))
            if config.encoder == "compgcn"
            else None
        )
        self.skip = nn.Linear(config.hidden, config.dim, bias=False) if config.residual else None
        self.relations = nn.Embedding(self.num_relations, config.dim)
        nn.init.uniform_(self.relations.weight, -6.0 / config.dim**0.5, 6.0 / config.dim**0.5)

    def inputs(self, x: torch.Tensor, node_index: torch.Tensor | None = None, id_dropout: float = 0.0) -> torch.Tensor:
        """``H^(0)``: projected features plus each known node's free vector (hidden for a
        share ``id_dropout`` of the nodes while training)."""
        h: torch.Tensor = self.project(x)
        if self.node_vectors is not None and node_index is not None:
            known = node_index >= 0
            if id_dropout > 0.0 and self.training:
                known = known & (torch.rand(known.shape[0]) >= id_dropout)
            ids = node_index.clamp(min=0)
            h = h + self.node_vectors(ids) * known.unsqueeze(1).to(h.dtype)
        return h

    def encode(
        self,
        x: torch.Tensor,
        graph: RelationalGraph,
        node_index: torch.Tensor | None = None,
        id_dropout: float = 0.0,
    ) -> torch.Tensor:
        """Unit-norm entity embeddings of the nodes of ``x`` over ``graph``.

        ``node_index[i]`` is the training index of row ``i`` (its free vector), or -1 for
        a node the model never saw (features and neighbours only)."""
        h0 = self.inputs(x, node_index, id_dropout)
        h, relations = h0, self.composition
        plain = graph.plain if relations is None else None
        for i, conv in enumerate(self.convs):
            if relations is None:
                h = conv(h, plain)
            else:
                h, relations = conv(h, relations, graph)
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
