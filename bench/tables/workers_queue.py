"""Docs table: no-op job latency and throughput through API, Redis and a worker vs bare Celery."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "queue_overhead")
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    noop = data["noop_job_latency"]["client_observed"]
    server = data["noop_job_latency"]["server_created_to_finished"]
    bare = data["bare_celery_latency"]
    burst, pburst = data["noop_job_throughput"], data["bare_celery_throughput"]
    n = data["samples"]["latency_jobs_per_round"] * data["samples"]["rounds"]
    rows = [
        [
            f"No-op job, `POST /v1/jobs` until `GET` shows `succeeded` ({n} sequential)",
            f"p50 **{noop['p50_ms']:.0f} ms**, p95 {noop['p95_ms']:.0f} ms",
            command,
        ],
        ["the same jobs, Job node created → finished (server clocks)", f"p50 {server['p50_ms']:.0f} ms", "same run"],
        [
            "Bare Celery task (`ikg.ping`), send → result, same worker",
            f"p50 {bare['p50_ms']:.0f} ms, p95 {bare['p95_ms']:.0f} ms",
            "same run",
        ],
        ["No-op job / bare Celery (p50 latency)", f"**{data['latency_ratio_noop_job_vs_bare_celery_p50']:.1f}×**",
         "same run"],
        [
            f"Throughput, {burst['jobs']} no-op jobs posted at once (1 worker process)",
            f"**{burst['jobs_per_s']:.1f} jobs/s** (bare Celery {pburst['tasks_per_s']:.1f} tasks/s, "
            f"{data['throughput_ratio_noop_job_vs_bare_celery']:.2f}×)",
            "same run",
        ],
    ]  # fmt: skip
    load_avg = data["machine"]["loadavg_at_start"][0]
    note = f"\nMeasured with load average {load_avg:.1f} on {data['machine']['nproc']} cores.\n"
    return table(["Queue overhead", "Measured", "Reproduce"], rows) + note
