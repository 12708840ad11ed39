"""Docs table: the headline recipe over 3 training seeds under a 30 CPU-min budget, each
seed's final policy with and without the safety layer, and its learning curve.

Reads every ``learning_contested_30min_s*.json`` (``bench/bench_learning.py``, one per
seed): the periodic evaluation (20 episodes from ``TrainConfig.eval_seed``, without the
layer) read at 10, 20 and 30 CPU-min (``curve_at_cpu_s``), and the final evaluations on
the headline episodes and the held-out range, as trained (without the layer) and with the
``--safety-*`` layer the run records.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bench.tables.common import table
from bench.tables.marl_common import SEEDS_GLOB, headline_runs, learning_command, mean_spread, pct, stop_reason

CURVE_MIN = (10, 20, 30)
"""CPU minutes at which the learning curve is shown (``bench_learning.CURVE_CPU_S``)."""
FINALS = (
    ("final_eval", "headline episodes, without the layer"),
    ("final_eval_other_layer", "headline episodes, with the layer"),
    ("final_eval_holdout", "held-out episodes, without the layer"),
    ("final_eval_holdout_other_layer", "held-out episodes, with the layer"),
)


def _at(run: dict[str, Any], minutes: int) -> dict[str, Any] | None:
    row: dict[str, Any] | None = (run.get("curve_at_cpu_s") or {}).get(f"{60.0 * minutes}")
    return row if row is not None and run["train_cpu_s"] >= 60 * minutes else None


def _curve_cell(row: dict[str, Any] | None) -> str:
    if row is None:
        return "not reached"
    return f"{pct(row['success_rate'])} / {pct(row['collision_rate'])} ({row['timesteps'] / 1000:.0f}k)"


def _rates(report: dict[str, Any]) -> str:
    return f"{pct(report['success_rate'])} / {pct(report['collision_rate'])}"


def _seed_row(run: dict[str, Any]) -> list[str]:
    timing = run["decision_time"]["decision_ms"]
    return [
        f"seed {run['seed']}",
        f"{run['train']['timesteps'] / 1000:.0f}k",
        f"{run['train_cpu_s'] / 60:.1f} / {run['train_wall_s'] / 60:.1f} ({stop_reason(run)})",
        *(_curve_cell(_at(run, m)) for m in CURVE_MIN),
        *(_rates(run[key]) for key, _ in FINALS),
        f"{timing['cpu_p50']:.2f} / {timing['cpu_p95']:.2f}",
    ]


def _mean_row(runs: list[dict[str, Any]]) -> list[str]:
    def spread(reports: list[dict[str, Any] | None]) -> str:
        if not reports or any(r is None for r in reports):
            return ""
        done = [r for r in reports if r is not None]
        success = mean_spread([r["success_rate"] for r in done])
        return f"{success} / {mean_spread([r['collision_rate'] for r in done])}"

    return [
        f"**mean +- sd over {len(runs)} seeds**",
        f"{sum(r['train']['timesteps'] for r in runs) / len(runs) / 1000:.0f}k",
        f"{sum(r['train_cpu_s'] for r in runs) / len(runs) / 60:.1f} / "
        f"{sum(r['train_wall_s'] for r in runs) / len(runs) / 60:.1f}",
        *(spread([_at(r, m) for r in runs]) for m in CURVE_MIN),
        *(spread([r[key] for r in runs]) for key, _ in FINALS),
        "",
    ]


def render(results_dir: Path) -> str:
    runs = headline_runs(results_dir, SEEDS_GLOB)
    if not runs:
        return "No run of the headline recipe under a 30 CPU-min budget has been recorded.\n"
    layers = {r["train_config"]["safety"]["prediction"] for r in runs}
    header = [
        "training seed",
        "transitions",
        "CPU / wall min (stopped by)",
        *(f"periodic eval at {m} CPU-min: success / collisions (transitions)" for m in CURVE_MIN),
        *(label for _, label in FINALS),
        "decision with the layer, CPU ms p50 / p95",
    ]
    rows = [_seed_row(r) for r in runs] + [_mean_row(runs)]
    machines = sorted({f"{r['machine']['cpu_model']} ({r['machine']['cpus']} cores)" for r in runs})
    loads = [v for r in runs for v in (r["machine"]["load_average"][0], r["machine"]["load_after"][0])]
    text = table(header, rows)
    ev, tc = runs[0]["eval_config"], runs[0]["train_config"]
    text += (
        f"\nEach seed's final policy (the last model; none is selected). The layer is the {', '.join(sorted(layers))} "
        f"prediction of the safety layer. Success / collision episodes; the periodic evaluation is "
        f"{tc['eval_episodes']} episodes from seed {tc['eval_seed']} without the layer, the final ones "
        f"{ev['episodes']} episodes from seed {ev['seed']} and {ev['holdout_episodes']} held-out episodes from seed "
        f"{ev['holdout_seed']} ({tc['env']['n_arms']} arms, {tc['env']['target_distribution']} targets, "
        f"{tc['env']['horizon']} steps). Budget {runs[0]['budget']['cpu_s'] / 60:.0f} CPU-min of process CPU time "
        f"per seed, the seeds run together on {', '.join(machines)} shared with other jobs (load average "
        f"{min(loads):.1f}-{max(loads):.1f} at the starts and ends). Decision: the policy for all arms plus the "
        "layer's check per control step, thread CPU time. Reproduce:\n\n```bash\n"
    )
    text += "\n".join(learning_command(r, r["_name"]) for r in runs) + "\n```\n"
    return text
