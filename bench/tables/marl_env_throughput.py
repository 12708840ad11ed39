"""Docs table: environment step throughput against raw ``mj_step`` (``env_throughput.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "env_throughput")
    rows = [
        [
            str(r["n_arms"]),
            r["action_mode"],
            f"{r['env_agent_steps_per_s']:.0f}",
            f"{r['raw_mj_step_agent_steps_per_s']:.0f}",
            f"{r['overhead_ratio']:.2f}x",
        ]
        for r in data["rows"]
    ]
    header = ["arms", "action mode", "env agent-steps/s", "raw `mj_step` agent-steps/s", "overhead (raw/env)"]
    steps = data["rows"][0]["control_steps"]
    return table(header, rows) + f"\nReproduce: `.venv/bin/python bench/bench_env_throughput.py --steps {steps}`.\n"
