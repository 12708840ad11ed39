"""Disruption: a policy, unchanged and under the safety layer it is deployed with, when one
arm stops mid-episode and stays as an obstacle, and when the targets move mid-episode
(``services.marl.disruption``). The same evaluation episodes as the headline.

    .venv/bin/python bench/bench_disruption.py --policy bench/results/policies/ur5x4_contested \\
        --json bench/results/disruption.json
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from services.marl.artifact import load_policy_artifact
from services.marl.config import EvalConfig
from services.marl.disruption import KINDS, DisruptionConfig, run_disrupted
from services.marl.evaluate import PolicyController, eval_env_config, machine
from services.marl.safety import deployed_safety, install_safety_layer
from services.sim.env import MultiUR5Env


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", type=Path, required=True)
    parser.add_argument("--episodes", type=int, default=EvalConfig.episodes)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()
    ev = EvalConfig()
    model, meta = load_policy_artifact(args.policy)
    cfg = eval_env_config(meta["env_config"], n_arms=int(meta["env_config"]["n_arms"]), layout=None, tolerance=None)
    env = MultiUR5Env(cfg)
    layer = install_safety_layer(env, deployed_safety(meta))
    controller = PolicyController(model, env.possible_agents)
    cpu0 = time.process_time()
    results: dict[str, Any] = {}
    for kind in KINDS:
        results[kind] = run_disrupted(
            env,
            controller,
            DisruptionConfig(kind=kind),
            episodes=args.episodes,
            seed=ev.seed,  # type: ignore[arg-type]
        )
        print(kind, results[kind]["success_rate"], results[kind]["collision_rate"], flush=True)
    out = {
        "benchmark": "disruption",
        "policy": str(args.policy),
        "policy_sha256": meta["sha256"],
        "safety_layer": None if layer is None else layer.config.to_dict(),
        "env_config": cfg.to_dict(),
        "eval_seed": ev.seed,
        "results": results,
        "cpu_s": time.process_time() - cpu0,
        "machine": machine(),
        "command": f"python bench/bench_disruption.py --policy {args.policy} --episodes {args.episodes}"
        f" --json {args.json}",
    }
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
