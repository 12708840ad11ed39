"""Latency of ``POST /v1/decompose`` and ``/v1/configure`` with and without the semantic
steps, of the reuse answer to the paper's example, and of the graph analytics behind them.

In a dedicated Neo4j started here (port 18640, data under var/bench), two graphs in turn:

  * ``seed``: what ``ikg seed`` (so ``make run``) builds: the files of schema/seed/ and the
    committed policies (about 100 nodes);
  * ``100k``: the same plus the generated IKG of ``bench_ingest_throughput``
    (2000 robot cells x 50 nodes and 150 edges = 100k nodes, 300k edges).

For each, the analytics are refreshed (PageRank + Louvain cached on the nodes) and the
embedding model is trained on the whole graph (as ``ikg seed`` does; default
hyper-parameters unless ``--epochs``). Then a real uvicorn API is started on port 18641
once per method set (``IKG_DECOMPOSITION_METHODS``: ``rules``, the semantic steps off, and
``rules+semantic+maxprob``, all on), and the paper's example and a paraphrase are posted
in turn, one request at a time (closed loop, warm-up first), round-robin with a one-read
baseline. p50/p99 per endpoint. Last, a Policy is registered for the configuration the
paper's example gets on the 100k graph (its ``config_hash``, success 0.9, collisions 0.01)
and the paper's example alone is posted again: the reuse answer.

On the 100k graph the analytics run with igraph (the choice) and networkx (the alternative)
in the same run, on the same edge list: whole-graph PageRank (Eq. 5) and Louvain (Eq. 6),
and Dijkstra (STR_D) between configuration pairs, both on the whole graph and on the
bounded neighbourhood a configure request uses.

Usage:  .venv/bin/python bench/bench_decompose.py [--requests 200] [--cells 2000]
Writes var/bench/decompose.json (`--update-results`: bench/results/decompose.json).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import os
import random
import shutil
import statistics
import time
from collections.abc import Iterator
from datetime import UTC, datetime
from typing import Any

import httpx

from bench.bench_api_latency import API_KEY, api_server
from bench.bench_ingest_throughput import (
    generate_graph,
    ingest_batches,
    install_sigterm,
    machine_info,
    package_versions,
    to_batches,
    write_json,
)
from bench.helpers import REPO_ROOT
from services.core.results import add_output_options, output_path
from services.core.settings import Settings
from services.decomposition import analytics
from services.decomposition.marl_spec import MarlSpec, build_env_config
from services.decomposition.models import PAPER_EXAMPLE, PARAPHRASE_EXAMPLE
from services.decomposition.semantic import METHOD_SETS
from services.decomposition.semantic_index import ensure_embeddings
from services.embedding.config import EmbeddingConfig
from services.graph.client import GraphClient
from services.graph.sync_client import SyncGraph
from services.policies.packaging import PolicyEvaluation, PolicyMetrics, policy_properties
from services.policies.seed import POLICIES_DIR
from services.policies.store import ArtifactStore
from services.seed.default import seed_default

NEO4J_PORT = 18640
API_PORT = 18641
BENCH_VAR = REPO_ROOT / "var" / "bench"
BODIES = [PAPER_EXAMPLE, PARAPHRASE_EXAMPLE]
MEASURED_METHOD_SETS = (METHOD_SETS[0], METHOD_SETS[-1])
"""Semantic steps off (rules only) and all on."""
REUSE_POLICY = "policy:bench_reuse"


@contextlib.contextmanager
def neo4j_server() -> Iterator[Settings]:
    from services.neo4j_local import launcher

    var_dir = BENCH_VAR / "decompose"
    shutil.rmtree(var_dir, ignore_errors=True)
    settings = Settings(var_dir=var_dir, neo4j_bolt_port=NEO4J_PORT, neo4j_uri=f"bolt://127.0.0.1:{NEO4J_PORT}")
    try:
        launcher.start(settings)
        yield settings
    finally:
        launcher.stop(settings)
        shutil.rmtree(var_dir, ignore_errors=True)


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))]


def latency(base: str, requests: int, warmup: int, *, reuse_only: bool = False) -> tuple[dict[str, Any], float]:
    """Round-robin over the two endpoints and a one-read baseline (``GET /v1/nodes/{id}``), so
    the machine's load at any moment weighs on all three alike. ``reuse_only``: the paper's
    example on /v1/configure (answered by reuse) and the baseline. Also returns how long the
    first request took (it waits for the term lexicon the API builds when it starts)."""
    calls: dict[str, Any] = {
        "/v1/decompose": lambda http, i: http.post("/v1/decompose", json=BODIES[i % 2]),
        "/v1/configure": lambda http, i: http.post("/v1/configure", json=BODIES[i % 2]),
        "GET /v1/nodes/{id} (baseline)": lambda http, i: http.get("/v1/nodes/resource:ur5"),
    }
    if reuse_only:
        calls = {
            "/v1/configure (paper example, reuse answer)": lambda http, i: http.post("/v1/configure", json=BODIES[0]),
            "GET /v1/nodes/{id} (baseline)": calls["GET /v1/nodes/{id} (baseline)"],
        }
    times: dict[str, list[float]] = {name: [] for name in calls}
    with httpx.Client(base_url=base, headers={"X-API-Key": API_KEY}, timeout=600) as http:
        t0 = time.perf_counter()  # the first request builds the term lexicon of the graph
        http.post("/v1/decompose", json=BODIES[0]).raise_for_status()
        first_s = round(time.perf_counter() - t0, 2)
        print(f"  first request (lexicon build) {first_s}s", flush=True)
        for i in range(warmup + requests):
            for name, call in calls.items():
                t0 = time.perf_counter()
                r = call(http, i)
                elapsed = (time.perf_counter() - t0) * 1000
                r.raise_for_status()
                if i >= warmup:
                    times[name].append(elapsed)
    out: dict[str, Any] = {}
    for name, values in times.items():
        out[name] = {
            "requests": len(values),
            "p50_ms": round(percentile(values, 0.5), 2),
            "p99_ms": round(percentile(values, 0.99), 2),
            "mean_ms": round(statistics.fmean(values), 2),
        }
        print(f"  {name}: p50 {out[name]['p50_ms']} ms, p99 {out[name]['p99_ms']} ms", flush=True)
    return out, first_s


def timed(fn: Any, *args: Any, repeat: int = 1) -> tuple[float, Any]:
    best, value = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        value = fn(*args)
        best = min(best, time.perf_counter() - t0)
    return round(best, 4), value


def compare_analytics(graph: analytics.EdgeList, config_ids: list[str], local: analytics.EdgeList) -> dict[str, Any]:
    """igraph vs networkx on the same edge lists, same process, same run."""
    rng = random.Random(0)
    pairs_src = rng.sample(config_ids, min(5, len(config_ids)))
    pairs_dst = rng.sample(config_ids, min(5, len(config_ids)))
    local_ids = [i for i in config_ids if i in local.index]
    out: dict[str, Any] = {"nodes": len(graph.ids), "edges": len(graph.edges), "local_edges": len(local.edges)}
    for backend in ("igraph", "networkx"):
        row: dict[str, Any] = {}
        row["build_graph_s"] = timed(graph.to_igraph if backend == "igraph" else graph.to_networkx)[0]
        row["pagerank_s"], ranks = timed(analytics.pagerank, graph, 0.85, backend)
        row["louvain_s"], communities = timed(analytics.louvain, graph, backend)
        row["communities"] = len(set(communities.values()))
        row["dijkstra_whole_5x5_s"] = timed(analytics.dijkstra, graph, pairs_src, pairs_dst, backend)[0]
        row["dijkstra_local_s"] = timed(analytics.dijkstra, local, local_ids, local_ids, backend, repeat=5)[0]
        row["pagerank_local_s"] = timed(analytics.pagerank, local, 0.7, backend, repeat=5)[0]
        row["louvain_local_s"] = timed(analytics.louvain, local, backend, repeat=5)[0]
        top = sorted(ranks, key=lambda k: -ranks[k])[:10]
        row["top10_pagerank"] = top
        out[backend] = row
        print(f"  {backend}: {row}", flush=True)
    out["same_top10_pagerank"] = out["igraph"]["top10_pagerank"] == out["networkx"]["top10_pagerank"]
    return out


async def load_100k(settings: Settings, cells: int) -> dict[str, Any]:
    client = GraphClient(settings)
    try:
        batches = to_batches(generate_graph(cells), settings.ingest_batch_size * 4)
        return await ingest_batches(client, batches, settings.ingest_batch_size)
    finally:
        await client.close()


async def train_embeddings(settings: Settings, epochs: int) -> dict[str, Any]:
    """The embedding model over the whole graph, as ``ikg seed`` trains it (``epochs`` other
    than the default: the same model with fewer passes)."""
    from services.embedding import train_model

    client = GraphClient(settings)
    t0 = time.perf_counter()
    try:
        if epochs == EmbeddingConfig().epochs:
            version = await ensure_embeddings(client, settings)
        else:
            version = (await train_model(client, settings, config=EmbeddingConfig(epochs=epochs))).version
    finally:
        await client.close()
    return {"version": int(version), "epochs": epochs, "seconds": round(time.perf_counter() - t0, 1)}


def make_paper_example_reusable(settings: Settings, base: str) -> dict[str, Any]:
    """Register a Policy for the configuration the paper's example gets, as a finished job
    writes one back: its config_hash, TRAINED_WITH the chosen Configuration, SOLVED_BY."""
    answer = httpx.post(f"{base}/v1/configure", json=PAPER_EXAMPLE, headers={"X-API-Key": API_KEY}, timeout=600)
    answer.raise_for_status()
    body = answer.json()
    spec = MarlSpec.model_validate(body["marl_spec"])
    env = build_env_config(spec)
    evaluation = PolicyEvaluation(
        target_distribution=env.target_distribution, n_arms=env.n_arms, episodes=100, seed=0,
        success_rate=0.9, collision_rate=0.01,
    )  # fmt: skip
    metrics = PolicyMetrics(evaluation=evaluation, train_success_rate=0.9, trained_steps=0, wall_time_s=0.0, seed=0)
    # Reuse needs the artifact in the service's store: any real zip will do for latency.
    sha256 = ArtifactStore.from_settings(settings).put_file(POLICIES_DIR / "ur5x4" / "policy.zip", "zip")
    graph = SyncGraph(settings)
    try:
        graph.write_named(
            "policies/register_policy",
            policy_id=REUSE_POLICY,
            policy=policy_properties(
                name="Bench policy for the paper's example", env=env,
                config_hash=body["config_hash"], sha256=sha256, metrics=metrics, versions={}, curve=[],
                curve_sha256=None, job_id=None, task_id="task:multi_robot_reaching",
                source="bench/bench_decompose.py (reuse latency)",
            ),
            configuration_id=body["base"]["id"],
            configuration={},
            task_id="task:multi_robot_reaching",
            resource_ids=["resource:ur5"],
            solves=True,
        )  # fmt: skip
    finally:
        graph.close()
    return {"policy": REUSE_POLICY, "config_hash": body["config_hash"], "configuration": body["base"]["id"]}


async def refresh(settings: Settings) -> dict[str, Any]:
    client = GraphClient(settings)
    try:
        report = await analytics.refresh(client, damping=settings.decomposition_damping)
        graph = await analytics.load_graph(client)
        config_ids = [i for i in graph.ids if i.startswith("config:")]
        local_rows = await client.read_named("decomposition/neighbourhood", ids=config_ids, fanout=50, max_edges=5000)
        local = analytics.EdgeList.from_rows(local_rows, config_ids)
        return {"refresh": report.__dict__, "graph": graph, "config_ids": config_ids, "local": local}
    finally:
        await client.close()


def run(args: argparse.Namespace) -> dict[str, Any]:
    results: dict[str, Any] = {"graphs": {}}
    with neo4j_server() as settings:
        seed_default(settings)
        for name in ("seed", "100k"):
            print(f"[{name}]", flush=True)
            entry: dict[str, Any] = {}
            if name == "100k":
                t0 = time.perf_counter()
                entry["ingest"] = asyncio.run(load_100k(settings, args.cells))
                print(f"  ingested in {time.perf_counter() - t0:.1f}s", flush=True)
            info = asyncio.run(refresh(settings))
            entry["refresh"] = info["refresh"]
            entry["nodes"], entry["edges"] = info["refresh"]["nodes"], info["refresh"]["edges"]
            print(f"  refresh {info['refresh']}", flush=True)
            if name == "100k":
                entry["analytics"] = compare_analytics(info["graph"], info["config_ids"], info["local"])
            entry["embedding"] = asyncio.run(train_embeddings(settings, args.epochs))
            print(f"  embedding model {entry['embedding']}", flush=True)
            entry["loadavg_before"] = [round(x, 2) for x in os.getloadavg()]
            entry["latency"], entry["first_request_s"] = {}, {}
            for methods in MEASURED_METHOD_SETS:
                print(f"  methods {methods}", flush=True)
                env: dict[str, str] = {"IKG_DECOMPOSITION_METHODS": methods}
                with api_server(settings, API_PORT, BENCH_VAR / "decompose-uvicorn.log", extra_env=env) as base:
                    entry["latency"][methods], entry["first_request_s"][methods] = latency(
                        base, args.requests, args.warmup
                    )
                    if methods == MEASURED_METHOD_SETS[-1] and name == "100k":
                        entry["reuse"] = make_paper_example_reusable(settings, base)
                        entry["reuse"]["latency"] = latency(base, args.requests, args.warmup, reuse_only=True)[0]
            entry["loadavg_after"] = [round(x, 2) for x in os.getloadavg()]
            results["graphs"][name] = entry
            write_json(BENCH_VAR / "decompose.partial.json", results)
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--requests", type=int, default=200, help="Timed requests per endpoint and graph.")
    parser.add_argument("--warmup", type=int, default=20)
    parser.add_argument("--cells", type=int, default=2000, help="Generated cells (50 nodes each).")
    add_output_options(parser, "decompose")
    parser.add_argument(
        "--epochs", type=int, default=EmbeddingConfig().epochs, help="Embedding training passes (default: the model's)."
    )
    args = parser.parse_args(argv)
    install_sigterm()
    started = datetime.now(UTC).isoformat()
    results = run(args)
    payload = {
        "benchmark": "decompose",
        "command": "python bench/bench_decompose.py"
        + (f" --cells {args.cells}" if args.cells != 2000 else "")
        + (f" --epochs {args.epochs}" if args.epochs != EmbeddingConfig().epochs else ""),
        "started_at": started,
        "machine": machine_info(),
        "versions": package_versions("neo4j", "fastapi", "igraph", "networkx", "scipy"),
        "parameters": {
            "requests": args.requests,
            "warmup": args.warmup,
            "cells": args.cells,
            "epochs": args.epochs,
            "epochs_default": args.epochs == EmbeddingConfig().epochs,
            "method_sets": list(MEASURED_METHOD_SETS),
            "bodies": ["paper example", "paraphrase"],
            "concurrency": 1,
        },  # fmt: skip
        **results,
    }
    out = output_path(args, "decompose")
    write_json(out, payload)
    print(f"wrote {out}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
