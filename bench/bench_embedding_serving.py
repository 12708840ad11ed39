"""Serving latency of ``POST /v1/query/semantic``: the Neo4j vector index against brute
force, in the same run, over a generated IKG (robot cells) in a dedicated Neo4j and a
real uvicorn server.

For each method (translation ``HAS_PROPERTY`` -> Task, and cosine Component -> Task),
requests from random Components are sent one at a time (closed loop, concurrency 1),
once with the vector index (``exact: false``) and once brute force (``exact: true``).

    .venv/bin/python bench/bench_embedding_serving.py   # var/bench/; --update-results: bench/results/
"""

from __future__ import annotations

import argparse
import asyncio
import json
import random
import shutil
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import httpx

from bench.bench_api_latency import API_KEY, api_server
from bench.bench_ingest_throughput import generate_graph, to_batches
from bench.helpers import REPO_ROOT
from services.core.results import add_output_options, measured_args, output_path
from services.core.settings import Settings
from services.embedding.config import EmbeddingConfig
from services.embedding.lifecycle import train_model
from services.graph.client import GraphClient
from services.ingest.writer import ingest

NEO4J_PORT = 18631
API_PORT = 18632


def percentiles(samples: list[float]) -> dict[str, float]:
    ordered = sorted(samples)

    def at(q: float) -> float:
        return ordered[min(len(ordered) - 1, int(q * len(ordered)))] * 1000.0

    return {"p50_ms": at(0.5), "p99_ms": at(0.99), "mean_ms": sum(ordered) / len(ordered) * 1000.0, "n": len(ordered)}


async def load_and_train(settings: Settings, cells: int, epochs: int) -> dict[str, Any]:
    client = GraphClient(settings)
    try:
        await client.run_auto_commit("maintenance/delete_all")
        graph = generate_graph(cells=cells)
        for batch in to_batches(graph, 20_000):
            await ingest(client, batch, max_items=batch.size)
        model = await train_model(client, settings, config=EmbeddingConfig(epochs=epochs))
        return {"version": model.version, "nodes": model.n_nodes, "edges": model.n_edges,
                "train_s": model.train_seconds}  # fmt: skip
    finally:
        await client.close()


def measure(base: str, body_for: Any, requests: int, warmup: int) -> dict[str, float]:
    samples: list[float] = []
    with httpx.Client(base_url=base, headers={"X-API-Key": API_KEY}, timeout=30) as http:
        for i in range(warmup + requests):
            body = body_for(i)
            t0 = time.perf_counter()
            response = http.post("/v1/query/semantic", json=body)
            elapsed = time.perf_counter() - t0
            response.raise_for_status()
            if i >= warmup:
                samples.append(elapsed)
    return percentiles(samples)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cells", type=int, default=200, help="Robot cells (50 nodes, 150 edges each).")
    parser.add_argument("--epochs", type=int, default=20, help="Training epochs (latency does not depend on them).")
    parser.add_argument("--requests", type=int, default=200)
    parser.add_argument("--warmup", type=int, default=20)
    parser.add_argument("--top-k", type=int, default=10)
    add_output_options(parser, "embedding_serving")
    args = parser.parse_args(argv)
    from services.neo4j_local import launcher

    var_dir = Path(tempfile.mkdtemp(prefix="embedding-serving-", dir=REPO_ROOT / "var"))
    settings = Settings(var_dir=var_dir, neo4j_bolt_port=NEO4J_PORT, neo4j_uri=f"bolt://127.0.0.1:{NEO4J_PORT}")
    rng = random.Random(0)
    results: dict[str, Any] = {}
    try:
        launcher.start(settings)
        graph_info = asyncio.run(load_and_train(settings, args.cells, args.epochs))
        print(f"graph and model: {graph_info}", flush=True)
        components = [f"component:c{c:05d}:{k:02d}" for c in range(args.cells) for k in range(14)]
        with api_server(settings, API_PORT, var_dir / "api.log") as base:
            for method, extra in (("translation", {"relation": "HAS_PROPERTY"}), ("cosine", {})):
                for exact in (False, True):

                    def body(i: int, extra: dict[str, Any] = extra, exact: bool = exact) -> dict[str, Any]:
                        return {"source": {"id": rng.choice(components)}, "target_label": "Task",
                                "top_k": args.top_k, "exact": exact, **extra}  # fmt: skip

                    key = f"{method}_{'brute_force' if exact else 'vector_index'}"
                    results[key] = measure(base, body, args.requests, args.warmup)
                    print(f"{key}: {results[key]}", flush=True)
    finally:
        launcher.stop(settings)
        shutil.rmtree(var_dir, ignore_errors=True)
    payload = {
        "benchmark": "embedding_serving",
        "command": "python bench/bench_embedding_serving.py " + " ".join(measured_args(list(argv or sys.argv[1:]))),
        "graph": graph_info,
        "task_nodes": args.cells * 20,
        "top_k": args.top_k,
        "concurrency": 1,
        "latency": results,
        "speedup_p50": {
            m: results[f"{m}_brute_force"]["p50_ms"] / results[f"{m}_vector_index"]["p50_ms"]
            for m in ("translation", "cosine")
        },
    }
    out = output_path(args, "embedding_serving")
    out.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
