"""Disruption: a policy, unchanged and under the safety layer it is deployed with, when one
arm stops mid-episode and stays as an obstacle, and when the targets move mid-episode
(``services.marl.disruption``). The same evaluation episodes as the headline.

    .venv/bin/python bench/bench_disruption.py --policy bench/results/policies/ur5x4_contested \\
        --update-results
"""

from __future__ import annotations

import json
import time
from typing import Any

from bench.helpers import load_eval_policy, policy_command, policy_parser
from services.core.results import output_path
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.disruption import KINDS, DisruptionConfig, run_disrupted
from services.marl.evaluate import PolicyController, eval_env_config, machine
from services.marl.safety import deployed_safety, install_safety_layer
from services.sim.env import MultiUR5Env

NAME = "disruption"
"""The result's name: ``var/bench/disruption.json``, ``--update-results``: ``bench/results/``."""


def main() -> None:
    parser = policy_parser(__doc__, NAME)
    parser.add_argument(
        "--safety-layer",
        action="store_true",
        help="Run under the default safety layer even if the artifact records none.",
    )
    args = parser.parse_args()
    ev = EvalConfig()
    model, meta = load_eval_policy(args.policy)
    cfg = eval_env_config(meta["env_config"], n_arms=int(meta["env_config"]["n_arms"]), layout=None, tolerance=None)
    env = MultiUR5Env(cfg)
    recorded = deployed_safety(meta)
    layer = install_safety_layer(env, SafetyConfig() if args.safety_layer and recorded is None else recorded)
    controller = PolicyController(model, env.possible_agents)
    cpu0 = time.process_time()
    out: dict[str, Any] = {
        "benchmark": "disruption",
        "policy": str(args.policy),
        "policy_sha256": meta["sha256"],
        "safety_layer": None if layer is None else layer.config.to_dict(),
        "env_config": cfg.to_dict(),
        "eval_seed": ev.seed,
        "results": {},
        "command": policy_command("bench_disruption.py", args, *(["--safety-layer"] if args.safety_layer else [])),
    }
    for kind in KINDS:
        config = DisruptionConfig(kind=kind)
        out["results"][kind] = run_disrupted(env, controller, config, episodes=args.episodes, seed=ev.seed)
        print(kind, out["results"][kind]["success_rate"], out["results"][kind]["collision_rate"], flush=True)
        out["cpu_s"], out["machine"] = time.process_time() - cpu0, machine()
        output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
