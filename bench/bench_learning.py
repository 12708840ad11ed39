"""Learning benchmark: wall clock and transitions to 90% success, final 100-episode eval.

Trains shared-parameter SAC on N arms (compact layout) under a wall-clock budget, then
evaluates the deterministic policy on 100 seeded episodes (seeds 10_000+, never used
in training) and, with ``--flex``, on other arm counts and shuffled layouts without
retraining (the paper's flexibility property).

    .venv/bin/python bench/bench_learning.py --arms 4 --timesteps 600000 --budget-s 1800 \\
        --out-dir var/runs/learn4 --json bench/results/learning_4arms.json --flex
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from services.marl.callbacks import ProgressCallback
from services.marl.config import TrainConfig, default_env
from services.marl.evaluate import evaluate
from services.marl.train import train
from services.sim.scene import LayoutSpec


def first_at(rows: list[dict[str, float]], key: str, level: float) -> dict[str, float] | None:
    for row in rows:
        if row.get(key, 0.0) >= level:
            return row
    return None


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--arms", type=int, default=4)
    p.add_argument("--timesteps", type=int, default=600_000)
    p.add_argument("--budget-s", type=float, default=1800.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out-dir", type=Path, default=Path("var/runs/learn"))
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--flex", action="store_true")
    p.add_argument("--init-policy", type=Path, default=None)
    p.add_argument("--set", action="append", default=[], help="TrainConfig field=value (json)")
    p.add_argument("--env-set", action="append", default=[], help="EnvConfig field=value (json)")
    args = p.parse_args()

    env_changes = {k: json.loads(v) for k, v in (s.split("=", 1) for s in args.env_set)}
    changes: dict[str, Any] = {k: json.loads(v) for k, v in (s.split("=", 1) for s in args.set)}
    if "net_arch" in changes:
        changes["net_arch"] = tuple(changes["net_arch"])
    cfg = TrainConfig(
        env=default_env().with_(n_arms=args.arms, **env_changes),
        total_timesteps=args.timesteps,
        seed=args.seed,
        out_dir=args.out_dir,
        init_policy=args.init_policy,
    ).with_(**changes)
    t_start = time.perf_counter()

    def report(prog: dict[str, Any]) -> bool:
        print(
            json.dumps(
                {
                    k: prog[k]
                    for k in (
                        "timesteps",
                        "elapsed_s",
                        "success_rate",
                        "collision_rate",
                        "tolerance",
                        "eval_success_rate",
                        "eval_collision_rate",
                    )
                }
            ),
            flush=True,
        )
        return time.perf_counter() - t_start < args.budget_s

    result = train(cfg, callback=ProgressCallback(report, every=10_000))
    final = evaluate(result.artifact_path, n_arms=args.arms, episodes=args.episodes, seed=10_000)
    at90 = first_at(result.eval_curve, "success_rate", 0.9)
    out: dict[str, Any] = {
        "benchmark": "learning",
        "arms": args.arms,
        "seed": args.seed,
        "train_config": cfg.to_dict(),
        "train": {k: v for k, v in result.to_dict().items() if k not in ("curve",)},
        "budget_stopped": result.cancelled,
        "steps_to_90pct_eval_success": None if at90 is None else at90["timesteps"],
        "wall_s_to_90pct_eval_success": None if at90 is None else at90["wall_s"],
        "final_eval": final.to_dict(),
    }
    print(json.dumps(out["final_eval"]), flush=True)
    if args.flex:
        flex: list[dict[str, Any]] = []
        for n in (2, 3, 5):
            flex.append(evaluate(result.artifact_path, n_arms=n, episodes=args.episodes, seed=10_000).to_dict())
        for s in (1, 2):
            layout = LayoutSpec.compact(args.arms).shuffled(s)
            flex.append(
                evaluate(
                    result.artifact_path,
                    n_arms=args.arms,
                    episodes=args.episodes,
                    seed=10_000,
                    layout=layout,
                    layout_name=f"shuffled:{s}",
                ).to_dict()
            )
        out["flexibility"] = flex
        for row in flex:
            print(row["n_arms"], row["layout"], row["success_rate"], row["collision_rate"])
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=2, default=str))


if __name__ == "__main__":
    main()
