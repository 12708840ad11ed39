"""Docs table: the policies, unchanged, on other arm counts and on unseen layouts.

Reads ``learning_random_layout_s0.json`` (``bench_learning.py --layout-randomisation
--flex``), ``learning_random_arms_s0.json`` (the same with ``--arms 5 --min-arms 2``: 2 to 5
arms drawn per episode) and ``flexibility_contested_s0.json`` (``bench_flexibility.py`` on
the fixed-layout seed-0 headline policy).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table
from bench.tables.marl_common import learning_command, pct
from services.marl.config import TrainConfig

TARGET = 0.85


def _key(row: dict[str, Any]) -> tuple[int, str]:
    return int(row["n_arms"]), str(row["layout"])


def _cell(row: dict[str, Any] | None) -> str:
    return "n/a" if row is None else f"{pct(row['success_rate'])} / {pct(row['collision_rate'])}"


def _hard(row: dict[str, Any] | None) -> str:
    hard = (row or {}).get("by_difficulty", {}).get("hard")
    return "n/a" if not hard else f"{pct(hard['success_rate'])} of {hard['episodes']:.0f}"


def _rows_of(result: dict[str, Any]) -> dict[tuple[int, str], dict[str, Any]]:
    return {_key(r): r for r in [result["final_eval"], *result.get("flexibility", [])]}


def _zero_shot_met(rows: dict[tuple[int, str], dict[str, Any]]) -> bool:
    others = [r for k, r in rows.items() if k != (4, "compact")]
    return bool(others) and all(r["success_rate"] >= TARGET for r in others)


def _reproduce(result: dict[str, Any], name: str) -> str:
    return f"`{learning_command(result, name, flex=True)}`"


def _transitions(train: dict[str, Any]) -> str:
    """Slot-steps, and the transitions actually stored when some arms sat episodes out."""
    stored = train.get("stored_transitions")
    shown = f"{train['timesteps']:,} vector-slot steps"
    return shown if stored is None else f"{shown}, {stored:,} transitions stored with the demonstrations"


def _curriculum_note(result: dict[str, Any]) -> str:
    """Says so when a run's curriculum watched something other than today's default."""
    metric = TrainConfig.from_dict(result["train_config"]).curriculum_metric
    return "" if metric == TrainConfig().curriculum_metric else f" (curriculum on {metric})"


def render(results_dir: Path) -> str:
    randomised = load(results_dir, "learning_random_layout_s0")
    arms = load(results_dir, "learning_random_arms_s0")
    fixed = load(results_dir, "flexibility_contested_s0")
    ours, mixed = _rows_of(randomised), _rows_of(arms)
    theirs = {_key(r): r for r in fixed["rows"]}
    rows = []
    for key in sorted(set(ours) | set(mixed) | set(theirs), key=lambda k: (k[1] != "compact", k[0], k[1])):
        n, layout = key
        name = f"{n} arms, {'compact' if layout == 'compact' else 'unseen layout ' + layout.split(':')[-1]}"
        rows.append([name, _cell(theirs.get(key)), _cell(ours.get(key)), _hard(ours.get(key)), _cell(mixed.get(key))])
    env, arms_env = randomised["train_config"]["env"], arms["train_config"]["env"]
    header = [
        "setting (contested targets)",
        "fixed-layout policy, seed 0: success / collisions",
        f"layout-randomised policy, seed 0{_curriculum_note(randomised)}: success / collisions",
        "layout-randomised: success on hard episodes",
        f"layouts and {arms_env['min_arms']}-{arms_env['n_arms']} arms randomised, seed 0{_curriculum_note(arms)}:"
        " success / collisions",
    ]
    status = {True: "met", False: "**missed**"}
    return (
        table(header, rows)
        + f"\nTarget ≥ {TARGET:.0%} success zero-shot on every other setting: "
        + f"{status[_zero_shot_met(ours)]} by the layout-randomised policy, "
        + f"{status[_zero_shot_met(mixed)]} by the one that also saw 2-5 arms. "
        + f"Training layouts: spacing {env['layout_spacing_min']}-{env['layout_spacing_max']} m, base jitter "
        + f"±{env['layout_jitter']} m, yaw ±{env['layout_yaw_jitter']:.2f} rad; {env['n_arms']} arms per episode "
        + f"({randomised['train']['timesteps']:,} transitions), or {arms_env['min_arms']} to {arms_env['n_arms']} "
        + f"drawn per episode ({_transitions(arms['train'])}). "
        + "Unseen layouts: `LayoutSpec.compact(4).shuffled(s)`. "
        + f"{randomised['eval_config']['episodes']} episodes per setting, seeds {randomised['eval_config']['seed']}+. "
        + f"Reproduce: {_reproduce(randomised, 'learning_random_layout_s0')}, "
        + f"{_reproduce(arms, 'learning_random_arms_s0')} and "
        + f"`{fixed['command'].replace('python ', '.venv/bin/python ', 1)}`\n"
    )
