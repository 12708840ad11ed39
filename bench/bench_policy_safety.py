"""A committed policy with and without the safety layer, on the evaluation episodes and on
the held-out range (``EvalConfig``), with its decision time per step as deployed.

    .venv/bin/python bench/bench_policy_safety.py --policy bench/results/policies/ur5x4_contested_s0 \\
        --safety-prediction kinematic --update-results

The layer is the one the artifact records (``deployment.safety_layer``), else the default
``SafetyConfig``; ``--safety-prediction`` chooses its look-ahead (``SafetyConfig.prediction``).
It writes ``policy_safety_<prediction>_s<training seed>.json`` (``var/bench/``, or
``bench/results/`` with ``--update-results``) after each evaluation. The decision time is
measured first, before the evaluations, so that it sees the machine as the run began.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path
from typing import Any, get_args

from services.core.results import add_output_options, output_flag, output_path
from services.marl.artifact import load_policy_artifact
from services.marl.config import EvalConfig, Prediction, SafetyConfig
from services.marl.evaluate import decision_timing, evaluate, machine, use_eval_threads
from services.marl.safety import deployed_safety


def result_name(layer: SafetyConfig, seed: int) -> str:
    """``policy_safety_<prediction>_s<seed>``: one result per look-ahead and training seed."""
    return f"policy_safety_{layer.prediction}_s{seed}"


def parser() -> argparse.ArgumentParser:
    out = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    out.add_argument("--policy", type=Path, required=True)
    out.add_argument(
        "--safety-prediction",
        choices=get_args(Prediction),
        default=None,
        help="The layer's look-ahead (default: the one the artifact records, else SafetyConfig's).",
    )
    add_output_options(out, "policy_safety_<prediction>_s<seed>")
    return out


def command(args: argparse.Namespace) -> str:
    """The command that reproduces a run, recorded in its result."""
    prediction = "" if args.safety_prediction is None else f" --safety-prediction {args.safety_prediction}"
    return f"python bench/bench_policy_safety.py --policy {args.policy}{prediction} {output_flag(args)}".rstrip()


def main() -> None:
    args = parser().parse_args()
    use_eval_threads()  # as deployed
    ev = EvalConfig()
    _, meta = load_policy_artifact(args.policy)
    layer = SafetyConfig.from_dict(deployed_safety(meta) or SafetyConfig().to_dict())
    if args.safety_prediction is not None:
        layer = dataclasses.replace(layer, prediction=args.safety_prediction)
    name = result_name(layer, int(meta["seed"]))
    cpu0 = time.process_time()
    out: dict[str, Any] = {
        "benchmark": "policy_safety",
        "policy": str(args.policy),
        "sha256": meta["sha256"],
        "trained_under_layer": bool(meta["train_config"].get("safety_layer")),
        "safety_layer": layer.to_dict(),
        "eval_config": ev.to_dict(),
        "command": command(args),
        "machine_before": machine(),
        "decision_time": decision_timing(args.policy, seed=ev.seed, safety=layer),
    }
    print("decision_time", out["decision_time"]["decision_ms"], flush=True)
    runs = [
        ("eval_with_layer", ev.seed, ev.episodes, layer),
        ("eval_without_layer", ev.seed, ev.episodes, None),
        ("holdout_with_layer", ev.holdout_seed, ev.holdout_episodes, layer),
        ("holdout_without_layer", ev.holdout_seed, ev.holdout_episodes, None),
    ]
    for key, seed, episodes, safety in runs:
        out[key] = evaluate(args.policy, episodes=episodes, seed=seed, safety=safety).to_dict()
        print(key, out[key]["success_rate"], out[key]["collision_rate"], flush=True)
        out["cpu_s"] = time.process_time() - cpu0
        out["machine"] = machine()
        output_path(args, name).write_text(json.dumps(out, indent=2))  # a long run keeps what it measured


if __name__ == "__main__":
    main()
