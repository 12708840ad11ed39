"""README table: latency of /v1/decompose and /v1/configure, and the analytics choice."""

from __future__ import annotations

from pathlib import Path

try:  # run as bench/readme_tables.py (bench/ on sys.path) or imported from the repo root
    from tables.common import load, table
except ImportError:
    from bench.tables.common import load, table

TARGET_P50_MS = 50.0


def _latency_rows(data: dict) -> list[list[str]]:  # type: ignore[type-arg]
    rows = []
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    for name, graph in data["graphs"].items():
        size = f"{graph['nodes']:,} nodes, {graph['edges']:,} edges"
        for endpoint, lat in graph["latency"].items():
            target = ""
            if name == "100k":
                met = "met" if lat["p50_ms"] <= TARGET_P50_MS else "**missed**"
                target = f"p50 ≤ {TARGET_P50_MS:.0f} ms: {met}"
            rows.append(
                [f"`POST {endpoint}`, {name} IKG ({size})", f"p50 **{lat['p50_ms']} ms**, p99 {lat['p99_ms']} ms",
                 target, command if not rows else "same run"]
            )  # fmt: skip
    return rows


def _analytics_rows(data: dict) -> list[list[str]]:  # type: ignore[type-arg]
    a = data["graphs"]["100k"]["analytics"]
    ig, nx = a["igraph"], a["networkx"]
    rows = []
    for key, label in (
        ("pagerank_s", "PageRank (Eq. 5), whole graph"),
        ("louvain_s", "Louvain (Eq. 6), whole graph"),
        ("dijkstra_whole_5x5_s", "Dijkstra (STR_D), 5 x 5 configuration pairs, whole graph"),
        ("dijkstra_local_s", f"Dijkstra on a request's neighbourhood ({a['local_edges']} edges)"),
        ("pagerank_local_s", "PageRank with a per-request d on that neighbourhood"),
        ("build_graph_s", "building the library's graph from the edge list"),
    ):
        ratio = nx[key] / ig[key] if ig[key] > 0 else float("inf")
        rows.append([label, f"{ig[key] * 1000:.1f} ms", f"{nx[key] * 1000:.1f} ms", f"{ratio:.1f}x"])
    return rows


def render(results_dir: Path) -> str:
    data = load(results_dir, "decompose")
    out = table(["Benchmark", "Measured", "Target", "Reproduce"], _latency_rows(data))
    a = data["graphs"]["100k"]["analytics"]
    out += (
        f"\nAnalytics on the 100k IKG ({a['nodes']:,} nodes, {a['edges']:,} edges), same process and run "
        f"(same top-10 PageRank: {a['same_top10_pagerank']}):\n\n"
    )
    out += table(["Computation", "igraph (chosen)", "networkx", "networkx / igraph"], _analytics_rows(data))
    return out
