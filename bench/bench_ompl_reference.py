"""The OMPL reference: what a centralised, privileged classical planner achieves per episode.

First the planners of ``services.marl.motion.ompl_planner`` are compared on the first
``--compare-episodes`` evaluation episodes with ``--compare-time-s`` of planning each;
the one that solves the most within the horizon (then the fastest) becomes the
reference. The reference then plans every ``EvalConfig`` episode with ``--time-s``, and
each plan is played twice in the same environment: without and with the safety layer
(the same plans, cached by episode). Every episode runs to ``--long-horizon`` steps, so
one run gives both figures per difficulty: the share solved within the 75-step horizon
(success by step 75 is the same event as in a 75-step episode: the dynamics up to then
are identical) and the share solved with no time limit. Planning time is process CPU
time per episode (p50 / p95).

    .venv/bin/python bench/bench_ompl_reference.py --update-results
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from typing import Any

import numpy as np

from services.core.results import add_output_options, output_flag, output_path
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.evaluate import machine
from services.marl.motion.ompl_planner import PLANNERS, OmplConfig, PlanResult
from services.marl.motion.reference import OmplReferenceController
from services.marl.safety import install_safety_layer
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env

NAME = "ompl_reference"
"""The result's name: ``var/bench/ompl_reference.json``, ``--update-results``: ``bench/results/``."""


def play(env: MultiUR5Env, controller: OmplReferenceController, seeds: list[int], horizon: int) -> list[dict[str, Any]]:
    """One row per episode: difficulty, plan, success step (or None), collision."""
    rows = []
    for seed in seeds:
        env.reset(seed=seed)
        grade = env.difficulty()
        controller.reset()
        obs = env.observe()
        success_step = None
        collision = False
        info: dict[str, Any] = {}
        while env.agents:
            obs, _, _, _, infos = env.step(controller(obs))
            info = infos[env.possible_agents[0]]
            collision = collision or bool(info["team_collision"])
            if info["team_success"]:
                success_step = int(info["step"])
        plan = controller.plans[-1]
        rows.append(
            {
                "seed": seed,
                "difficulty": grade,
                "planned": plan.solved,
                "planning_s": plan.planning_s,
                "path_duration_s": plan.duration_s,
                "reason": plan.reason,
                "success_step": success_step,
                "collision": collision,
                "within_horizon": success_step is not None and success_step <= horizon,
                "no_time_limit": success_step is not None,
            }
        )
        print(json.dumps(rows[-1]), flush=True)
    return rows


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per difficulty and over all: shares and planning time."""

    def stats(part: list[dict[str, Any]]) -> dict[str, Any]:
        times = [r["planning_s"] for r in part]
        return {
            "episodes": len(part),
            "planned_share": float(np.mean([r["planned"] for r in part])),
            "within_horizon_share": float(np.mean([r["within_horizon"] for r in part])),
            "no_time_limit_share": float(np.mean([r["no_time_limit"] for r in part])),
            "collision_share": float(np.mean([r["collision"] for r in part])),
            "planning_s_p50": float(np.percentile(times, 50)),
            "planning_s_p95": float(np.percentile(times, 95)),
        }

    out = {"all": stats(rows)}
    for grade in ("easy", "medium", "hard"):
        part = [r for r in rows if r["difficulty"] == grade]
        if part:
            out[grade] = stats(part)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--arms", type=int, default=EnvConfig.n_arms)
    parser.add_argument("--time-s", type=float, default=OmplConfig.time_limit_s)
    parser.add_argument("--compare-episodes", type=int, default=30)
    parser.add_argument("--compare-time-s", type=float, default=3.0)
    parser.add_argument("--long-horizon", type=int, default=250, help="Steps each episode may run (10 s).")
    parser.add_argument("--planners", default=",".join(PLANNERS))
    add_output_options(parser, NAME)
    args = parser.parse_args()
    ev = EvalConfig()
    horizon = EnvConfig().horizon
    env = MultiUR5Env(EnvConfig(n_arms=args.arms, action_mode="joint", horizon=args.long_horizon))
    cpu0 = time.process_time()
    compared: dict[str, Any] = {}
    seeds = [ev.seed + k for k in range(args.compare_episodes)]
    for name in [p for p in args.planners.split(",") if p]:
        config = OmplConfig(planner=name, time_limit_s=args.compare_time_s)  # type: ignore[arg-type]
        rows = play(env, OmplReferenceController(env, config), seeds, horizon)
        compared[name] = {"config": config.to_dict(), "summary": summary(rows)}
    best = max(
        compared,
        key=lambda p: (
            compared[p]["summary"]["all"]["within_horizon_share"],
            -compared[p]["summary"]["all"]["planning_s_p50"],
        ),
    )
    reference = replace(OmplConfig(), planner=best, time_limit_s=args.time_s)  # type: ignore[arg-type]
    cache: dict[bytes, PlanResult] = {}
    seeds = [ev.seed + k for k in range(ev.episodes)]
    plain = play(env, OmplReferenceController(env, reference, cache=cache), seeds, horizon)
    layer = install_safety_layer(env, SafetyConfig())
    guarded = play(env, OmplReferenceController(env, reference, cache=cache), seeds, horizon)
    out: dict[str, Any] = {
        "benchmark": "ompl_reference",
        "eval_config": ev.to_dict(),
        "env_config": env.config.to_dict(),
        "horizon": horizon,
        "long_horizon": args.long_horizon,
        "compared": compared,
        "compare_episodes": args.compare_episodes,
        "reference": reference.to_dict(),
        "without_layer": {"summary": summary(plain), "episodes": plain},
        "with_layer": {
            "summary": summary(guarded),
            "episodes": guarded,
            "safety_layer": SafetyConfig().to_dict(),
            "safety_stats": None if layer is None else layer.stats.summary(),
        },
        "cpu_s": time.process_time() - cpu0,
        "machine": machine(),
        "command": f"python bench/bench_ompl_reference.py --time-s {args.time_s:g} --compare-episodes "
        f"{args.compare_episodes} --compare-time-s {args.compare_time_s:g} {output_flag(args)}",
    }
    print(json.dumps({"best": best, "reference": out["without_layer"]["summary"]}), flush=True)
    output_path(args, NAME).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
