"""Docs table: ingest and read speed of the graph service, from the benchmarks' JSON.

Rows come from ``ingest_throughput.json`` (bench_ingest_throughput.py),
``read_throughput.json`` (bench_read_throughput.py) and ``neo4j_driver_rust_ext.json``
(bench_neo4j_driver_rust_ext.py). Each row names the command that reproduces it; a
missed target says so.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table

HEADER = ["Benchmark", "Measured", "Target", "Reproduce"]


def _cmd(data: dict[str, Any]) -> str:
    return f"`{data['command']}`"


def _met(ok: bool) -> str:
    return "met" if ok else "**missed**"


def _load(data: dict[str, Any]) -> str:
    """The machine's load while the benchmark ran (2 cores shared with other jobs)."""
    loads = [m["loadavg_1m_after"] for ms in data["measurements"].values() for m in ms if "loadavg_1m_after" in m]
    loads += [
        m["loadavg_1m"]
        for per in data["measurements"].values()
        if isinstance(per, dict)
        for ms in per.values()
        for m in ms
        if "loadavg_1m" in m
    ]
    if not loads:
        return f"load {data['machine']['loadavg_at_start'][0]:.0f}"
    return f"load {min(loads):.0f}-{max(loads):.0f}"


def ingest_rows(data: dict[str, Any]) -> list[list[str]]:
    med = data["median_items_per_s"]
    p = data["parameters"]
    n = len(data["measurements"]["batched_full"])
    target = data["target_items_per_s"]
    sample = f"{p['sample_nodes']:,} nodes + {p['sample_edges']:,} edges"
    return [
        [
            f"Ingest, batched: {p['ingest_calls']} requests of {p['batch_items'] // 1000}k items "
            f"({p['nodes'] // 1000}k nodes, {p['edges'] // 1000}k edges), one transaction each, median of {n}",
            f"**{med['batched_full'] / 1000:.1f}k items/s** ({_load(data)})",
            f"≥ {target // 1000}k items/s: {_met(med['batched_full'] >= target)}",
            _cmd(data),
        ],
        [
            "Re-ingest of the same requests (every item unchanged)",
            f"{med['reingest_full'] / 1000:.1f}k items/s",
            "",
            "same run",
        ],
        [
            f"Same sample ({sample}), one transaction per item",
            f"{med['per_item_sample']:,.0f} items/s",
            "",
            "same run",
        ],
        [
            "Same sample, one transaction for all (same statements)",
            f"{med['batched_sample']:,.0f} items/s",
            "",
            "same run",
        ],
        [
            "Batched vs per item, same items and statements",
            f"**{data['ratio_batched_vs_per_item_same_sample']:.0f}×** (each repeat: "
            + ", ".join(f"{r:.0f}×" for r in data["ratio_batched_vs_per_item_same_sample_each_repeat"])
            + ")",
            "",
            "same run",
        ],
    ]


def read_rows(data: dict[str, Any]) -> list[list[str]]:
    med, ratios, targets = data["median"], data["ratios"], data["targets"]
    rows = []
    for conc in sorted(med, key=lambda c: int(c[1:])):
        t = med[conc]
        api, drv, hz = t["api_node"], t["driver_node"], t["api_healthz"]
        r = ratios[conc]
        target = ""
        if conc == "c8":
            absolute = api["throughput_rps"] >= targets["c8_rps"] and api["p99_ms"] <= targets["c8_p99_ms"]
            relative = r["api_node_vs_driver_node"] >= targets["c8_driver_ratio"]
            target = (
                f"≥ {targets['c8_rps']:,.0f} req/s with p99 ≤ {targets['c8_p99_ms']:.0f} ms: {_met(absolute)}; "
                f"or ≥ {targets['c8_driver_ratio']}× the driver: {_met(relative)}"
            )
        rows.append(
            [
                f"`GET /v1/nodes/{{id}}` under wrk, {conc[1:]} connection{'s' if conc != 'c1' else ''}",
                f"**{api['throughput_rps']:,.0f} req/s**, p50 {api['p50_ms']:.1f} ms, p99 {api['p99_ms']:.1f} ms "
                f"({_load(data)})",
                target,
                _cmd(data) if not rows else "same run",
            ]
        )
        rows.append(
            [
                f"the same Cypher through the async driver alone (the service's call), {conc[1:]} concurrent",
                f"{drv['throughput_rps']:,.0f} req/s, p50 {drv['p50_ms']:.1f} ms, p99 {drv['p99_ms']:.1f} ms",
                "",
                "same run",
            ]
        )
        if "driver_execute_query" in t:
            eq = t["driver_execute_query"]
            rows.append(
                [
                    f"the same Cypher through `driver.execute_query` (managed transaction), {conc[1:]} concurrent",
                    f"{eq['throughput_rps']:,.0f} req/s, p50 {eq['p50_ms']:.1f} ms, p99 {eq['p99_ms']:.1f} ms",
                    "",
                    "same run",
                ]
            )
        rows.append(
            [
                f"`GET /healthz` under wrk (no Neo4j), {conc[1:]} connection{'s' if conc != 'c1' else ''}",
                f"{hz['throughput_rps']:,.0f} req/s; API node read = **{r['api_node_vs_driver_node']:.2f}×** the "
                f"driver, {r['api_node_vs_api_healthz']:.2f}× `/healthz`",
                "",
                "same run",
            ]
        )
    return rows


def driver_rows(data: dict[str, Any]) -> list[list[str]]:
    r, w = data["ratio_rust_over_pure"], data["workload"]
    command = f"`.venv/bin/python {data['command'].removeprefix('python ')}`"
    return [
        [
            f"Driver Rust extension vs pure Python, {w['records']:,} records",
            f"{r['records_per_s']:.2f}× records/s ({r['records_per_client_cpu_s']:.2f}× per client CPU s); "
            f"round trips {r['round_trips_per_s']:.2f}×",
            "",
            command,
        ]
    ]


def render(results_dir: Path) -> str:
    ingest = load(results_dir, "ingest_throughput")
    read = load(results_dir, "read_throughput")
    rows = ingest_rows(ingest) + read_rows(read)
    rows += driver_rows(load(results_dir, "neo4j_driver_rust_ext"))
    note = (
        f"\nIngest measured {ingest['date'][:10]} and reads {read['date'][:10]} on {ingest['machine']['nproc']} "
        f"cores ({ingest['machine']['cpu_model']}), Neo4j {ingest['versions']['neo4j_server'].split()[2]} from the "
        f"local launcher, `neo4j` driver {ingest['versions']['neo4j']}; load is the 1-minute load average "
        "during the run.\n"
    )
    return table(HEADER, rows) + note
