"""Docs table: latency of /v1/decompose and /v1/configure, and the analytics choice."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table

TARGET_P50_MS = 50.0
TARGET_P99_MS = 150.0
"""Decompose and configure at 100k nodes with the semantic steps on."""
REUSE_TARGET_P50_MS = 20.0
"""The reuse answer to the paper's example at 100k nodes."""
BASELINE = "GET /v1/nodes/{id} (baseline)"
METHODS_LABEL = {"rules": "semantic steps off (rules)", "rules+semantic+maxprob": "semantic steps on"}


def _command(p: dict) -> str:  # type: ignore[type-arg]
    return (
        f"`.venv/bin/python bench/bench_decompose.py --requests {p['requests']} --warmup {p['warmup']}"
        + (f" --cells {p['cells']}" if p["cells"] != 2000 else "")
        + (f" --epochs {p['epochs']}" if not p.get("epochs_default", True) else "")
        + "`"
    )


def _target(graph_name: str, methods: str, endpoint: str, lat: dict, base: float | None) -> str:  # type: ignore[type-arg]
    if endpoint == BASELINE:
        return ""
    ratio = f"{lat['p50_ms'] / base:.1f}x the baseline's p50" if base else ""
    if graph_name != "100k":
        return ratio
    if "reuse" in endpoint:
        met = lat["p50_ms"] <= REUSE_TARGET_P50_MS
        return f"p50 ≤ {REUSE_TARGET_P50_MS:.0f} ms: {'met' if met else '**missed**'}; {ratio}"
    if "semantic" not in methods:
        return ratio
    met = lat["p50_ms"] <= TARGET_P50_MS and lat["p99_ms"] <= TARGET_P99_MS
    goal = f"p50 ≤ {TARGET_P50_MS:.0f} ms, p99 ≤ {TARGET_P99_MS:.0f} ms"
    return f"{goal}: {'met' if met else '**missed**'}; {ratio}"


def _measured_sets(graph: dict) -> list[tuple[str, str, dict]]:  # type: ignore[type-arg]
    """(method set, its label, latencies): each method set, then the reuse answer (all on)."""
    sets = [(m, METHODS_LABEL.get(m, m), lat) for m, lat in graph["latency"].items()]
    if "reuse" in graph:
        last = list(graph["latency"])[-1]
        sets.append((last, f"{METHODS_LABEL.get(last, last)}, a policy registered", graph["reuse"]["latency"]))
    return sets


def _latency_rows(data: dict) -> list[list[str]]:  # type: ignore[type-arg]
    rows: list[list[str]] = []
    command = _command(data["parameters"])
    for name, graph in data["graphs"].items():
        size = f"{graph['nodes']:,} nodes, {graph['edges']:,} edges"
        for methods, label_methods, latencies in _measured_sets(graph):
            base = latencies.get(BASELINE, {}).get("p50_ms")
            for endpoint, lat in latencies.items():
                label = endpoint if endpoint.startswith("GET") else f"POST {endpoint}"
                where = f"`{label}`, {name} IKG ({size}), {label_methods}, load avg {graph['loadavg_before'][0]}"
                measured = f"p50 **{lat['p50_ms']} ms**, p99 {lat['p99_ms']} ms"
                target = _target(name, methods, endpoint, lat, base)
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


def _first_requests(data: dict) -> str:  # type: ignore[type-arg]
    """The first request after the API starts waits for the term lexicon it builds then."""
    parts = [
        f"{name} IKG, {METHODS_LABEL.get(methods, methods)}: {seconds} s"
        for name, graph in data["graphs"].items()
        for methods, seconds in graph.get("first_request_s", {}).items()
    ]
    if not parts:
        return ""
    return "\nFirst request after the API starts (it waits for the term lexicon): " + "; ".join(parts) + ".\n"


def _ms(seconds: float) -> str:
    return "< 0.1 ms" if seconds <= 0 else f"{seconds * 1000:.1f} ms"


def render(results_dir: Path) -> str:
    data = load(results_dir, "decompose")
    out = table(["Benchmark", "Measured", "Target", "Reproduce"], _latency_rows(data))
    out += _first_requests(data)
    a = data["graphs"]["100k"]["analytics"]
    out += (
        f"\nAnalytics on the 100k IKG ({a['nodes']:,} nodes, {a['edges']:,} edges), same process and run "
        f"(same top-10 PageRank: {a['same_top10_pagerank']}):\n\n"
    )
    out += table(["Computation", "igraph (chosen)", "networkx", "networkx / igraph"], _analytics_rows(data))
    return out
