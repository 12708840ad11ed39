"""CPU time to collect demonstrations for the replay buffer (after Ha et al.), per demonstrator.

Fills a replay buffer the size of the training's with ``--episodes`` successful episodes of
each demonstrator, as ``TrainConfig.demo_episodes`` does at the start of a training run
(the same seeds: training seed + ``DEMO_SEED_OFFSET``), optionally under the safety layer.

    .venv/bin/python bench/bench_demonstrations.py --episodes 20 --update-results
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import torch

from services.core.results import add_output_options, output_flag, output_path
from services.marl.config import SafetyConfig, TrainConfig
from services.marl.demonstrations import add_demonstrations
from services.marl.evaluate import machine
from services.marl.train import DEMO_SEED_OFFSET, make_model
from services.marl.vec_env import AgentSlotVecEnv
from services.sim.env import MultiUR5Env

NAME = "demonstrations"
"""The result's name: ``var/bench/demonstrations.json``, ``--update-results``: ``bench/results/``."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--controllers", default="ompl,prioritised")
    parser.add_argument("--safety-layer", action="store_true")
    add_output_options(parser, NAME)
    args = parser.parse_args()
    torch.set_num_threads(1)
    cfg = TrainConfig(tensorboard=False, out_dir=Path("var/bench_demonstrations"))
    rows: dict[str, Any] = {}
    for controller in [c for c in args.controllers.split(",") if c]:
        model = make_model(cfg, AgentSlotVecEnv(MultiUR5Env(cfg.env), seed=cfg.seed))
        assert model.replay_buffer is not None
        rows[controller] = add_demonstrations(
            model.replay_buffer,
            cfg.env,
            controller=controller,
            episodes=args.episodes,
            seed=cfg.seed + DEMO_SEED_OFFSET,
            safety=SafetyConfig() if args.safety_layer else None,
        )
        print(json.dumps(rows[controller]), flush=True)
    out = {
        "benchmark": "demonstrations",
        "episodes": args.episodes,
        "safety_layer": SafetyConfig().to_dict() if args.safety_layer else None,
        "rows": rows,
        "machine": machine(),
        "command": f"python bench/bench_demonstrations.py --episodes {args.episodes} --controllers {args.controllers}"
        + (" --safety-layer" if args.safety_layer else "")
        + f" {output_flag(args)}",
    }
    output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
