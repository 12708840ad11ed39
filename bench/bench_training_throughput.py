"""Training throughput: agent transitions learned per second, ours vs SB3 SAC defaults.

"Defaults" is ``SAC("MlpPolicy", env)`` on the single-arm Gymnasium view (batch 256,
[256, 256] networks, one update per transition, torch's default thread count).
"Ours" is the shared-parameter setting of ``TrainConfig``: 4 agent slots per vector step,
one batched update (batch 512) per vector step, [128, 128] networks, 1 torch thread.
Both run in the same process, one after the other, for the same number of agent
transitions (``--transitions``); gradient steps are counted by ``UpdateCounter``.

    .venv/bin/python bench/bench_training_throughput.py --out bench/results/training_throughput.json
"""

from __future__ import annotations

import argparse
import json
import os
import time
from typing import Any

import torch
from stable_baselines3 import SAC

from services.core.results import add_output_options, output_path
from services.marl.callbacks import UpdateCounter
from services.marl.config import TrainConfig
from services.marl.train import make_model
from services.marl.vec_env import AgentSlotVecEnv
from services.sim.env import MultiUR5Env
from services.sim.single_arm import SingleUR5Env


def timed_learn(model: SAC, transitions: int, warmup: int) -> dict[str, float]:
    model.learn(total_timesteps=warmup)  # fills learning_starts, JIT-free warm-up
    counter = UpdateCounter(learning_starts=0, gradient_steps=int(model.gradient_steps))
    n0 = model.num_timesteps
    t0, c0 = time.perf_counter(), time.process_time()
    model.learn(total_timesteps=transitions, reset_num_timesteps=False, callback=counter)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    done = model.num_timesteps - n0
    return {
        "transitions": float(done),
        "updates": float(counter.updates),
        "wall_s": wall,
        "cpu_s": cpu,
        "transitions_per_s": done / wall,
        "updates_per_s": counter.updates / wall,
        "transitions_per_cpu_s": done / cpu,
    }


def sb3_defaults(transitions: int, seed: int) -> dict[str, Any]:
    torch.set_num_threads(os.cpu_count() or 1)
    env = SingleUR5Env(TrainConfig().env.with_(n_arms=1))
    model = SAC("MlpPolicy", env, seed=seed, verbose=0, device="cpu")
    row = timed_learn(model, transitions, warmup=200)
    row.update(
        name="sb3_sac_defaults_1_arm",
        threads=torch.get_num_threads(),
        batch_size=256,
        net_arch=[256, 256],
        agents=1,
    )
    return row


def ours(transitions: int, seed: int, **changes: Any) -> dict[str, Any]:
    cfg = TrainConfig(seed=seed, tensorboard=False, learning_starts=200).with_(**changes)
    torch.set_num_threads(cfg.torch_threads)
    venv = AgentSlotVecEnv(MultiUR5Env(cfg.env.with_(seed=seed)), seed=seed)
    model = make_model(cfg, venv)
    row = timed_learn(model, transitions, warmup=400)
    row.update(
        name="shared_sac_4_arms",
        threads=cfg.torch_threads,
        batch_size=cfg.batch_size,
        net_arch=list(cfg.net_arch),
        agents=cfg.env.n_arms,
        train_freq=cfg.train_freq,
        gradient_steps=cfg.gradient_steps,
    )
    return row


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--transitions", type=int, default=6000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--variants", action="store_true", help="also threads/batch variants")
    add_output_options(parser, "training_throughput", flag="--out")
    args = parser.parse_args()
    args.out = output_path(args, "training_throughput")
    load_before = os.getloadavg()
    base = sb3_defaults(args.transitions, args.seed)
    rows = [base, ours(args.transitions, args.seed)]
    if args.variants:
        rows.append(ours(args.transitions, args.seed, torch_threads=2))
        rows.append(ours(args.transitions, args.seed, net_arch=(256, 256)))
        rows.append(ours(args.transitions, args.seed, batch_size=256))
        rows.append(ours(args.transitions, args.seed, train_freq=2, batch_size=1024))
    for r in rows:
        r["speedup_vs_defaults"] = r["transitions_per_s"] / base["transitions_per_s"]
        r["cpu_speedup_vs_defaults"] = r["transitions_per_cpu_s"] / base["transitions_per_cpu_s"]
        print(
            f"{r['name']:>24} thr={r['threads']} batch={r['batch_size']} net={r['net_arch']}"
            f" tf={r.get('train_freq', 1)}: {r['transitions_per_s']:7.1f} tr/s,"
            f" {r['updates_per_s']:6.1f} upd/s, x{r['speedup_vs_defaults']:.2f} wall,"
            f" x{r['cpu_speedup_vs_defaults']:.2f} per CPU-s"
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "benchmark": "training_throughput",
        "transitions": args.transitions,
        "train_config": TrainConfig(seed=args.seed).to_dict(),
        "rows": rows,
        "load_avg_before_after": [list(load_before), list(os.getloadavg())],
        "command": "python bench/bench_training_throughput.py --transitions " + str(args.transitions),
    }
    args.out.write_text(json.dumps(payload, indent=2))


if __name__ == "__main__":
    main()
