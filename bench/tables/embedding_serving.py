"""Docs table: latency of POST /v1/query/semantic, vector index against brute force."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "embedding_serving")
    rows = []
    for method in ("translation", "cosine"):
        for how, label in (("vector_index", "Neo4j vector index"), ("brute_force", "brute force")):
            lat = data["latency"][f"{method}_{how}"]
            rows.append([method, label, f"{lat['p50_ms']:.1f}", f"{lat['p99_ms']:.1f}", f"{lat['n']}"])
        rows[-1].append(f"{data['speedup_p50'][method]:.1f}x")
        rows[-2].append("")
    g = data["graph"]
    header = ["search", "candidates from", "p50 (ms)", "p99 (ms)", "requests", "brute force p50 / index p50"]
    return (
        table(header, rows)
        + f"\n`POST /v1/query/semantic` over a real uvicorn, one request at a time, top_k {data['top_k']}, "
        + f"on a generated IKG of {g['nodes']:,} nodes ({data['task_nodes']:,} Task candidates) and {g['edges']:,} "
        + f"edges. Reproduce: `.venv/bin/python {data['command'].removeprefix('python ').strip()}`\n"
    )
