"""Docs table: what each change to the 4-arm contested training did, one seed each.

Reads every ``learning_ablation_*.json`` (``bench/bench_learning.py``) and, second, the
headline's seed 0 (``learning_contested_s0.json``). The first row,
``learning_ablation_0_*``, is the reference; every other row names the options that set
it apart, generated from the recorded configurations.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from bench.tables.common import table
from bench.tables.marl_common import config_arguments, learning_command, pct

GLOB = "learning_ablation_*.json"
HEADLINE_SEED_0 = "learning_contested_s0"


def _changes(run: dict[str, Any], base: dict[str, Any] | None) -> list[str]:
    """The options that turn ``base``'s recorded configuration (``None``: today's
    defaults) into ``run``'s."""
    from services.marl.config import TrainConfig

    start = TrainConfig() if base is None else TrainConfig.from_dict(base["train_config"])
    return config_arguments(run["train_config"], start)


def _by_difficulty(final: dict[str, Any], level: str) -> str:
    row = final.get("by_difficulty", {}).get(level)
    return "n/a" if not row else f"{pct(row['success_rate'])} / {pct(row['collision_rate'])}"


def _spread(run: dict[str, Any]) -> str:
    spread = run["final_eval_by_distribution"]["spread"]
    return f"{pct(spread['success_rate'])} / {pct(spread['collision_rate'])}"


def render(results_dir: Path) -> str:
    paths = sorted(results_dir.glob(GLOB))
    if not paths:
        return "No ablation run has been recorded yet.\n"
    headline = results_dir / f"{HEADLINE_SEED_0}.json"
    if headline.is_file():
        paths.insert(1, headline)
    runs = [(p.stem, json.loads(p.read_text(encoding="utf-8"))) for p in paths]
    reference = runs[0][1]
    rows = []
    for _, run in runs:
        final = run["final_eval"]
        label = " ".join(f"`{o}`" for o in _changes(run, reference)) if run is not reference else "reference"
        rows.append(
            [
                label,
                str(run["seed"]),
                f"{run['train']['timesteps'] / 1000:.0f}k",
                f"{run['train_cpu_s'] / 60:.1f}",
                pct(final["success_rate"]),
                pct(final["collision_rate"]),
                _by_difficulty(final, "easy"),
                _by_difficulty(final, "hard"),
                _spread(run),
            ]
        )
    header = [
        "change (against the reference)",
        "seed",
        "transitions",
        "CPU min",
        "success",
        "collision episodes",
        "easy: success / collisions",
        "hard: success / collisions",
        "same policy on spread",
    ]
    ev = runs[0][1]["eval_config"]
    commands = "\n".join(learning_command(run, name) for name, run in runs)
    return (
        table(header, rows)
        + f"\nReference: `{' '.join(_changes(reference, None))}`. Final evaluation as in the headline"
        + f" ({ev['episodes']} episodes, seeds {ev['seed']}+). Reproduce the rows in order:\n\n```bash\n"
        + commands
        + "\n```\n"
    )
