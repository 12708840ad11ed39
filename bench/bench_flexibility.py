"""Flexibility of a trained policy, unchanged: the 4-arm compact cell, then 2, 3, 5 and 8
arms and three 4-arm layouts never used in training, each graded easy / medium / hard
(the evaluation of ``bench_learning.py --flex``, here for an existing artifact).

    .venv/bin/python bench/bench_flexibility.py --policy bench/results/policies/ur5x4_contested_s0 \\
        --json bench/results/flexibility_contested_s0.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from bench.bench_learning import flexibility
from services.marl.artifact import resolve_artifact
from services.marl.config import EvalConfig
from services.marl.evaluate import evaluate


def main(argv: list[str] | None = None) -> int:
    defaults = EvalConfig()
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", type=Path, required=True, help="Artifact dir, .json or .zip.")
    p.add_argument("--episodes", type=int, default=defaults.episodes, help="Episodes per setting.")
    p.add_argument("--seed", type=int, default=defaults.seed, help="First evaluation seed.")
    p.add_argument("--json", type=Path, required=True, dest="json_out", help="Result JSON path.")
    args = p.parse_args(argv)
    ev = EvalConfig(episodes=args.episodes, seed=args.seed)
    meta = json.loads(resolve_artifact(args.policy)[1].read_text())
    distribution = str(meta["env_config"]["target_distribution"])
    compact = evaluate(args.policy, episodes=ev.episodes, seed=ev.seed).to_dict()
    rows = [compact, *flexibility(args.policy, ev, distribution, int(meta["env_config"]["n_arms"]))]
    for row in rows:
        print(row["n_arms"], row["layout"], row["success_rate"], row["collision_rate"], flush=True)
    out = {
        "benchmark": "flexibility",
        "policy": str(args.policy),
        "eval_config": ev.to_dict(),
        "target_distribution": distribution,
        "rows": rows,
        "command": "python bench/bench_flexibility.py " + " ".join(argv if argv is not None else sys.argv[1:]),
    }
    args.json_out.parent.mkdir(parents=True, exist_ok=True)
    args.json_out.write_text(json.dumps(out, indent=2, default=str))
    print(f"wrote {args.json_out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
