"""Baselines on both target distributions, in the learned policy's evaluation harness.

Each baseline runs in its own action mode (``BASELINE_MODES``) with ``EvalConfig``'s
episodes and seeds; every row records the whole resolved environment configuration.
One row is what ``ikg marl baseline --kind K --target-distribution D --json`` prints.
``--kinds`` re-runs some baselines and keeps the other rows of ``--out``.

    .venv/bin/python bench/bench_baselines.py --out bench/results/baselines.json
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from services.marl.baselines import BASELINE_MODES, BASELINES
from services.marl.config import EvalConfig
from services.marl.evaluate import run_episodes
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env

DISTRIBUTIONS = ("contested", "spread")


def run(kind: str, distribution: str, ev: EvalConfig, n_arms: int) -> dict[str, Any]:
    cfg = EnvConfig(n_arms=n_arms, target_distribution=distribution, action_mode=BASELINE_MODES[kind])  # type: ignore[arg-type]
    env = MultiUR5Env(cfg)
    report = run_episodes(env, BASELINES[kind](env), episodes=ev.episodes, seed=ev.seed, controller_name=kind)
    return report.to_dict()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("bench/results/baselines.json"))
    parser.add_argument("--arms", type=int, default=EnvConfig.n_arms)
    parser.add_argument("--kinds", default=",".join(BASELINES), help="Comma-separated baselines to run.")
    args = parser.parse_args()
    kinds = [k for k in args.kinds.split(",") if k]
    unknown = sorted(set(kinds) - set(BASELINES))
    if unknown:
        parser.error(f"unknown baselines {unknown}; choose from {', '.join(BASELINES)}")
    ev = EvalConfig()
    fresh: dict[tuple[str, str], dict[str, Any]] = {}
    for distribution in DISTRIBUTIONS:
        for kind in kinds:
            row = run(kind, distribution, ev, args.arms)
            fresh[distribution, kind] = row
            print(
                f"{distribution:>9} {kind:>11}: success {row['success_rate']:.2f}"
                f" collisions {row['collision_rate']:.2f}",
                flush=True,
            )
    kept = json.loads(args.out.read_text())["rows"] if args.out.exists() else []
    # Rows of another arm count or other evaluation episodes are not comparable: dropped.
    kept = [r for r in kept if (r["n_arms"], r["episodes"], r["seed"]) == (args.arms, ev.episodes, ev.seed)]
    by_key = {(r["env_config"]["target_distribution"], r["controller"]): r for r in kept} | fresh
    order = [(d, k) for d in DISTRIBUTIONS for k in BASELINES]
    rows = [by_key[key] for key in order if key in by_key]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"benchmark": "baselines", "eval_config": ev.to_dict(), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
