"""Baselines on both target distributions, in the learned policy's evaluation harness.

Each baseline runs in its own action mode (``BASELINE_MODES``) with ``EvalConfig``'s
episodes and seeds; every row records the whole resolved environment configuration.
One row is what ``ikg marl baseline --kind K --target-distribution D [--safety-layer] --json``
prints. ``--kinds``, ``--distributions`` and ``--layer`` re-run some rows and keep the
others of ``--out``. The OMPL reference's rows come from ``bench/bench_ompl_reference.py``.

    .venv/bin/python bench/bench_baselines.py --out bench/results/baselines.json
    .venv/bin/python bench/bench_baselines.py --distributions contested --layer on \\
        --kinds scripted,cartesian,cylindrical,prioritised,planned
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from services.core.results import add_output_options, output_path
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.evaluate import baseline_report
from services.marl.registry import BASELINE_MODES, BASELINES
from services.marl.safety import install_safety_layer
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env

DISTRIBUTIONS = ("contested", "spread")
LAYERS = {"off": (False,), "on": (True,), "both": (False, True)}


def run(kind: str, distribution: str, ev: EvalConfig, n_arms: int, layer: bool) -> dict[str, Any]:
    cfg = EnvConfig(n_arms=n_arms, target_distribution=distribution, action_mode=BASELINE_MODES[kind])  # type: ignore[arg-type]
    env = MultiUR5Env(cfg)
    guard = install_safety_layer(env, SafetyConfig() if layer else None)
    return baseline_report(env, kind, ev, guard).to_dict()


def row_key(row: dict[str, Any]) -> tuple[str, str, bool]:
    """(distribution, controller, under the safety layer); rows from before the layer ran without."""
    return (row["env_config"]["target_distribution"], row["controller"], bool(row["extra"].get("safety_layer")))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_output_options(parser, "baselines", flag="--out")
    parser.add_argument("--arms", type=int, default=EnvConfig.n_arms)
    parser.add_argument(
        "--kinds",
        default=",".join(k for k in BASELINES if k != "ompl"),
        help="Comma-separated baselines to run (ompl: bench/bench_ompl_reference.py).",
    )
    parser.add_argument("--distributions", default=",".join(DISTRIBUTIONS))
    parser.add_argument("--layer", choices=sorted(LAYERS), default="both", help="Without, with or both.")
    args = parser.parse_args()
    args.out = output_path(args, "baselines")
    kinds = [k for k in args.kinds.split(",") if k]
    unknown = sorted(set(kinds) - set(BASELINES))
    if unknown:
        parser.error(f"unknown baselines {unknown}; choose from {', '.join(BASELINES)}")
    ev = EvalConfig()
    for distribution in [d for d in args.distributions.split(",") if d]:
        for kind in kinds:
            for layer in LAYERS[args.layer]:
                row = run(kind, distribution, ev, args.arms, layer)
                save(args.out, ev, row, args.arms)  # row by row: a long run keeps what it measured
                print(
                    f"{distribution:>9} {kind:>11} layer={layer}: success {row['success_rate']:.2f}"
                    f" collisions {row['collision_rate']:.2f}",
                    flush=True,
                )


def save(out: Path, ev: EvalConfig, row: dict[str, Any], arms: int) -> None:
    """Put ``row`` into ``out`` in place of the row it repeats, in the fixed order."""
    kept = json.loads(out.read_text())["rows"] if out.exists() else []
    # Rows of another arm count or other evaluation episodes are not comparable: dropped.
    kept = [r for r in kept if (r["n_arms"], r["episodes"], r["seed"]) == (arms, ev.episodes, ev.seed)]
    by_key = {row_key(r): r for r in kept} | {row_key(row): row}
    order = [(d, k, layer) for d in DISTRIBUTIONS for k in BASELINES for layer in (False, True)]
    rows = [by_key[key] for key in order if key in by_key]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"benchmark": "baselines", "eval_config": ev.to_dict(), "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
