"""A committed policy with and without the safety layer, on the evaluation episodes and on
the held-out range (``EvalConfig``), with its decision time per step.

    .venv/bin/python bench/bench_policy_safety.py --policy bench/results/policies/ur5x4_contested_s0 \\
        --update-results

It writes ``policy_safety_s<training seed>.json`` (``var/bench/``, or ``bench/results/`` with
``--update-results``) after each evaluation.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from services.core.results import add_output_options, output_flag, output_path
from services.marl.artifact import load_policy_artifact
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.evaluate import decision_timing, evaluate, machine, use_eval_threads
from services.marl.safety import deployed_safety


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", type=Path, required=True)
    add_output_options(parser, "policy_safety_s<seed>")
    args = parser.parse_args()
    use_eval_threads()  # as deployed
    ev = EvalConfig()
    _, meta = load_policy_artifact(args.policy)
    layer = SafetyConfig.from_dict(deployed_safety(meta) or SafetyConfig().to_dict())
    cpu0 = time.process_time()
    out: dict[str, Any] = {
        "benchmark": "policy_safety",
        "policy": str(args.policy),
        "sha256": meta["sha256"],
        "trained_under_layer": bool(meta["train_config"].get("safety_layer")),
    }
    out["eval_config"] = ev.to_dict()
    name = f"policy_safety_s{meta['seed']}"
    out["command"] = f"python bench/bench_policy_safety.py --policy {args.policy} {output_flag(args)}"
    runs = [
        ("eval_with_layer", ev.seed, ev.episodes, layer),
        ("eval_without_layer", ev.seed, ev.episodes, None),
        ("holdout_with_layer", ev.holdout_seed, ev.holdout_episodes, layer),
        ("holdout_without_layer", ev.holdout_seed, ev.holdout_episodes, None),
    ]
    for name, seed, episodes, safety in runs:
        out[name] = evaluate(args.policy, episodes=episodes, seed=seed, safety=safety).to_dict()
        print(name, out[name]["success_rate"], out[name]["collision_rate"], flush=True)
        if name == "eval_without_layer":
            out["decision_time"] = decision_timing(args.policy, seed=ev.seed)
        out["cpu_s"] = time.process_time() - cpu0
        out["machine"] = machine()
        output_path(args, name).write_text(json.dumps(out, indent=2))  # a long run keeps what it measured


if __name__ == "__main__":
    main()
