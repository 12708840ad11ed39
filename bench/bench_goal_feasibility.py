"""How many evaluation episodes have a collision-free goal configuration at all.

The contested sampler keeps targets 12 cm apart but does not check that the arms can
stand at their targets together. For each episode (``EvalConfig`` seeds) this solves
each arm's position IK from ``--ik-starts`` start poses (the episode's own, then random
perturbations), keeps the solutions free of contact with the table, and searches their
combinations for one in which no two arms touch. An episode without one cannot succeed
whatever the controller: the share of episodes with one is a ceiling on success.

    .venv/bin/python bench/bench_goal_feasibility.py --update-results
"""

from __future__ import annotations

import argparse
import itertools
import json
import time
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from services.core.results import add_output_options, output_flag, output_path
from services.marl.config import EvalConfig
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.ik import solve_position_ik
from services.sim.targets import DIFFICULTIES

IK_TOLERANCE = 5e-3
"""An IK solution counts when its flange is this close (m) to the target."""
PERTURBATION = np.array([0.5, 0.8, 0.8, 1.5, 1.5, 1.5])
"""Largest random offset (rad) per joint of the perturbed IK start poses."""

NAME = "goal_feasibility"
"""The result's name: ``var/bench/goal_feasibility.json``, ``--update-results``: ``bench/results/``."""


def _contacts(env: MultiUR5Env, scratch: mujoco.MjData, qpos: NDArray[np.float64]) -> NDArray[np.int64]:
    """Owning arms of every touching contact pair at ``qpos`` (-1: table or obstacle)."""
    scratch.qpos[:] = qpos
    mujoco.mj_forward(env.model, scratch)
    geoms = scratch.contact.geom[: scratch.ncon]
    touching = scratch.contact.dist[: scratch.ncon] <= 0.0
    return np.asarray(env.geom_arm[geoms[touching]])


def _arm_solutions(
    env: MultiUR5Env, scratch: mujoco.MjData, arm: int, starts: int, rng: np.random.Generator
) -> list[NDArray[np.float64]]:
    """Goal joint vectors of ``arm`` that reach its target and touch nothing but air."""
    start = env.data.qpos.copy()
    qadr = env.qadr[arm]
    found = []
    for k in range(starts):
        scratch.qpos[:] = start
        if k:
            scratch.qpos[qadr] += rng.uniform(-1, 1, 6) * PERTURBATION
        q, err = solve_position_ik(
            env.model, scratch, qadr=qadr, dadr=env.dadr[arm], site_id=int(env.flange_ids[arm]), target=env.targets[arm]
        )
        if err >= IK_TOLERANCE:
            continue
        alone = start.copy()
        alone[qadr] = q
        if not np.any(_contacts(env, scratch, alone) == arm):
            found.append(q)
    return found


def goal_configuration_exists(env: MultiUR5Env, starts: int, rng: np.random.Generator) -> bool:
    scratch = mujoco.MjData(env.model)
    solutions = [_arm_solutions(env, scratch, i, starts, rng) for i in range(env.n)]
    if not all(solutions):
        return False
    qpos = env.data.qpos.copy()
    for combo in itertools.product(*solutions):
        for i, q in enumerate(combo):
            qpos[env.qadr[i]] = q
        if len(_contacts(env, scratch, qpos)) == 0:
            return True
    return False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--arms", type=int, default=EnvConfig.n_arms)
    parser.add_argument("--ik-starts", type=int, default=32)
    add_output_options(parser, NAME)
    args = parser.parse_args()
    ev = EvalConfig()
    env = MultiUR5Env(EnvConfig(n_arms=args.arms))
    rng = np.random.default_rng(0)
    counts: dict[str, dict[str, int]] = {d: {"episodes": 0, "feasible": 0} for d in DIFFICULTIES}
    t0 = time.process_time()
    for k in range(ev.episodes):
        env.reset(seed=ev.seed + k)
        level = counts[env.difficulty()]
        level["episodes"] += 1
        level["feasible"] += goal_configuration_exists(env, args.ik_starts, rng)
    total = sum(c["feasible"] for c in counts.values())
    out: dict[str, Any] = {
        "benchmark": "goal_feasibility",
        "eval_config": ev.to_dict(),
        "env_config": env.config.to_dict(),
        "ik_starts": args.ik_starts,
        "feasible_share": total / ev.episodes,
        "by_difficulty": counts,
        "cpu_s": time.process_time() - t0,
        "command": f"python bench/bench_goal_feasibility.py --ik-starts {args.ik_starts} {output_flag(args)}",
    }
    print(json.dumps({k: out[k] for k in ("feasible_share", "by_difficulty", "cpu_s")}), flush=True)
    output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
