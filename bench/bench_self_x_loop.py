"""The Self-X loop end to end: configure -> queued job -> training on a worker -> Policy -> reuse.

On the seeded IKG (the paper's examples, without the committed policy), through the real
API (uvicorn), Redis and one ``ikg worker``:

1. ``POST /v1/configure`` with the paper's 4-UR5 task, ``train: true`` and a small budget;
   the time until ``GET /v1/jobs/{id}`` shows ``succeeded`` is broken down into the job's
   recorded phases (queue wait, training, evaluation, write-back);
2. the identical request is then answered by reuse; its latency is the median of
   ``--reuse-repeats`` requests;
3. the ratio retrain / reuse compares the two answers to the same request in the same run.

Usage:  .venv/bin/python bench/bench_self_x_loop.py [--timesteps 2000] [--eval-episodes 5]
Writes var/bench/self_x_loop.json; `--update-results` writes bench/results/self_x_loop.json,
`--json PATH` anywhere.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import time
from collections.abc import Sequence
from datetime import UTC, datetime
from typing import Any

import httpx

from bench.bench_ingest_throughput import install_sigterm, machine_info, package_versions, write_json
from bench.worker_stack import stack
from services.cli.graph_commands import default_seed_files
from services.core.results import add_output_options, output_path
from services.decomposition.models import PAPER_EXAMPLE
from services.seed.loader import seed_files


def request_body(args: argparse.Namespace) -> dict[str, Any]:
    return {
        **PAPER_EXAMPLE,
        "train": True,
        "min_success_rate": 0.0,
        "max_collision_rate": 1.0,
        "budget": {"timesteps": args.timesteps},
        "training": {"train": {"eval_every": 0, "checkpoint_every": 0}, "evaluation": {"episodes": args.eval_episodes}},
    }


def run(args: argparse.Namespace) -> dict[str, Any]:
    body = request_body(args)
    with stack("selfx") as st, httpx.Client(base_url=st.api, headers=st.headers, timeout=120) as client:
        asyncio.run(seed_files(default_seed_files(), settings=st.settings))
        t0 = time.perf_counter()
        first = client.post("/v1/configure", json=body)
        first.raise_for_status()
        configure_s = time.perf_counter() - t0
        answer = first.json()
        assert answer["reused"] is False and answer["job_id"], answer
        job: dict[str, Any] = {}
        while True:
            job = client.get(f"/v1/jobs/{answer['job_id']}").json()
            if job["state"] in ("succeeded", "failed", "cancelled"):
                break
            time.sleep(0.2)
        total_s = time.perf_counter() - t0
        assert job["state"] == "succeeded", job
        policy = client.get(f"/v1/policies/{job['policy_id']}").json()
        reuse_s = []
        for _ in range(args.reuse_repeats):
            t1 = time.perf_counter()
            again = client.post("/v1/configure", json=body).json()
            reuse_s.append(time.perf_counter() - t1)
            assert again["reused"] is True and again["policy_id"] == job["policy_id"], again
        neo4j_how = st.neo4j
    phases = job["phases"]
    reuse_median = statistics.median(reuse_s)
    return {
        "benchmark": "self_x_loop",
        "created_at": datetime.now(UTC).isoformat(),
        "command": "python bench/bench_self_x_loop.py "
        f"--timesteps {args.timesteps} --eval-episodes {args.eval_episodes} --reuse-repeats {args.reuse_repeats}",
        "machine": machine_info(),
        "versions": package_versions("celery", "redis", "neo4j", "torch", "stable-baselines3", "mujoco"),
        "neo4j": neo4j_how,
        "task": PAPER_EXAMPLE,
        "budget_timesteps": args.timesteps,
        "eval_episodes": args.eval_episodes,
        "retrain": {
            "configure_request_s": configure_s,
            "configure_to_succeeded_s": total_s,
            "phases_s": phases,
            "job_created_to_finished_s": job["finished_ts"] - job["created_ts"],
            "trained_steps": policy["metrics"]["trained_steps"],
            "success_rate": policy["metrics"]["success_rate"],
            "policy_id": job["policy_id"],
        },
        "reuse": {
            "median_s": reuse_median,
            "p95_s": sorted(reuse_s)[int(0.95 * (len(reuse_s) - 1))],
            "n": len(reuse_s),
        },
        "retrain_vs_reuse_ratio": total_s / reuse_median,
    }


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--timesteps", type=int, default=2_000, help="Training budget (agent transitions).")
    parser.add_argument("--eval-episodes", type=int, default=5, help="Final evaluation episodes.")
    parser.add_argument("--reuse-repeats", type=int, default=20)
    add_output_options(parser, "self_x_loop")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    install_sigterm()
    args = parse_args(argv)
    result = run(args)
    out = output_path(args, "self_x_loop")
    write_json(out, result)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
