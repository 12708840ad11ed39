"""Eq. 5 PageRank, Eq. 6 Louvain and Dijkstra on igraph and networkx agree."""

from __future__ import annotations

import math

import pytest

from services.decomposition.analytics import EdgeList, dijkstra, louvain, pagerank, structural_distance


def two_cliques() -> EdgeList:
    rows = []
    for base in (0, 10):
        nodes = [f"n{base + i}" for i in range(4)]
        rows += [{"s": a, "t": b, "w": 1.0} for i, a in enumerate(nodes) for b in nodes[i + 1 :]]
    rows.append({"s": "n0", "t": "n10", "w": 3.0})
    rows.append({"s": "n1", "t": "n11", "w": 1.0, "type": "CONFLICTS_WITH"})  # not structural
    return EdgeList.from_rows(rows, ["lonely"])


def eq5(graph: EdgeList, d: float, iterations: int = 200) -> dict[str, float]:
    """Eq. 5 iterated by hand: Pr(t_i) = (1 - d) + d * sum_j Pr(t_j) / C(t_j)."""
    n = len(graph.ids)
    neighbours: list[list[int]] = [[] for _ in range(n)]
    for a, b in graph.edges:
        neighbours[a].append(b)
        neighbours[b].append(a)
    pr = [1.0] * n
    for _ in range(iterations):
        new = []
        for i in range(n):
            inflow = sum(pr[j] / len(neighbours[j]) for j in neighbours[i])
            new.append((1 - d) + d * inflow)
        # dangling nodes (no edges) spread evenly, as both libraries do
        dangling = sum(pr[i] for i in range(n) if not neighbours[i])
        pr = [v + d * dangling / n for v in new]
    total = sum(pr)
    return {graph.ids[i]: pr[i] / total for i in range(n)}


@pytest.mark.parametrize("backend", ["igraph", "networkx"])
def test_pagerank_is_eq5_normalised(backend: str) -> None:
    graph = two_cliques()
    expected = eq5(graph, 0.85)
    got = pagerank(graph, 0.85, backend)  # type: ignore[arg-type]
    for node_id, value in expected.items():
        assert got[node_id] == pytest.approx(value, rel=1e-3)
    assert got["n0"] > got["n2"]  # the bridge end is the most important
    assert sum(got.values()) == pytest.approx(1.0)


@pytest.mark.parametrize("backend", ["igraph", "networkx"])
def test_louvain_separates_the_cliques(backend: str) -> None:
    communities = louvain(two_cliques(), backend)  # type: ignore[arg-type]
    assert len({communities[f"n{i}"] for i in range(4)}) == 1
    assert len({communities[f"n{10 + i}"] for i in range(4)}) == 1
    assert communities["n0"] != communities["n10"]


@pytest.mark.parametrize("backend", ["igraph", "networkx"])
def test_dijkstra_weighted_and_skips_conflict_edges(backend: str) -> None:
    d = dijkstra(two_cliques(), ["n1", "n2"], ["n11", "lonely", "absent"], backend)  # type: ignore[arg-type]
    assert d[("n1", "n11")] == pytest.approx(1 + 3 + 1)  # not the 1-weight CONFLICTS_WITH edge
    assert math.isinf(d[("n2", "lonely")]) and math.isinf(d[("n1", "absent")])
    assert structural_distance(2.0, 2.0) == 0.5
    assert structural_distance(math.inf, 2.0) == 1.0
