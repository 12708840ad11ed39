"""Disruptions mid-episode, the paper's self-adjusting / healing capability.

* ``stop_arm``: at a random step one random arm stops (its commands are replaced by 0,
  so its velocity servos hold it) and stays where it is, an obstacle for the others.
* ``move_targets``: at a random step every target is drawn anew (as Ha et al. move the
  targets), around the flanges where they are.

The controller and the safety layer are the ones of the undisturbed evaluation and are
not told. What is measured is the arms that still have a task: whether they all hold
within tolerance for ``hold_steps`` consecutive steps after the disruption (the stopped
arm excluded), and whether any contact happens.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from services.marl.evaluate import Controller
from services.sim.env import MultiUR5Env

DisruptionKind = Literal["stop_arm", "move_targets"]
KINDS: tuple[DisruptionKind, ...] = ("stop_arm", "move_targets")


@dataclass(frozen=True)
class DisruptionConfig:
    kind: DisruptionKind = "stop_arm"
    first_step: int = 10
    """Earliest control step of the disruption."""
    last_step: int = 30
    """Latest control step of the disruption (the episode keeps its 75-step horizon)."""
    seed: int = 0
    """Seeds the draw of the step and the arm."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class _Freeze:
    """Zeroes the stopped arms' commands, before the safety layer (which then predicts
    with the stopped arm standing still, as it will)."""

    def __init__(self, env: MultiUR5Env, arm: int) -> None:
        self.inner, self.arm = env.action_filter, arm

    def __call__(self, act: NDArray[np.float64]) -> NDArray[np.float64]:
        act = act.copy()
        act[self.arm] = 0.0
        return act if self.inner is None else self.inner(act)


def run_disrupted(
    env: MultiUR5Env, controller: Controller, config: DisruptionConfig, *, episodes: int, seed: int
) -> dict[str, Any]:
    """Episodes ``seed, seed + 1, ...`` with one disruption each; the others' outcomes."""
    rng = np.random.default_rng(config.seed)
    guard = env.action_filter
    rows = []
    for k in range(episodes):
        env.reset(seed=seed + k)
        grade = env.difficulty()
        controller.reset()
        at = int(rng.integers(config.first_step, config.last_step + 1))
        arm = int(rng.integers(env.n))
        obs = env.observe()
        hold = 0
        success = collision = disrupted = False
        active = np.ones(env.n, dtype=bool)
        try:
            while env.agents:
                if env._step == at and not disrupted:
                    disrupted = True
                    if config.kind == "stop_arm":
                        env.action_filter = _Freeze(env, arm)
                        active[arm] = False
                    else:
                        env.move_targets()
                        hold = 0
                        obs = env.observe()
                obs, _, _, _, infos = env.step(controller(obs))
                collision = collision or any(i["collision"] for i in infos.values())
                reached = np.array([infos[a]["reached"] for a in env.possible_agents[: env.n]])
                hold = hold + 1 if reached[active].all() else 0
                if disrupted and hold >= env.config.hold_steps:
                    success = True
                    break
        finally:
            env.action_filter = guard
        rows.append(
            {
                "seed": seed + k,
                "difficulty": grade,
                "step": at,
                "arm": arm,
                "disrupted": disrupted,
                "success": success,
                "collision": collision,
            }
        )
    done = [r for r in rows if r["disrupted"]]
    return {
        "config": config.to_dict(),
        "episodes": episodes,
        "disrupted_episodes": len(done),
        "success_rate": float(np.mean([r["success"] for r in done])) if done else None,
        "collision_rate": float(np.mean([r["collision"] for r in done])) if done else None,
        "rows": rows,
    }
