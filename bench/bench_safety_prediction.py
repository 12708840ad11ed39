"""The safety layer's two look-ahead predictions on one policy, on the same episodes.

``rollout`` steps the held commands through the simulator on a snapshot; ``kinematic``
integrates the commanded joint velocities and checks the clearance at the predicted
configurations, with no physics step (``SafetyConfig.prediction``). For each: success and
collision episodes on the evaluation episodes (``EvalConfig``), and the time per control
step of the policy's decision for all arms plus the layer's check (thread CPU and wall,
p50 / p95, same run), so the cheaper prediction is judged by the collisions it lets
through as well as by its speed.

    .venv/bin/python bench/bench_safety_prediction.py --policy bench/results/policies/ur5x4_contested \\
        --update-results
"""

from __future__ import annotations

import dataclasses
import json
import time
from typing import Any, get_args

from bench.helpers import load_eval_policy, policy_command, policy_parser
from services.core.results import output_path
from services.marl.config import EvalConfig, Prediction, SafetyConfig
from services.marl.evaluate import decision_timing, evaluate, machine
from services.marl.safety import deployed_safety

NAME = "safety_prediction"
"""The result's name: ``var/bench/safety_prediction.json``, ``--update-results``: ``bench/results/``."""


def main() -> None:
    args = policy_parser(__doc__, NAME).parse_args()
    ev = EvalConfig()
    _, meta = load_eval_policy(args.policy)
    layer = SafetyConfig.from_dict(deployed_safety(meta) or SafetyConfig().to_dict())
    out: dict[str, Any] = {
        "benchmark": NAME,
        "policy": str(args.policy),
        "sha256": meta["sha256"],
        "episodes": args.episodes,
        "seed": ev.seed,
        "command": policy_command("bench_safety_prediction.py", args),
        "rows": {},
    }
    cpu0 = time.process_time()
    for prediction in get_args(Prediction):
        config = dataclasses.replace(layer, prediction=prediction)
        report = evaluate(args.policy, episodes=args.episodes, seed=ev.seed, safety=config).to_dict()
        timing = decision_timing(args.policy, seed=ev.seed, safety=config)
        out["rows"][prediction] = {"safety_layer": config.to_dict(), "eval": report, "decision_time": timing}
        print(prediction, report["success_rate"], report["collision_rate"], timing["decision_ms"], flush=True)
        out["cpu_s"], out["machine"] = time.process_time() - cpu0, machine()
        output_path(args, NAME).write_text(json.dumps(out, indent=2))  # after each: a long run keeps what it measured
    rows = out["rows"]
    if len(rows) == 2:
        layer_ms = {p: rows[p]["decision_time"]["safety_layer_ms"] for p in rows}
        out["layer_cpu_ratio_kinematic_to_rollout"] = {
            q: layer_ms["kinematic"][f"cpu_{q}"] / layer_ms["rollout"][f"cpu_{q}"] for q in ("p50", "p95")
        }
        output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
