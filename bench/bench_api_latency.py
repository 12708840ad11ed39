"""API latency: ``GET /v1/nodes/{id}`` and ``POST /v1/query`` through the real API vs. the driver.

On the generated IKG of ``bench_ingest_throughput`` (written with the service's batched ingest
into a dedicated Neo4j started here, or ``IKG_NEO4J_URI``), this starts the API for real - a
``uvicorn services.api.app:create_app --factory`` subprocess on a free loopback port (one
worker, uvloop + httptools, access log off) - warms up, then drives a bounded closed-loop load
(asyncio + httpx, ``c`` concurrent keep-alive connections, fixed request count and a time cap):

  * node:  ``GET /v1/nodes/{id}`` with seeded random ids of the graph;
  * query: ``POST /v1/query``, Component -HAS_PROPERTY-> Task with ``name starts_with`` a
    seeded random prefix (each matches 10 components, ~30 rows);
  * healthz: ``GET /healthz`` (no Neo4j) - the HTTP + framework floor.

In the same run, the same two statements (``nodes/get_node`` and the Cypher of
``compile_rule_query``) run directly through the async driver with the same concurrency, so the
API's own overhead shows. The driver form is the one ``GraphClient.read`` uses (``execute_query``: a managed read
transaction with BEGIN pipelined); ``driver_node_session`` is the classic session +
``execute_read`` form for comparison. Rounds alternate the targets; figures are medians over rounds.

Usage:  .venv/bin/python bench/bench_api_latency.py [--cells 2000] [--rounds 3]
Writes var/bench/api_latency.json (`--update-results`: bench/results/api_latency.json).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Awaitable, Callable, Iterator, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import httpx
import neo4j
from neo4j import AsyncManagedTransaction

from bench.bench_ingest_throughput import (
    PARTS,
    all_nodes,
    bench_neo4j,
    free_port,
    generate_graph,
    ingest_batches,
    install_sigterm,
    machine_info,
    median,
    neo4j_server_version,
    package_versions,
    to_batches,
    wipe,
    write_json,
)
from bench.helpers import REPO_ROOT
from services.core.results import add_output_options, output_path
from services.core.settings import Settings
from services.graph.client import GraphClient
from services.query.compiler import compile_rule_query
from services.query.models import RuleQuery

API_KEY = "bench-read-key"
Request = Callable[[int], Awaitable[None]]


# ------------------------------------------------------------------------------ workload


def node_ids(cells: int, seed: int) -> list[str]:
    return [n["id"] for n in all_nodes(generate_graph(cells, seed))]


def query_body(i: int, cells: int, rng: random.Random) -> dict[str, Any]:
    """A 1-hop rule query; the prefix ``<part> c<4 digits>`` matches 10 cells' components."""
    part = PARTS[rng.randrange(len(PARTS))]
    prefix = f"{part} c{rng.randrange(max(1, cells // 10)):04d}"
    return {
        "start": {"label": "Component", "where": [{"property": "name", "op": "starts_with", "value": prefix}]},
        "hops": [{"types": ["HAS_PROPERTY"], "direction": "out", "node": {"label": "Task"}}],
        "limit": 100,
    }


def percentiles(samples_s: Sequence[float]) -> dict[str, float]:
    ordered = sorted(samples_s)

    def q(p: float) -> float:
        k = min(len(ordered) - 1, max(0, round(p * (len(ordered) - 1))))
        return round(ordered[k] * 1000, 3)

    return {"p50_ms": q(0.50), "p90_ms": q(0.90), "p99_ms": q(0.99), "max_ms": round(ordered[-1] * 1000, 3)}


async def closed_loop(request: Request, *, concurrency: int, count: int, time_cap_s: float) -> dict[str, Any]:
    """``concurrency`` workers issue requests back to back until ``count`` are done or the cap passes."""
    latencies: list[float] = []
    errors = 0
    next_i = 0
    deadline = time.perf_counter() + time_cap_s

    async def worker() -> None:
        nonlocal next_i, errors
        while next_i < count and time.perf_counter() < deadline:
            i = next_i
            next_i += 1
            t0 = time.perf_counter()
            try:
                await request(i)
            except Exception:  # counted, not fatal: the figure says how many failed
                errors += 1
                continue
            latencies.append(time.perf_counter() - t0)

    t0 = time.perf_counter()
    await asyncio.gather(*(worker() for _ in range(concurrency)))
    wall = time.perf_counter() - t0
    if not latencies:
        raise RuntimeError(f"every request failed ({errors} errors)")
    return {
        "concurrency": concurrency, "requests": len(latencies), "errors": errors, "wall_s": round(wall, 3),
        "throughput_rps": round(len(latencies) / wall, 1), **percentiles(latencies),
    }  # fmt: skip


# -------------------------------------------------------------------------------- the API


@contextlib.contextmanager
def api_server(
    settings: Settings, port: int, log_path: Path, *, extra_env: dict[str, str] | None = None
) -> Iterator[str]:
    env = {
        **os.environ,
        **(extra_env or {}),
        "IKG_ENV": "dev",
        "IKG_API_KEYS": f"{API_KEY}:read",
        "IKG_NEO4J_URI": settings.neo4j_uri,
        "IKG_NEO4J_USER": settings.neo4j_user,
        "IKG_NEO4J_PASSWORD": settings.neo4j_auth()[1],
        "IKG_NEO4J_DATABASE": settings.neo4j_database,
    }
    cmd = [
        sys.executable, "-m", "uvicorn", "services.api.app:create_app", "--factory",
        "--host", "127.0.0.1", "--port", str(port), "--workers", "1",
        "--loop", "uvloop", "--http", "httptools", "--no-access-log", "--log-level", "warning",
    ]  # fmt: skip
    log_path.parent.mkdir(parents=True, exist_ok=True)
    with log_path.open("wb") as log:
        proc = subprocess.Popen(cmd, cwd=REPO_ROOT, env=env, stdin=subprocess.DEVNULL, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)  # fmt: skip
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 300  # a busy 2-core machine can take minutes to import
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"uvicorn exited with {proc.returncode}: {log_path.read_text()[-2000:]}")
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(f"{base}/readyz", timeout=2).status_code == 200:
                    break
            if time.monotonic() > deadline:
                raise RuntimeError("the API did not become ready within 300s")
            time.sleep(0.3)
        print(f"[api] uvicorn pid {proc.pid} ready on {base}", flush=True)
        yield base
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=15)
        print("[api] stopped", flush=True)


# ---------------------------------------------------------------------------------- main


async def run(args: argparse.Namespace) -> dict[str, Any]:
    graph = generate_graph(args.cells, args.seed)
    ids = [n["id"] for n in all_nodes(graph)]
    rng = random.Random(args.seed + 1)
    max_requests = max(args.requests_c1, args.requests_cn) + args.warmup
    id_seq = [rng.choice(ids) for _ in range(max_requests)]
    bodies = [query_body(i, args.cells, rng) for i in range(max_requests)]

    results: dict[str, dict[str, list[dict[str, Any]]]] = {}
    with bench_neo4j("api", keep=args.keep) as (settings, neo4j_how):
        client = GraphClient(settings)
        try:
            await client.ensure_schema()
            server = await neo4j_server_version(client)
            await wipe(client)
            load = await ingest_batches(client, to_batches(graph, 50_000), 5_000)
            print(f"[graph] loaded {load['items']} items at {load['items_per_s']:.0f} items/s", flush=True)
            ontology = client.queries.ontology
            get_node = client.queries.get("nodes/get_node")
            compiled = [compile_rule_query(RuleQuery.model_validate(b), ontology) for b in bodies]
            db = settings.neo4j_database
            driver = neo4j.AsyncGraphDatabase.driver(
                settings.neo4j_uri,
                auth=settings.neo4j_auth(),
                max_connection_pool_size=50,
            )
            with api_server(settings, free_port(), REPO_ROOT / "var" / "bench" / "api-uvicorn.log") as base:
                limits = httpx.Limits(max_connections=64, max_keepalive_connections=64)
                async with httpx.AsyncClient(
                    base_url=base, headers={"X-API-Key": API_KEY}, limits=limits, timeout=10
                ) as http:

                    async def api_node(i: int) -> None:
                        r = await http.get(f"/v1/nodes/{id_seq[i]}")
                        if r.status_code != 200:
                            raise RuntimeError(r.status_code)

                    async def api_query(i: int) -> None:
                        r = await http.post("/v1/query", json=bodies[i])
                        if r.status_code != 200 or not r.json()["count"]:
                            raise RuntimeError(r.status_code)

                    async def api_healthz(i: int) -> None:
                        r = await http.get("/healthz")
                        if r.status_code != 200:
                            raise RuntimeError(r.status_code)

                    async def _rows(result: neo4j.AsyncResult) -> list[dict[str, Any]]:
                        return [record.data() async for record in result]

                    async def _read(cypher: str, params: dict[str, Any]) -> list[dict[str, Any]]:
                        # what GraphClient.read does: a managed read transaction via execute_query
                        return await driver.execute_query(
                            cypher, params, database_=db, routing_=neo4j.RoutingControl.READ,
                            bookmark_manager_=None, result_transformer_=_rows,
                        )  # fmt: skip

                    async def _read_session(cypher: str, params: dict[str, Any]) -> list[dict[str, Any]]:
                        # the classic form: a session per request + execute_read (BEGIN not pipelined)
                        async def work(tx: AsyncManagedTransaction) -> list[dict[str, Any]]:
                            result = await tx.run(cypher, params)
                            return [record.data() async for record in result]

                        async with driver.session(database=db, default_access_mode=neo4j.READ_ACCESS) as session:
                            return await session.execute_read(work)

                    async def driver_node(i: int) -> None:
                        if not await _read(get_node, {"id": id_seq[i]}):
                            raise RuntimeError("not found")

                    async def driver_node_session(i: int) -> None:
                        if not await _read_session(get_node, {"id": id_seq[i]}):
                            raise RuntimeError("not found")

                    async def driver_query(i: int) -> None:
                        if not await _read(compiled[i].cypher, compiled[i].parameters):
                            raise RuntimeError("no rows")

                    targets: dict[str, Request] = {
                        "api_node": api_node, "driver_node": driver_node, "driver_node_session": driver_node_session,
                        "api_query": api_query, "driver_query": driver_query, "api_healthz": api_healthz,
                    }  # fmt: skip
                    for request in targets.values():  # warm-up (plans, JIT, pools, page cache)
                        await closed_loop(request, concurrency=4, count=args.warmup, time_cap_s=30)
                    print("[bench] warmed up", flush=True)
                    deadline = time.monotonic() + args.total_time_cap_s
                    for rnd in range(args.rounds):
                        if time.monotonic() > deadline:
                            print("[bench] total time cap reached", flush=True)
                            break
                        for conc in args.concurrency:
                            count = args.requests_c1 if conc == 1 else args.requests_cn
                            for name, request in targets.items():
                                m = await closed_loop(request, concurrency=conc, count=count,
                                                      time_cap_s=args.time_cap_s)  # fmt: skip
                                results.setdefault(f"c{conc}", {}).setdefault(name, []).append(m)
                                print(f"[{rnd}] c={conc:<2} {name:<13} p50 {m['p50_ms']:7.2f} ms  p90 "
                                      f"{m['p90_ms']:7.2f}  p99 {m['p99_ms']:7.2f}  {m['throughput_rps']:8.1f} rps"
                                      f"  ({m['requests']} req, {m['errors']} err)", flush=True)  # fmt: skip
            await driver.close()
            if not args.keep_data:
                await wipe(client)
        finally:
            await client.close()

    summary: dict[str, dict[str, dict[str, float]]] = {}
    for conc, per_target in results.items():
        for name, ms in per_target.items():
            summary.setdefault(conc, {})[name] = {
                k: median([m[k] for m in ms]) for k in ("p50_ms", "p90_ms", "p99_ms", "throughput_rps")
            }
    overhead = {
        conc: {
            kind: round(t[f"api_{kind}"]["p50_ms"] - t[f"driver_{kind}"]["p50_ms"], 3)
            for kind in ("node", "query")
            if f"api_{kind}" in t and f"driver_{kind}" in t
        }
        for conc, t in summary.items()
    }
    return {
        "benchmark": "api_latency",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "machine": machine_info(),
        "versions": {
            "neo4j_server": server,
            **package_versions("neo4j", "neo4j-rust-ext", "fastapi", "uvicorn", "uvloop", "httptools", "httpx"),
        },
        "neo4j": neo4j_how,
        "parameters": {
            "cells": args.cells,
            "seed": args.seed,
            "nodes": len(ids),
            "edges": load["items"] - len(ids),
            "rounds": args.rounds,
            "concurrency": args.concurrency,
            "requests_c1": args.requests_c1,
            "requests_cn": args.requests_cn,
            "warmup": args.warmup,
            "time_cap_s": args.time_cap_s,
            "uvicorn": "1 worker, --loop uvloop --http httptools --no-access-log --log-level warning",
            "load_generator": "asyncio + httpx.AsyncClient (keep-alive), closed loop, same machine",
        },  # fmt: skip
        "graph_load": load,
        "measurements": results,
        "median": summary,
        "api_minus_driver_p50_ms": overhead,
        "target_api_node_p50_ms": 5.0,
        "command": " ".join([".venv/bin/python", "bench/bench_api_latency.py", *sys.argv[1:]]),
    }


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cells", type=int, default=2000)
    p.add_argument("--seed", type=int, default=20261213)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--concurrency", type=int, nargs="+", default=[1, 8])
    p.add_argument("--requests-c1", type=int, default=1000, help="requests per measurement at concurrency 1")
    p.add_argument("--requests-cn", type=int, default=2000, help="requests per measurement at concurrency > 1")
    p.add_argument("--warmup", type=int, default=300)
    p.add_argument("--time-cap-s", type=float, default=20.0, help="per measurement")
    p.add_argument("--total-time-cap-s", type=float, default=900.0, help="no new round starts after this")
    p.add_argument("--keep", action="store_true", help="keep the var/bench store directory")
    p.add_argument("--keep-data", action="store_true")
    add_output_options(p, "api_latency", flag="--out")
    return p.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    install_sigterm()
    result = asyncio.run(run(args))
    out = output_path(args, "api_latency")
    write_json(out, result)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
