"""Docs table: worst-case requests against a real server, /healthz meanwhile, process pool vs
Celery on the same work, and the hub neighbourhood (bench_worst_case_latency.py)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table


def _cell(row: dict[str, float]) -> str:
    return f"{row['p50_ms']:.0f} ms / {row['loop_lag_max_ms_4_concurrent']:.0f} ms"


def _hub(row: dict[str, float]) -> str:
    return f"{row['median_s']:.2f} s, {row['db_hits']:,} hits"


def _healthz(row: dict[str, float], *, bold: bool = False) -> str:
    if not row["samples"]:
        return "no request started"
    p99 = f"**{row['p99_ms']:.0f} ms**" if bold else f"{row['p99_ms']:.0f} ms"
    return f"p50 {row['p50_ms']:.0f} ms, p99 {p99}, max {row['max_ms']:.0f} ms ({row['samples']} requests)"


def _loads(values: list[float]) -> str:
    return " / ".join(f"{v:.1f}" for v in values)


def _responsiveness(resp: dict[str, Any]) -> str:
    rows = [
        [
            f"4 × {name}",
            ", ".join(str(s) for s in got["statuses"]),
            f"{got['max_s']:.2f} s",
            _healthz(got["healthz_meanwhile"]),
        ]
        for name, got in resp["requests"].items()
    ]
    idle, during = resp["healthz_idle"], resp["healthz_during"]
    rows.append(["idle server", "", "", _healthz(idle)])
    rows.append(["all of the above, and the pauses between", "", "", _healthz(during, bold=True)])
    header = ["Requests at once (default settings)", "Statuses", "Slowest answer", "`/healthz` meanwhile"]
    out = table(header, rows)
    slowest = max(got["max_s"] for got in resp["requests"].values())
    bound_s, p99_ms = resp["targets"]["bound_s"], resp["targets"]["healthz_p99_ms"]
    bound = "met" if slowest <= bound_s else "**missed**"
    p99 = "met" if during["p99_ms"] <= p99_ms else "**missed**"
    out += (
        f"\nTargets: every request answered or refused within {bound_s:g} s: {bound} (slowest {slowest:.2f} s); "
        f"`/healthz` p99 ≤ {p99_ms:g} ms during the requests: {p99} ({during['p99_ms']:.0f} ms). "
        f"Load average (1, 5, 15 min) {_loads(resp['loadavg']['before'])} before the requests and "
        f"{_loads(resp['loadavg']['after'])} after them.\n"
    )
    return out


def render(results_dir: Path) -> str:
    data = load(results_dir, "worst_case_latency")
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    out = _responsiveness(data["responsiveness"])
    if "offload" in data:  # a run with --only may leave a section out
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
    machine = data["machine"]
    d = data["defaults"]
    note = (
        f"\nDefaults: {d['cpu_workers']} CPU workers, {d['cpu_queue']} waiting at most "
        f"{d['cpu_queue_wait_s']} s, {d['extraction_document_timeout_s']} s per document, quality checks of at "
        f"most {d['quality_max_items']} items, {d['quality_concurrency']} at a time."
        + (
            " Loop lag: the worst lateness of a 5 ms timer in the submitting process while 4 calls run at once."
            if "offload" in data
            else ""
        )
        + f" Measured on {machine['nproc']} cores "
        f"({machine['cpu_model']}), shared with other work: load average {machine['loadavg_at_start'][0]:.1f} "
        f"at the start. Reproduce: {command}\n"
    )
    return out + note
