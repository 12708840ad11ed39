"""Read throughput of ``GET /v1/nodes/{id}`` under wrk, against the driver alone and ``/healthz``.

On the generated IKG of ``bench_ingest_throughput`` (100,000 nodes, 300,000 edges, written with
the service's batched ingest into a dedicated Neo4j started here), this starts the API for real
(``uvicorn services.api.app:create_app --factory``, one worker, uvloop + httptools, access log
off) and drives it with **wrk** (``apt-get install wrk``), a C load generator with keep-alive
connections and a Lua script that asks for seeded random node ids. In the same run, at the same
concurrency and for the same duration:

  * ``api_node``    wrk -> ``GET /v1/nodes/{id}`` (API key checked, Neo4j read, JSON out);
  * ``api_healthz`` wrk -> ``GET /healthz`` (no Neo4j): the HTTP + framework ceiling;
  * ``driver_node`` the same Cypher (``cypher/nodes/get_node.cypher``) through the same
    function the route calls (``services.nodes.service.get``), from ``c`` asyncio tasks in this
    process: the ceiling the async driver itself allows;
  * ``driver_execute_query`` the same Cypher through ``driver.execute_query`` (a managed
    transaction: BEGIN + RUN + PULL, then COMMIT), the form the service used before.

Targets kept in the JSON: ``api_node`` >= 1,000 req/s at 8 connections with p99 <= 25 ms, or,
if the driver alone is the limit, ``api_node`` >= 0.8 x ``driver_node``. Rounds alternate the
targets (so drift hits all of them) and figures are medians over rounds. Neo4j, uvicorn, wrk
and this process share the machine's cores.

Usage:  .venv/bin/python bench/bench_read_throughput.py [--rounds 3] [--duration-s 10]
Writes var/bench/read_throughput.json (`--update-results`: bench/results/read_throughput.json).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import neo4j

from bench.bench_api_latency import API_KEY, api_server, percentiles
from bench.bench_ingest_throughput import (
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
from services.graph.client import GraphClient
from services.nodes import service as nodes_service

TARGET_RPS = 1000.0
TARGET_P99_MS = 25.0
TARGET_DRIVER_RATIO = 0.8

WRK_SCRIPT = r"""
local ids = {}
for line in io.lines(os.getenv("IKG_WRK_IDS")) do ids[#ids + 1] = line end
local key = os.getenv("IKG_WRK_KEY")
local path = os.getenv("IKG_WRK_PATH")
local counter = 0
setup = function(thread) thread:set("seed", tonumber(os.getenv("IKG_WRK_SEED"))) end
init = function(args) math.randomseed(seed) end
request = function()
  local p = path
  if p == "" then p = "/v1/nodes/" .. ids[math.random(#ids)] end
  return wrk.format("GET", p, {["X-API-Key"] = key})
end
done = function(summary, latency, requests)
  local e = summary.errors
  io.write(string.format(
    'WRKJSON {"requests": %d, "duration_us": %d, "non_2xx": %d, "socket_errors": %d, ' ..
    '"p50_us": %d, "p90_us": %d, "p99_us": %d, "max_us": %d, "mean_us": %.1f}\n',
    summary.requests, summary.duration, e.status, e.connect + e.read + e.write + e.timeout,
    latency:percentile(50), latency:percentile(90), latency:percentile(99), latency.max, latency.mean))
end
"""


def wrk_run(base: str, path: str, ids_file: Path, script: Path, *, connections: int, duration_s: float,
            seed: int) -> dict[str, Any]:  # fmt: skip
    """One wrk measurement (one thread: the load generator should take as little CPU as it can)."""
    env = {**os.environ, "IKG_WRK_IDS": str(ids_file), "IKG_WRK_KEY": API_KEY, "IKG_WRK_PATH": path,
           "IKG_WRK_SEED": str(seed)}  # fmt: skip
    cmd = ["wrk", "-t1", f"-c{connections}", f"-d{duration_s:g}s", "--timeout", "5s", "-s", str(script), base]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=duration_s + 60, check=True)
    line = next((x for x in out.stdout.splitlines() if x.startswith("WRKJSON ")), None)
    if line is None:
        raise RuntimeError(f"wrk printed no summary: {out.stdout[-1000:]} {out.stderr[-1000:]}")
    raw = json.loads(line.removeprefix("WRKJSON "))
    if raw["non_2xx"] or raw["socket_errors"]:
        raise RuntimeError(f"wrk saw errors: {raw}")
    wall = raw["duration_us"] / 1e6
    return {
        "concurrency": connections, "requests": raw["requests"], "wall_s": round(wall, 3),
        "throughput_rps": round(raw["requests"] / wall, 1),
        **{f"{k}_ms": round(raw[f"{k}_us"] / 1000, 3) for k in ("p50", "p90", "p99", "max")},
    }  # fmt: skip


async def driver_run(client: GraphClient, ids: Sequence[str], *, concurrency: int, duration_s: float, seed: int,
                     form: str = "service") -> dict[str, Any]:  # fmt: skip
    """``concurrency`` tasks reading nodes back to back for ``duration_s``, without HTTP.

    ``service``: ``services.nodes.service.get``, the exact function (and driver call) behind
    ``GET /v1/nodes/{id}``, without HTTP, the API key check and JSON.
    ``execute_query``: the driver's managed-transaction shortcut on the same Cypher (the form
    the service used before), for comparison."""
    rng = random.Random(seed)
    latencies: list[float] = []
    deadline = time.perf_counter() + duration_s
    statement = client.queries.get("nodes/get_node")

    async def rows(result: neo4j.AsyncResult) -> list[dict[str, Any]]:
        return [record.data() async for record in result]

    async def read(node_id: str) -> Any:
        if form == "service":
            return await nodes_service.get(client, node_id=node_id)
        return await client.driver.execute_query(
            statement, {"id": node_id},
            database_=client.settings.neo4j_database, routing_=neo4j.RoutingControl.READ,
            bookmark_manager_=None, result_transformer_=rows,
        )  # fmt: skip

    async def worker() -> None:
        while time.perf_counter() < deadline:
            node_id = ids[rng.randrange(len(ids))]
            t0 = time.perf_counter()
            found = await read(node_id)
            latencies.append(time.perf_counter() - t0)
            if not found:
                raise RuntimeError(f"node {node_id} not found")

    t0 = time.perf_counter()
    await asyncio.gather(*(worker() for _ in range(concurrency)))
    wall = time.perf_counter() - t0
    return {"concurrency": concurrency, "requests": len(latencies), "wall_s": round(wall, 3),
            "throughput_rps": round(len(latencies) / wall, 1), **percentiles(latencies)}  # fmt: skip


async def run(args: argparse.Namespace) -> dict[str, Any]:
    if shutil.which("wrk") is None:
        raise SystemExit("wrk is not installed: apt-get install -y wrk")
    graph = generate_graph(args.cells, args.seed)
    ids = [n["id"] for n in all_nodes(graph)]
    work = Path(tempfile.mkdtemp(prefix="read-", dir=REPO_ROOT / "var"))
    ids_file = work / "ids.txt"
    ids_file.write_text("\n".join(ids) + "\n", encoding="utf-8")
    script = work / "get_node.lua"
    script.write_text(WRK_SCRIPT, encoding="utf-8")

    results: dict[str, dict[str, list[dict[str, Any]]]] = {}
    with bench_neo4j("read", keep=args.keep) as (settings, neo4j_how):
        client = GraphClient(settings)
        try:
            await client.ensure_schema()
            server = await neo4j_server_version(client)
            await wipe(client)
            load = await ingest_batches(client, to_batches(graph, 50_000), settings.ingest_batch_size)
            print(f"[graph] loaded {load['items']} items at {load['items_per_s']:.0f} items/s", flush=True)
            with api_server(settings, args.api_port or free_port(), work / "uvicorn.log") as base:
                # warm-up: plans, JIT, connection pools, page cache
                wrk_run(base, "", ids_file, script, connections=8, duration_s=args.warmup_s, seed=args.seed)
                await driver_run(client, ids, concurrency=8, duration_s=args.warmup_s, seed=args.seed)
                wrk_run(base, "/healthz", ids_file, script, connections=8, duration_s=2, seed=args.seed)
                print("[bench] warmed up", flush=True)
                for rnd in range(args.rounds):
                    for conc in args.concurrency:
                        seed = args.seed + 100 * rnd + conc
                        runs = {
                            "api_node": lambda c=conc, s=seed: wrk_run(
                                base, "", ids_file, script, connections=c, duration_s=args.duration_s, seed=s
                            ),
                            "api_healthz": lambda c=conc, s=seed: wrk_run(
                                base, "/healthz", ids_file, script, connections=c, duration_s=args.duration_s, seed=s
                            ),
                        }
                        for name in ("api_node", "driver_node", "driver_execute_query", "api_healthz"):
                            if name.startswith("driver_"):
                                form = "service" if name == "driver_node" else "execute_query"
                                m = await driver_run(client, ids, concurrency=conc, duration_s=args.duration_s,
                                                     seed=seed, form=form)  # fmt: skip
                            else:
                                m = runs[name]()
                            m["loadavg_1m"] = round(os.getloadavg()[0], 2)
                            results.setdefault(f"c{conc}", {}).setdefault(name, []).append(m)
                            print(f"[{rnd}] c={conc:<2} {name:<12} {m['throughput_rps']:8.1f} rps  p50 "
                                  f"{m['p50_ms']:7.2f} ms  p99 {m['p99_ms']:7.2f} ms  load {m['loadavg_1m']}",
                                  flush=True)  # fmt: skip
            if not args.keep_data:
                await wipe(client)
        finally:
            await client.close()
    shutil.rmtree(work, ignore_errors=True)

    summary = {
        conc: {
            name: {k: median([m[k] for m in ms]) for k in ("throughput_rps", "p50_ms", "p90_ms", "p99_ms")}
            for name, ms in per.items()
        }
        for conc, per in results.items()
    }
    ratios = {
        conc: {
            "api_node_vs_driver_node": round(t["api_node"]["throughput_rps"] / t["driver_node"]["throughput_rps"], 3),
            "api_node_vs_api_healthz": round(t["api_node"]["throughput_rps"] / t["api_healthz"]["throughput_rps"], 3),
        }
        for conc, t in summary.items()
    }
    c8 = summary.get("c8", {}).get("api_node")
    target = None
    if c8 is not None:
        absolute = c8["throughput_rps"] >= TARGET_RPS and c8["p99_ms"] <= TARGET_P99_MS
        relative = ratios["c8"]["api_node_vs_driver_node"] >= TARGET_DRIVER_RATIO
        target = {"absolute_met": absolute, "driver_ratio_met": relative}
    return {
        "benchmark": "read_throughput",
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "machine": machine_info(),
        "versions": {
            "neo4j_server": server,
            **package_versions("neo4j", "neo4j-rust-ext", "fastapi", "uvicorn", "uvloop", "httptools", "pydantic"),
            "wrk": subprocess.run(["wrk", "-v"], capture_output=True, text=True).stdout.split("\n")[0].strip(),
        },
        "neo4j": neo4j_how,
        "parameters": {
            "cells": args.cells,
            "seed": args.seed,
            "nodes": len(ids),
            "edges": load["items"] - len(ids),
            "rounds": args.rounds,
            "concurrency": args.concurrency,
            "duration_s": args.duration_s,
            "warmup_s": args.warmup_s,
            "uvicorn": "1 worker, --loop uvloop --http httptools --no-access-log --log-level warning",
            "load_generator": "wrk -t1 (keep-alive, Lua: seeded random ids); driver_node: asyncio tasks in-process",
        },  # fmt: skip
        "graph_load": load,
        "measurements": results,
        "median": summary,
        "ratios": ratios,
        "targets": {"c8_rps": TARGET_RPS, "c8_p99_ms": TARGET_P99_MS, "c8_driver_ratio": TARGET_DRIVER_RATIO},
        "target_met": target,
        "command": " ".join([".venv/bin/python", "bench/bench_read_throughput.py", *_shown_args(sys.argv[1:])]),
    }


def _shown_args(argv: Sequence[str]) -> list[str]:
    """The arguments that change what is measured (not where the JSON goes)."""
    shown, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--out":
            skip = True
        elif arg != "--update-results" and not arg.startswith("--out="):
            shown.append(arg)
    return shown


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cells", type=int, default=2000, help="50 nodes + 150 edges each (default 2000)")
    p.add_argument("--seed", type=int, default=20261213)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--concurrency", type=int, nargs="+", default=[1, 8, 32])
    p.add_argument("--duration-s", type=float, default=10.0, help="per measurement")
    p.add_argument("--warmup-s", type=float, default=5.0)
    p.add_argument("--api-port", type=int, default=0, help="uvicorn port (default: a free one)")
    p.add_argument("--keep", action="store_true", help="keep the var/bench store directory")
    p.add_argument("--keep-data", action="store_true")
    add_output_options(p, "read_throughput", flag="--out")
    return p.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    install_sigterm()
    result = asyncio.run(run(args))
    out = output_path(args, "read_throughput")
    write_json(out, result)
    print(json.dumps({"median": result["median"], "ratios": result["ratios"]}, indent=1))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
