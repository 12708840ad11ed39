"""Graph analytics of Conflict and Fusion: Dijkstra (STR_D, Eq. 4), PageRank (Eq. 5) and
Louvain communities (Eq. 6), on igraph's C core or networkx.

igraph is the default: ``bench/bench_decompose_analytics.py`` times both on the same
graphs in the same run and igraph is the faster one (docs/decomposition.md). The whole-graph
results are cached on the nodes as ``pagerank`` and ``community`` by :func:`refresh`
(``ikg decompose refresh``); per-request PageRank with another damping ``d`` and every
Dijkstra distance run on the bounded neighbourhood of the candidate configurations.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

from services.graph.client import GraphClient

if TYPE_CHECKING:  # imported where used: the API should not pay for them at start-up
    import igraph as ig
    import networkx as nx

Backend = Literal["igraph", "networkx"]
DEFAULT_BACKEND: Backend = "igraph"
WRITE_BATCH = 5_000
LOUVAIN_SEED = 0
NO_STRUCTURAL_EDGE = frozenset({"CONFLICTS_WITH"})
"""A recorded conflict asserts incompatibility, not closeness: Dijkstra does not walk it."""


@dataclass
class EdgeList:
    """An undirected weighted graph over string node ids (the IKG's ``id``)."""

    ids: list[str] = field(default_factory=list)
    index: dict[str, int] = field(default_factory=dict)
    edges: list[tuple[int, int]] = field(default_factory=list)
    weights: list[float] = field(default_factory=list)

    def node(self, node_id: str) -> int:
        i = self.index.get(node_id)
        if i is None:
            i = self.index[node_id] = len(self.ids)
            self.ids.append(node_id)
        return i

    def add(self, source: str, target: str, weight: float) -> None:
        if source == target:
            return
        self.edges.append((self.node(source), self.node(target)))
        self.weights.append(max(float(weight), 1e-6))

    @classmethod
    def from_rows(cls, rows: Sequence[dict[str, object]], nodes: Sequence[str] = ()) -> EdgeList:
        graph = cls()
        for node_id in nodes:
            graph.node(node_id)
        for row in rows:
            if row.get("type") in NO_STRUCTURAL_EDGE:
                continue
            graph.add(str(row["s"]), str(row["t"]), float(row.get("w") or 1.0))  # type: ignore[arg-type]
        return graph

    def degree_weighted(self) -> EdgeList:
        """The same graph with each cost multiplied by ln(1 + the larger end degree): a path
        through a hub (the resource every configuration uses) is long, a path through a
        shared, specific node (a constraint two configurations have) is short."""
        degree = [0] * len(self.ids)
        for a, b in self.edges:
            degree[a] += 1
            degree[b] += 1
        out = EdgeList(ids=list(self.ids), index=dict(self.index), edges=list(self.edges))
        out.weights = [
            w * math.log1p(max(degree[a], degree[b])) for (a, b), w in zip(self.edges, self.weights, strict=True)
        ]
        return out

    def to_igraph(self) -> ig.Graph:
        import igraph as ig

        g = ig.Graph(n=len(self.ids), edges=self.edges, directed=False)
        g.es["weight"] = self.weights
        g.es["strength"] = [1.0 / w for w in self.weights]
        return g

    def to_networkx(self) -> nx.Graph:
        """Parallel edges collapse: the cheapest cost, and strengths added up."""
        import networkx as nx

        g = nx.Graph()
        g.add_nodes_from(range(len(self.ids)))
        for (a, b), w in zip(self.edges, self.weights, strict=True):
            if g.has_edge(a, b):
                g[a][b]["weight"] = min(g[a][b]["weight"], w)
                g[a][b]["strength"] += 1.0 / w
            else:
                g.add_edge(a, b, weight=w, strength=1.0 / w)
        return g


def pagerank(graph: EdgeList, damping: float, backend: Backend = DEFAULT_BACKEND) -> dict[str, float]:
    """Eq. 5, Pr(t_i) = (1 - d) + d * sum_j Pr(t_j) / C(t_j), iterated to convergence.

    Both libraries return the normalised form (values sum to 1, i.e. Eq. 5 divided by N);
    the ranking, which is all Fusion uses, is the same. Unweighted, as in Eq. 5.
    """
    if not graph.ids:
        return {}
    if backend == "igraph":
        scores = graph.to_igraph().pagerank(damping=damping, directed=False)
    else:
        import networkx as nx

        ranks = nx.pagerank(graph.to_networkx(), alpha=damping, weight=None, tol=1e-10)
        scores = [ranks[i] for i in range(len(graph.ids))]
    return {node_id: float(s) for node_id, s in zip(graph.ids, scores, strict=True)}


def louvain(graph: EdgeList, backend: Backend = DEFAULT_BACKEND) -> dict[str, int]:
    """Communities by Louvain's modularity gain (Eq. 6); seeded.

    An IKG edge ``weight`` is a structural *cost* (what STR_D adds up), so the edge
    weight of Eq. 6 is its inverse, the strength of the tie."""
    if not graph.ids:
        return {}
    if backend == "igraph":
        import random

        import igraph as ig

        random.seed(LOUVAIN_SEED)  # igraph draws from Python's RNG
        ig.set_random_number_generator(random)
        membership = graph.to_igraph().community_multilevel(weights="strength").membership
    else:
        import networkx as nx

        communities = nx.community.louvain_communities(graph.to_networkx(), weight="strength", seed=LOUVAIN_SEED)
        membership = [0] * len(graph.ids)
        for c, members in enumerate(communities):
            for i in members:
                membership[i] = c
    return {node_id: int(c) for node_id, c in zip(graph.ids, membership, strict=True)}


def dijkstra(
    graph: EdgeList, sources: Sequence[str], targets: Sequence[str], backend: Backend = DEFAULT_BACKEND
) -> dict[tuple[str, str], float]:
    """Weighted shortest-path distance between every source and target (inf if apart)."""
    src = [graph.index[s] for s in sources if s in graph.index]
    dst = [graph.index[t] for t in targets if t in graph.index]
    out: dict[tuple[str, str], float] = {(s, t): math.inf for s in sources for t in targets}
    if not src or not dst:
        return out
    if backend == "igraph":
        matrix = graph.to_igraph().distances(source=src, target=dst, weights="weight")
        for i, s in enumerate(src):
            for j, t in enumerate(dst):
                out[(graph.ids[s], graph.ids[t])] = float(matrix[i][j])
    else:
        import networkx as nx

        g = graph.to_networkx()
        for s in src:
            lengths = nx.single_source_dijkstra_path_length(g, s, weight="weight")
            for t in dst:
                out[(graph.ids[s], graph.ids[t])] = float(lengths.get(t, math.inf))
    return out


def structural_distance(d: float, scale: float) -> float:
    """STR_D in [0, 1]: the Dijkstra distance d mapped as d / (d + scale); 1 when unconnected."""
    return 1.0 if math.isinf(d) else d / (d + scale)


async def load_graph(client: GraphClient) -> EdgeList:
    """The whole IKG as an undirected weighted edge list, read page by page
    (``IKG_DECOMPOSITION_PAGE_SIZE`` nodes and their outgoing edges per read)."""
    page_size = client.settings.decomposition_page_size
    ids: list[str] = []
    edges: list[dict[str, Any]] = []
    after: str | None = None
    while True:
        rows = await client.read_named("decomposition/analytics_nodes", after=after, limit=page_size)
        page = [str(r["id"]) for r in rows]
        if page:
            edges.extend(await client.read_named("decomposition/analytics_edges", ids=page))
            ids.extend(page)
            after = page[-1]
        if len(page) < page_size:
            return EdgeList.from_rows(edges, ids)


@dataclass
class RefreshReport:
    nodes: int
    edges: int
    communities: int
    backend: Backend
    seconds: dict[str, float]


async def refresh(client: GraphClient, *, damping: float, backend: Backend = DEFAULT_BACKEND) -> RefreshReport:
    """Recompute PageRank and Louvain on the whole IKG and cache them on the nodes."""
    t0 = time.perf_counter()
    graph = await load_graph(client)
    t1 = time.perf_counter()
    ranks = pagerank(graph, damping, backend)
    t2 = time.perf_counter()
    communities = louvain(graph, backend)
    t3 = time.perf_counter()
    rows = [{"id": i, "pagerank": ranks[i], "community": communities[i]} for i in graph.ids]
    for start in range(0, len(rows), WRITE_BATCH):
        batch = rows[start : start + WRITE_BATCH]

        async def work(tx: object, batch: list[dict[str, object]] = batch) -> None:
            result = await tx.run(client.queries.get("decomposition/write_analytics"), rows=batch)  # type: ignore[attr-defined]
            await result.consume()

        await client.write(work)
    t4 = time.perf_counter()
    return RefreshReport(
        nodes=len(graph.ids),
        edges=len(graph.edges),
        communities=len(set(communities.values())),
        backend=backend,
        seconds={
            "load": round(t1 - t0, 4),
            "pagerank": round(t2 - t1, 4),
            "louvain": round(t3 - t2, 4),
            "write": round(t4 - t3, 4),
        },
    )
