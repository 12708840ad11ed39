"""Docs table: training throughput against SB3 SAC defaults (``training_throughput.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "training_throughput")
    rows = []
    for r in data["rows"]:
        rows.append(
            [
                r["name"],
                str(r["agents"]),
                str(r["threads"]),
                str(r["batch_size"]),
                str(r["net_arch"]),
                str(r.get("train_freq", 1)),
                f"{r['transitions']:.0f}",
                f"{r['transitions_per_cpu_s']:.0f}",
                f"{r['transitions_per_s']:.0f}",
                f"{r['cpu_speedup_vs_defaults']:.2f}x",
                f"{r['speedup_vs_defaults']:.2f}x",
            ]
        )
    header = [
        "run",
        "agents",
        "threads",
        "batch",
        "net",
        "train_freq",
        "transitions",
        "transitions / CPU-s",
        "transitions / wall-s",
        "vs defaults (CPU)",
        "vs defaults (wall)",
    ]
    return (
        table(header, rows) + f"\nEvery row learns from the same {data['transitions']} agent transitions. Reproduce: "
        f"`.venv/bin/python bench/bench_training_throughput.py --transitions {data['transitions']} --variants`.\n"
    )
