"""Docs table: the OMPL reference per difficulty, both horizons, with and without the safety
layer, and the planners it was chosen from (``ompl_reference.json``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table
from bench.tables.marl_common import num, pct


def _cells(s: dict[str, Any]) -> list[str]:
    return [
        f"{s['episodes']}",
        pct(s["planned_share"]),
        pct(s["within_horizon_share"]),
        pct(s["no_time_limit_share"]),
        pct(s["collision_share"]),
        f"{num(s['planning_s_p50'])} / {num(s['planning_s_p95'])}",
    ]


HEADER = [
    "",
    "episodes",
    "planned",
    "solved within 75 steps",
    "solved, no time limit",
    "collision episodes",
    "planning CPU-s p50 / p95",
]


def render(results_dir: Path) -> str:
    data = load(results_dir, "ompl_reference")
    ref = data["reference"]
    rows = []
    for layer, key in (("without the layer", "without_layer"), ("with the layer", "with_layer")):
        summary = data[key]["summary"]
        for grade in ("all", "easy", "medium", "hard"):
            if grade in summary:
                rows.append([f"{ref['planner']}, {layer}: {grade}", *_cells(summary[grade])])
    compared = [
        [f"{name} ({c['config']['time_limit_s']:g} CPU-s)", *_cells(c["summary"]["all"])]
        for name, c in data["compared"].items()
    ]
    ev = data["eval_config"]
    return (
        "Reference (the planner with the most episodes solved within the horizon below), "
        f"{ev['episodes']} episodes from seed {ev['seed']}, {ref['time_limit_s']:g} CPU-s of planning each, "
        f"clearance {100 * ref['clearance']:.0f} cm, goal region {100 * ref['goal_radius']:.1f} cm, "
        f"{ref['resolution_rad']} rad per motion check:\n\n"
        + table(HEADER, rows)
        + f"\nPlanners compared on the first {data['compare_episodes']} of those episodes:\n\n"
        + table(HEADER, compared)
        + f'\nEach episode ran up to {data["long_horizon"]} steps; "within 75 steps" is success by step '
        f"{data['horizon']}. Machine: {data['machine']['cpu_model']}, load {data['machine']['load_average'][0]}. "
        f"Reproduce: `.venv/bin/{data['command']}`.\n"
    )
