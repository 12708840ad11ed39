"""Commit a policy artifact under ``bench/results/policies/`` with the evaluation it carries.

``--results`` is the JSON that evaluated it (``bench_learning.py``: its deployed final
evaluation and held-out range; ``bench_policy_safety.py``: with the layer it records).

    .venv/bin/python bench/commit_policy.py --policy var/runs/safe_finetune_s0 \\
        --results bench/results/learning_safe_finetune_s0.json --to bench/results/policies/ur5x4_contested
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from services.marl.artifact import commit_policy, evaluation_record


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", type=Path, required=True)
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--to", type=Path, required=True)
    args = parser.parse_args()
    data = json.loads(args.results.read_text())
    if data.get("benchmark") == "policy_safety":
        report, holdout = data["eval_with_layer"], data.get("holdout_with_layer")
    else:
        report, holdout = data["final_eval"], data.get("final_eval_holdout")
    record = evaluation_record(report, holdout=holdout, results_json=args.results.name)
    print(commit_policy(args.policy, args.to, record))


if __name__ == "__main__":
    main()
