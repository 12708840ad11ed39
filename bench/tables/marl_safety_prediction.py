"""Docs table: the safety layer's roll-out and kinematic predictions on one policy
(``safety_prediction.json``, ``bench/bench_safety_prediction.py``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table
from bench.tables.marl_common import pct


def render(results_dir: Path) -> str:
    data = load(results_dir, "safety_prediction")
    rows = []
    for name, r in data["rows"].items():
        ev, t = r["eval"], r["decision_time"]
        hard = ev.get("by_difficulty", {}).get("hard")
        layer, both = t["safety_layer_ms"], t["decision_ms"]
        rows.append(
            [
                name,
                pct(ev["success_rate"]),
                pct(ev["collision_rate"]),
                "" if hard is None else f"{pct(hard['success_rate'])} / {pct(hard['collision_rate'])}",
                f"{layer['cpu_p50']:.2f} / {layer['cpu_p95']:.2f}",
                f"{both['cpu_p50']:.2f} / {both['cpu_p95']:.2f}",
                f"{both['wall_p50']:.2f} / {both['wall_p95']:.2f}",
            ]
        )
    header = [
        "prediction",
        "success",
        "collision episodes",
        "hard: success / collisions",
        "layer check, CPU ms p50 / p95",
        "policy + layer per step, CPU ms p50 / p95",
        "policy + layer per step, wall ms p50 / p95",
    ]
    ratio = data.get("layer_cpu_ratio_kinematic_to_rollout")
    note = (
        ""
        if ratio is None
        else f" The kinematic check takes {ratio['p50']:.2f}x (p50) and {ratio['p95']:.2f}x (p95) the roll-out's "
        "CPU time in the same run."
    )
    return (
        table(header, rows)
        + f"\nPolicy `{Path(data['policy']).name}` under its layer, {data['episodes']} episodes from seed "
        f"{data['seed']}; times over 600 control steps (4 arms, thread CPU; wall on the shared machine, load "
        f"{data['machine']['load_average'][0]}).{note} Machine: {data['machine']['cpu_model']}. Reproduce: "
        f"`.venv/bin/{data['command']}`.\n"
    )
