"""Docs table: CPU time to collect demonstrations per demonstrator (``demonstrations.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "demonstrations")
    rows = []
    for name, r in data["rows"].items():
        relabel = (
            f"{r['action_mode']}, relabelled to {r['relabelled_to']}" if r.get("relabelled_to") else r["action_mode"]
        )
        rows.append(
            [
                name,
                relabel,
                f"{r['episodes_stored']} of {r['episodes_attempted']}",
                f"{r['transitions']}",
                f"{r['cpu_s']:.1f}",
                f"{r['cpu_s'] / max(r['episodes_stored'], 1):.2f}",
            ]
        )
    header = [
        "demonstrator",
        "action mode",
        "successful episodes kept",
        "transitions",
        "CPU-s",
        "CPU-s per kept episode",
    ]
    layer = "under the safety layer" if data["safety_layer"] else "without the safety layer"
    return (
        table(header, rows) + f"\nContested targets, 4 arms, {layer}, the training's demonstration seeds. Machine: "
        f"{data['machine']['cpu_model']}. Reproduce: `.venv/bin/{data['command']}`.\n"
    )
