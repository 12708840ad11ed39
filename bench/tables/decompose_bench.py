"""Docs table: latency of /v1/decompose and /v1/configure, and the analytics choice."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table

TARGET_P50_MS = 50.0


def _latency_rows(data: dict) -> list[list[str]]:  # type: ignore[type-arg]
    rows = []
    p = data["parameters"]
    command = (
        f"`.venv/bin/python bench/bench_decompose.py --requests {p['requests']} --warmup {p['warmup']}"
        + (f" --cells {p['cells']}" if p["cells"] != 2000 else "")
        + "`"
    )
    for name, graph in data["graphs"].items():
        size = f"{graph['nodes']:,} nodes, {graph['edges']:,} edges"
        base = graph["latency"].get("GET /v1/nodes/{id} (baseline)", {}).get("p50_ms")
        for endpoint, lat in graph["latency"].items():
            target = ""
            if base and "baseline" not in endpoint:
                target = f"{lat['p50_ms'] / base:.1f}x the baseline's p50"
            if name == "100k" and "baseline" not in endpoint:
                met = "met" if lat["p50_ms"] <= TARGET_P50_MS else "**missed**"
                target = f"p50 ≤ {TARGET_P50_MS:.0f} ms: {met}; " + target
            label = endpoint if endpoint.startswith("GET") else f"POST {endpoint}"
            where = f"`{label}`, {name} IKG ({size}), load avg {graph['loadavg_before'][0]}"
            measured = f"p50 **{lat['p50_ms']} ms**, p99 {lat['p99_ms']} ms"
            rows.append([where, measured, target, command if not rows else "same run"])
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
        ratio = f"{nx[key] / ig[key]:.1f}x" if ig[key] > 0 else "n/a (igraph under the 0.1 ms resolution)"
        rows.append([label, _ms(ig[key]), _ms(nx[key]), ratio])
    return rows


def _ms(seconds: float) -> str:
    return "< 0.1 ms" if seconds <= 0 else f"{seconds * 1000:.1f} ms"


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
