"""The encoders on PyTorch Geometric: Eq. 1's normalisation, and the relation-aware layer's
fused sparse path against its per-edge messages."""

from __future__ import annotations

import subprocess
import sys

import torch

from services.embedding.config import EmbeddingConfig, EncoderName
from services.embedding.model import UNKNOWN_RELATION, CompGCNConv, GraphTransE, relational_graph

torch.set_num_threads(1)


def typed_edges() -> tuple[torch.Tensor, torch.Tensor]:
    """Six nodes, three relation types, a parallel edge and a self-referencing one."""
    edges = [(0, 0, 1), (1, 1, 2), (2, 0, 3), (3, 2, 0), (0, 0, 1), (4, 1, 4), (2, 2, 5)]
    index = torch.tensor([(h, t) for h, _, t in edges]).t().contiguous()
    return index, torch.tensor([r for _, r, _ in edges])


def dense_eq1(index: torch.Tensor, num_nodes: int) -> torch.Tensor:
    """D~^-1/2 (A + I) D~^-1/2 of Eq. 1 written out, A the undirected multigraph."""
    a = torch.eye(num_nodes)
    for h, t in index.t().tolist():
        a[h, t] += 1.0
        a[t, h] += 1.0
    inv = a.sum(dim=1).pow(-0.5)
    return inv.unsqueeze(1) * a * inv.unsqueeze(0)


def test_the_directions_together_are_eq1_normalised_adjacency() -> None:
    index, types = typed_edges()
    graph = relational_graph(index, types, 6, 3)
    total = torch.stack([part.to_dense() for part in graph.adjacency]).sum(dim=0)
    assert torch.allclose(total, dense_eq1(index, 6), atol=1e-6)
    assert torch.allclose(graph.plain.to_dense(), dense_eq1(index, 6), atol=1e-6)


def test_fused_sparse_layer_equals_its_per_edge_messages() -> None:
    torch.manual_seed(0)
    index, types = typed_edges()
    types[3] = UNKNOWN_RELATION  # an edge type the model never saw: no vector subtracted
    graph = relational_graph(index, types, 6, 3)
    conv = CompGCNConv(8, 5)
    x, relations = torch.randn(6, 8), torch.randn(2 * 3 + 1, 8)
    fused, next_relations = conv(x, relations, graph)
    assert torch.allclose(fused, conv.messages(x, relations, graph), atol=1e-5)
    assert next_relations.shape == (7, 5)


def test_relation_types_change_the_relation_aware_encoding_only() -> None:
    index, types = typed_edges()
    x = torch.randn(6, 12)
    swapped = types.clone()
    swapped[0] = 1
    cases: tuple[tuple[EncoderName, bool], ...] = (("compgcn", True), ("gcn", False))
    for encoder, differs in cases:
        torch.manual_seed(0)
        model = GraphTransE(12, 6, 3, EmbeddingConfig(encoder=encoder)).eval()
        with torch.no_grad():
            a = model.encode(x, relational_graph(index, types, 6, 3))
            b = model.encode(x, relational_graph(index, swapped, 6, 3))
        assert torch.allclose(a.norm(dim=1), torch.ones(6), atol=1e-5)
        assert (not torch.allclose(a, b, atol=1e-6)) is differs


def test_serving_and_cli_modules_do_not_import_pyg() -> None:
    """PyG costs a few CPU-seconds to import: only building, loading or running a model
    pays it, never the API's start-up, ``ikg --help`` or the modules that serve vectors."""
    modules = "services.api.app, services.cli.main, services.embedding.search, services.embedding.triples"
    code = f"import sys, {modules}; print('torch_geometric' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=600)
    assert done.stdout.strip() == "False"
