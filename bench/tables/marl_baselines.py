"""Docs table: the baselines on both target distributions (``baselines.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table
from bench.tables.marl_common import baseline_label, num, pct


def render(results_dir: Path) -> str:
    data = load(results_dir, "baselines")
    rows = []
    for r in data["rows"]:
        env = r["env_config"]
        rows.append(
            [
                env["target_distribution"],
                baseline_label(r["controller"]),
                env["action_mode"],
                "on" if r["extra"].get("safety_layer") else "off",
                pct(r["success_rate"]),
                pct(r["collision_rate"]),
                pct(r["mean_reach_rate"]),
                num(r["mean_time_to_reach_s"]),
                num(r["mean_success_time_s"]),
            ]
        )
    ev = data["eval_config"]
    header = [
        "targets",
        "baseline",
        "action mode",
        "safety layer",
        "success",
        "collision episodes",
        "arms reached",
        "time to reach (s)",
        "time to success (s)",
    ]
    return (
        table(header, rows) + f"\n{ev['episodes']} episodes each, seeds {ev['seed']}+, 4 arms. Reproduce: "
        "`.venv/bin/python bench/bench_baselines.py` (all rows) or one row with "
        "`ikg marl baseline --kind KIND --target-distribution TARGETS [--safety-layer] --json`. "
        "The OMPL reference is in its own table.\n"
    )
