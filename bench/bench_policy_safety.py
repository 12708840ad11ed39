"""A committed policy with and without the safety layer, on the evaluation episodes and on
the held-out range (``EvalConfig``), with its decision time per step.

    .venv/bin/python bench/bench_policy_safety.py --policy bench/results/policies/ur5x4_contested_s0 \\
        --json bench/results/policy_safety_s0.json
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from services.marl.artifact import load_policy_artifact
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.evaluate import decision_timing, evaluate, machine
from services.marl.safety import deployed_safety


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", type=Path, required=True)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()
    ev = EvalConfig()
    _, meta = load_policy_artifact(args.policy)
    layer = SafetyConfig.from_dict(deployed_safety(meta) or SafetyConfig().to_dict())
    cpu0 = time.process_time()
    out: dict[str, Any] = {"benchmark": "policy_safety", "policy": str(args.policy), "sha256": meta["sha256"]}
    ranges = {"eval": (ev.seed, ev.episodes), "holdout": (ev.holdout_seed, ev.holdout_episodes)}
    for name, (seed, episodes) in ranges.items():
        for tag, safety in (("with_layer", layer), ("without_layer", None)):
            report = evaluate(args.policy, episodes=episodes, seed=seed, safety=safety).to_dict()
            out[f"{name}_{tag}"] = report
            print(name, tag, report["success_rate"], report["collision_rate"], flush=True)
    out["decision_time"] = decision_timing(args.policy, seed=ev.seed)
    out["eval_config"] = ev.to_dict()
    out["cpu_s"] = time.process_time() - cpu0
    out["machine"] = machine()
    out["command"] = f"python bench/bench_policy_safety.py --policy {args.policy} --json {args.json}"
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
