"""README table: the policies, unchanged, on other arm counts and on unseen layouts.

Reads ``learning_random_layout_s0.json`` (``bench_learning.py --layout-randomisation
--flex``) and ``flexibility_contested_s0.json`` (``bench_flexibility.py`` on the
fixed-layout seed-0 headline policy).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

try:  # run as bench/readme_tables.py (bench/ on sys.path) or imported from the repo root
    from tables.common import load, table
    from tables.marl_common import pct
except ImportError:
    from bench.tables.common import load, table
    from bench.tables.marl_common import pct

TARGET = 0.85


def _key(row: dict[str, Any]) -> tuple[int, str]:
    return int(row["n_arms"]), str(row["layout"])


def _cell(row: dict[str, Any] | None) -> str:
    return "n/a" if row is None else f"{pct(row['success_rate'])} / {pct(row['collision_rate'])}"


def _hard(row: dict[str, Any] | None) -> str:
    hard = (row or {}).get("by_difficulty", {}).get("hard")
    return "n/a" if not hard else f"{pct(hard['success_rate'])} of {hard['episodes']:.0f}"


def render(results_dir: Path) -> str:
    randomised = load(results_dir, "learning_random_layout_s0")
    fixed = load(results_dir, "flexibility_contested_s0")
    ours = {_key(r): r for r in [randomised["final_eval"], *randomised.get("flexibility", [])]}
    theirs = {_key(r): r for r in fixed["rows"]}
    rows = []
    for key in sorted(set(ours) | set(theirs), key=lambda k: (k[1] != "compact", k[0], k[1])):
        n, layout = key
        name = f"{n} arms, {'compact' if layout == 'compact' else 'unseen layout ' + layout.split(':')[-1]}"
        rows.append([name, _cell(theirs.get(key)), _cell(ours.get(key)), _hard(ours.get(key))])
    zero_shot = [r for k, r in ours.items() if k != (4, "compact")]
    met = bool(zero_shot) and all(r["success_rate"] >= TARGET for r in zero_shot)
    cfg = randomised["train_config"]
    env = cfg["env"]
    header = [
        "setting (contested targets)",
        "fixed-layout policy, seed 0: success / collisions",
        "layout-randomised policy, seed 0: success / collisions",
        "randomised: success on hard episodes",
    ]
    return (
        table(header, rows)
        + f"\nTarget ≥ {TARGET:.0%} success zero-shot on every other setting: {'met' if met else '**missed**'}. "
        + f"Training layouts: spacing {env['layout_spacing_min']}-{env['layout_spacing_max']} m, base jitter "
        + f"±{env['layout_jitter']} m, yaw ±{env['layout_yaw_jitter']:.2f} rad, {env['n_arms']} arms per episode; "
        + f"{randomised['train']['timesteps']:,} transitions. Unseen layouts: `LayoutSpec.compact(4).shuffled(s)`. "
        + f"{randomised['eval_config']['episodes']} episodes per setting, seeds {randomised['eval_config']['seed']}+. "
        + "Reproduce: `python bench/bench_learning.py --seed 0 --demo-episodes "
        + f"{cfg['demo_episodes']} --layout-randomisation --flex --budget-cpu-s {randomised['budget']['cpu_s']:.0f} "
        + f"--budget-wall-s {randomised['budget']['wall_s']:.0f} --out var/runs/random_layout_s0 "
        + "--json bench/results/learning_random_layout_s0.json` and "
        + f"`{fixed['command'].replace('python ', '.venv/bin/python ', 1)}`\n"
    )
