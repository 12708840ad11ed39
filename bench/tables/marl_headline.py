"""Docs table: the 4-arm contested headline over training seeds, against the baselines.

Reads every ``learning_contested_s*.json`` (``bench/bench_learning.py``, one per seed)
and the contested rows of ``baselines.json``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import load, table
from bench.tables.marl_common import baseline_label, headline_runs, learning_command, mean_spread, num, pct


def _to90(run: dict[str, Any]) -> str:
    steps = run.get("steps_to_90pct_eval_success")
    if steps is None:
        return "not reached"
    return f"{steps / 1000:.0f}k / {run['cpu_s_to_90pct_eval_success'] / 60:.1f} CPU-min"


def render(results_dir: Path) -> str:
    runs = headline_runs(results_dir)
    header = [
        "controller",
        "transitions",
        "CPU / wall (min)",
        "to 90 % (periodic eval)",
        "success",
        "collision episodes",
        "time to reach (s)",
        "time to success (s)",
        "same policy on spread",
    ]
    rows = []
    for run in runs:
        final = run["final_eval"]
        spread = run["final_eval_by_distribution"]["spread"]
        rows.append(
            [
                f"shared SAC, seed {run['seed']}",
                f"{run['train']['timesteps'] / 1000:.0f}k",
                f"{run['train_cpu_s'] / 60:.1f} / {run['train_wall_s'] / 60:.1f}",
                _to90(run),
                pct(final["success_rate"]),
                pct(final["collision_rate"]),
                num(final["mean_time_to_reach_s"]),
                num(final["mean_success_time_s"]),
                f"{pct(spread['success_rate'])} / {pct(spread['collision_rate'])}",
            ]
        )
    if runs:
        finals = [r["final_eval"] for r in runs]
        rows.append(
            [
                f"**shared SAC, mean +- sd over {len(runs)} seeds**",
                "",
                "",
                "",
                mean_spread([f["success_rate"] for f in finals]),
                mean_spread([f["collision_rate"] for f in finals]),
                "",
                "",
                "",
            ]
        )
    spread_policy = results_dir / "spread_policy_on_contested.json"
    if spread_policy.is_file():
        sp = load(results_dir, "spread_policy_on_contested")
        meta = load(results_dir / "policies" / "ur5x4", "policy")
        rows.append(
            [
                "shared SAC trained on `spread` (`bench/results/policies/ur5x4`)",
                f"{meta['metrics']['timesteps'] / 1000:.0f}k",
                "",
                "",
                pct(sp["success_rate"]),
                pct(sp["collision_rate"]),
                num(sp["mean_time_to_reach_s"]),
                num(sp["mean_success_time_s"]),
                "",
            ]
        )
    for b in load(results_dir, "baselines")["rows"]:
        if b["env_config"]["target_distribution"] != "contested":
            continue
        rows.append(
            [
                f"baseline: {baseline_label(b['controller'])} ({b['env_config']['action_mode']} mode)",
                "",
                "",
                "",
                pct(b["success_rate"]),
                pct(b["collision_rate"]),
                num(b["mean_time_to_reach_s"]),
                num(b["mean_success_time_s"]),
                "",
            ]
        )
    text = table(header, rows)
    if runs:
        ev = runs[0]["eval_config"]
        text += (
            f"\nFinal evaluation: {ev['episodes']} deterministic episodes, seeds {ev['seed']}+, 4 arms,"
            ' contested targets ("same policy on spread": success / collisions on the spread'
            " distribution, same seeds). Reproduce each seed's row:\n\n```bash\n"
            + "\n".join(learning_command(r, f"learning_contested_s{r['seed']}") for r in runs)
            + "\n```\n"
            + "\nThe `spread`-trained row: `ikg marl eval --policy bench/results/policies/ur5x4"
            " --target-distribution contested --json`; the baseline rows: "
            "`.venv/bin/python bench/bench_baselines.py`.\n"
        )
    else:
        text += "\nNo headline run has been recorded yet.\n"
    return text
