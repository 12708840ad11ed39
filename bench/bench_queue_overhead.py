"""Queue overhead: no-op jobs through the API, Redis and a worker, against a bare Celery round trip.

A no-op job takes the full job path: ``POST /v1/jobs`` writes the Job node in Neo4j and
publishes to Redis; the worker claims it in Neo4j (the idempotency guard), marks it
succeeded; the client polls ``GET /v1/jobs/{id}`` until it sees ``succeeded``. The
baseline in the same run is a bare Celery task (``ikg.ping``) sent to the same worker
and awaited through the Redis result backend: what Celery alone costs. All processes
are real (Neo4j, redis-server, ``ikg worker`` with one prefork child, uvicorn).

Usage:  .venv/bin/python bench/bench_queue_overhead.py [--latency-jobs 30] [--burst-jobs 100]
Writes var/bench/queue_overhead.json; `--update-results` writes bench/results/queue_overhead.json,
`--json PATH` anywhere.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Sequence
from datetime import UTC, datetime
from typing import Any

import httpx

from bench.bench_ingest_throughput import install_sigterm, machine_info, package_versions, write_json
from bench.worker_stack import Stack, stack
from services.core.results import add_output_options, output_path
from services.jobs.celery_app import PING_TASK, make_celery

POLL_S = 0.01


def percentiles(samples: Sequence[float]) -> dict[str, float]:
    ordered = sorted(samples)

    def q(p: float) -> float:
        return ordered[min(len(ordered) - 1, int(round(p * (len(ordered) - 1))))]

    return {"p50_ms": 1e3 * q(0.5), "p95_ms": 1e3 * q(0.95), "mean_ms": 1e3 * statistics.fmean(ordered)}


def wait_done(client: httpx.Client, job_id: str, timeout: float = 60.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"/v1/jobs/{job_id}").json()
        if job["state"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(POLL_S)
    raise TimeoutError(job_id)


def noop_latency(client: httpx.Client, n: int) -> tuple[list[float], list[float]]:
    client_s, server_s = [], []
    for _ in range(n):
        t0 = time.perf_counter()
        job_id = client.post("/v1/jobs", json={"kind": "noop"}).json()["id"]
        job = wait_done(client, job_id)
        client_s.append(time.perf_counter() - t0)
        server_s.append(float(job["finished_ts"]) - float(job["created_ts"]))
    return client_s, server_s


def noop_burst(client: httpx.Client, n: int) -> dict[str, float]:
    t0 = time.perf_counter()
    ids = [client.post("/v1/jobs", json={"kind": "noop"}).json()["id"] for _ in range(n)]
    posted = time.perf_counter() - t0
    for job_id in ids:
        wait_done(client, job_id, timeout=300)
    wall = time.perf_counter() - t0
    return {"jobs": n, "post_s": posted, "wall_s": wall, "jobs_per_s": n / wall}


def ping_latency(st: Stack, n: int) -> list[float]:
    celery = make_celery(st.settings)
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        assert celery.send_task(PING_TASK).get(timeout=60, interval=POLL_S) == "pong"
        out.append(time.perf_counter() - t0)
    return out


def ping_burst(st: Stack, n: int) -> dict[str, float]:
    celery = make_celery(st.settings)
    t0 = time.perf_counter()
    results = [celery.send_task(PING_TASK) for _ in range(n)]
    for r in results:
        r.get(timeout=300, interval=POLL_S)
    wall = time.perf_counter() - t0
    return {"tasks": n, "wall_s": wall, "tasks_per_s": n / wall}


def run(args: argparse.Namespace) -> dict[str, Any]:
    with stack("queue") as st, httpx.Client(base_url=st.api, headers=st.headers, timeout=30) as client:
        noop_latency(client, 5)  # warm-up: connections, query plans, the pool child
        ping_latency(st, 5)
        rounds = []
        for _ in range(args.rounds):  # alternate the two paths so load drift hits both
            client_s, server_s = noop_latency(client, args.latency_jobs)
            ping_s = ping_latency(st, args.latency_jobs)
            rounds.append({"noop_client": client_s, "noop_server": server_s, "ping": ping_s})
        noop_c = [x for r in rounds for x in r["noop_client"]]
        noop_s = [x for r in rounds for x in r["noop_server"]]
        ping = [x for r in rounds for x in r["ping"]]
        burst = noop_burst(client, args.burst_jobs)
        pburst = ping_burst(st, args.burst_jobs)
        neo4j_how = st.neo4j
    lat_noop, lat_server, lat_ping = percentiles(noop_c), percentiles(noop_s), percentiles(ping)
    return {
        "benchmark": "queue_overhead",
        "created_at": datetime.now(UTC).isoformat(),
        "command": "python bench/bench_queue_overhead.py "
        f"--latency-jobs {args.latency_jobs} --burst-jobs {args.burst_jobs} --rounds {args.rounds}",
        "machine": machine_info(),
        "versions": package_versions("celery", "kombu", "redis", "neo4j", "fastapi", "uvicorn"),
        "neo4j": neo4j_how,
        "worker": "ikg worker, 1 prefork child, prefetch 1, acks_late",
        "noop_job_latency": {"client_observed": lat_noop, "server_created_to_finished": lat_server},
        "bare_celery_latency": lat_ping,
        "latency_ratio_noop_job_vs_bare_celery_p50": lat_noop["p50_ms"] / lat_ping["p50_ms"],
        "noop_job_throughput": burst,
        "bare_celery_throughput": pburst,
        "throughput_ratio_noop_job_vs_bare_celery": burst["jobs_per_s"] / pburst["tasks_per_s"],
        "samples": {"latency_jobs_per_round": args.latency_jobs, "rounds": args.rounds},
    }


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--latency-jobs", type=int, default=30, help="Sequential jobs per round and path.")
    parser.add_argument("--burst-jobs", type=int, default=100, help="Jobs posted at once for throughput.")
    parser.add_argument("--rounds", type=int, default=2)
    add_output_options(parser, "queue_overhead")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    install_sigterm()
    args = parse_args(argv)
    result = run(args)
    out = output_path(args, "queue_overhead")
    write_json(out, result)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
