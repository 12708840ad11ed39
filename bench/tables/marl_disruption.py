"""Docs table: disruptions mid-episode, the same policy and safety layer (``disruption.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table
from bench.tables.marl_common import pct

LABELS = {
    "stop_arm": "one arm stops and stays as an obstacle (the other arms' task)",
    "move_targets": "every target moves (the new targets)",
}


def render(results_dir: Path) -> str:
    data = load(results_dir, "disruption")
    rows = []
    for kind, r in data["results"].items():
        cfg = r["config"]
        rows.append(
            [
                LABELS.get(kind, kind),
                f"{cfg['first_step']}-{cfg['last_step']}",
                f"{r['disrupted_episodes']} of {r['episodes']}",
                pct(r["success_rate"]),
                pct(r["collision_rate"]),
            ]
        )
    header = ["disruption", "at step", "episodes disrupted", "success", "collision episodes"]
    layer = data["safety_layer"]
    return (
        table(header, rows)
        + f"\nPolicy `{data['policy']}`, safety layer {'on' if layer else 'off'}; episodes from seed "
        f"{data['eval_seed']} (an episode the team finished before the disruption step is not counted). "
        f"Reproduce: `.venv/bin/{data['command']}`.\n"
    )
