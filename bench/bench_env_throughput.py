"""Environment throughput: ParallelEnv agent-steps/s against raw ``mj_step`` of the same model.

Both are measured in the same run on the same compiled model: "raw" advances the physics
by the same number of substeps per control step with constant controls and nothing else.
The overhead ratio is raw / env (target: 2x or less).

    .venv/bin/python bench/bench_env_throughput.py --out bench/results/env_throughput.json
"""

from __future__ import annotations

import argparse
import json
import platform
import time

import mujoco
import numpy as np

from services.core.results import add_output_options, output_path
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env


def measure(n_arms: int, mode: str, steps: int, seed: int) -> dict[str, float | int | str]:
    env = MultiUR5Env(EnvConfig(n_arms=n_arms, action_mode=mode, collision_termination=False))  # type: ignore[arg-type]
    rng = np.random.default_rng(seed)
    dim = env.action_space("ur5_0").shape[0]
    actions = rng.uniform(-0.3, 0.3, size=(steps, n_arms, dim))
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for k in range(steps):
        if not env.agents:
            env.reset()
        env.step({a: actions[k, i] for i, a in enumerate(env.agents)})
    env_s = time.perf_counter() - t0
    # raw physics of the same model and state distribution
    model, data = env.model, env.data
    env.reset(seed=seed)
    data.ctrl[:] = 0.1
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(model, data, nstep=env.config.substeps)
    raw_s = time.perf_counter() - t0
    env_rate = steps * n_arms / env_s
    raw_rate = steps * n_arms / raw_s
    return {
        "n_arms": n_arms,
        "action_mode": mode,
        "control_steps": steps,
        "substeps": env.config.substeps,
        "env_agent_steps_per_s": env_rate,
        "raw_mj_step_agent_steps_per_s": raw_rate,
        "overhead_ratio": raw_rate / env_rate,
    }


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--seed", type=int, default=0)
    add_output_options(parser, "env_throughput", flag="--out")
    args = parser.parse_args()
    args.out = output_path(args, "env_throughput")
    rows = [measure(n, mode, args.steps, args.seed) for n in (1, 2, 4) for mode in ("joint", "cylindrical")]
    for r in rows:
        print(
            f"N={r['n_arms']} {r['action_mode']:>11}: env {r['env_agent_steps_per_s']:8.0f} "
            f"agent-steps/s, raw {r['raw_mj_step_agent_steps_per_s']:8.0f}, "
            f"overhead {r['overhead_ratio']:.2f}x"
        )
    result = {
        "benchmark": "env_throughput",
        "machine": {"cpus": __import__("os").cpu_count(), "platform": platform.platform()},
        "mujoco": mujoco.__version__,
        "rows": rows,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
