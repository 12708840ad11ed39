"""Docs table: worst-case requests against a real server, /healthz meanwhile, process pool vs
Celery on the same work, and the hub neighbourhood statement (bench_worst_case_latency.py)."""

from __future__ import annotations

from pathlib import Path

try:  # run as bench/readme_tables.py (bench/ on sys.path) or imported from the repo root
    from tables.common import load, table
except ImportError:
    from bench.tables.common import load, table


def _cell(row: dict[str, float]) -> str:
    return f"{row['p50_ms']:.0f} ms / {row['loop_lag_max_ms_4_concurrent']:.0f} ms"


def _hub(row: dict[str, float]) -> str:
    return f"{row['median_s']:.2f} s, {row['db_hits']:.0f} hits"


def render(results_dir: Path) -> str:
    data = load(results_dir, "worst_case_latency")
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    resp = data["responsiveness"]
    rows = [
        [f"4 × {name}", ", ".join(str(s) for s in got["statuses"]), f"{got['max_s']:.2f} s"]
        for name, got in resp["requests"].items()
    ]
    idle, during = resp["healthz_idle"], resp["healthz_during"]
    rows.append(["`/healthz`, idle server", f"p50 {idle['p50_ms']:.0f} ms", f"p99 {idle['p99_ms']:.0f} ms"])
    rows.append(
        [
            "`/healthz` during the requests above",
            f"p50 {during['p50_ms']:.0f} ms, max {during['max_ms']:.0f} ms",
            f"p99 **{during['p99_ms']:.0f} ms** ({during['samples']} samples)",
        ]
    )
    out = table(["Requests at once (default settings)", "Statuses", "Slowest answer"], rows)
    backends = data["offload"]
    documents = list(next(iter(backends.values())))
    header = ["One document, dry run", *(f"{b}: p50 / loop lag" for b in backends)]
    lines = [[doc, *(_cell(rows_[doc]) for rows_ in backends.values())] for doc in documents]
    out += "\n" + table(header, lines)
    hub = data["hub"]
    hub_rows = [
        [
            f"from {start}",
            _hub(hub[f"any_shortest from {start}"]),
            _hub(hub[f"level_by_level from {start}"]),
            f"**{hub[f'speed-up from {start}']:.1f}×**",
        ]
        for start in ("task:hub", "task:7")
    ]
    out += "\n" + table(["25k-edge hub, depth 3, limit 1000", "ANY SHORTEST", "level by level", "speed-up"], hub_rows)
    load_avg = data["machine"]["loadavg_at_start"][0]
    d = data["defaults"]
    note = (
        f"\nDefaults: {d['cpu_workers']} CPU workers, {d['cpu_queue']} waiting at most "
        f"{d['cpu_queue_wait_s']} s, {d['extraction_document_timeout_s']} s per document, quality checks of at "
        f"most {d['quality_max_items']} items, {d['quality_concurrency']} at a time. Loop lag: the worst lateness of a "
        f"5 ms timer in the submitting process while 4 calls run at once. Measured with load average "
        f"{load_avg:.1f} on {data['machine']['nproc']} cores. Reproduce: {command}\n"
    )
    return out + note
