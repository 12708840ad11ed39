"""A look-ahead planner: the expert that demonstrates coordination (after Ha et al.,
CoRL 2020, who put BiRRT plans in SAC's replay buffer).

Before each episode it simulates candidate schedules on a snapshot of the same
environment and then plays the best one. A schedule is the prioritised rule
(``services.marl.baselines.PrioritisedController``) under one priority order and one
clearance, so who waits for whom is chosen per episode instead of fixed by the arm's
index. With ``EnvConfig.right_of_way`` it makes the chosen order the episode's right of
way, so what its demonstrations do is what the agents observe. It sees the future
through the simulator: it is a demonstrator and a reference, not a decentralised
controller, and the results name it ``planned``.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np

from services.marl.baselines import FloatArray, Obs, PrioritisedController
from services.sim.env import EnvSnapshot, MultiUR5Env

CLEARANCES: tuple[float, ...] = (0.2, 0.14)
"""Centre-line clearances (m) tried for each order: the first is the safer one."""


@dataclass(frozen=True)
class Rollout:
    """How one candidate schedule played out in simulation."""

    order: tuple[int, ...]
    clearance: float
    success: bool
    collision: bool
    reached: int
    steps: int

    def rank(self) -> tuple[float, ...]:
        """Smaller is better: success, then fewer steps; failing that, no collision,
        then more arms at their targets."""
        if self.success:
            return (0.0, self.steps)
        return (1.0, float(self.collision), -self.reached, self.steps)


def candidate_orders(n: int, limit: int, rng: np.random.Generator) -> list[tuple[int, ...]]:
    """Every priority order when there are at most ``limit``, else the index order and
    ``limit - 1`` distinct random ones."""
    identity = tuple(range(n))
    if n <= 1:
        return [identity]
    every = list(itertools.permutations(range(n)))
    if len(every) <= limit:
        return every
    picked = {identity}
    while len(picked) < limit:
        picked.add(tuple(int(i) for i in rng.permutation(n)))
    return [identity, *sorted(picked - {identity})]


class PlannedController:
    """Simulate up to ``max_orders`` priority orders x ``CLEARANCES`` and play the first
    schedule that succeeds (the index order first), else the best failure."""

    def __init__(
        self, env: MultiUR5Env, *, max_orders: int = 24, seed: int = 0, gain: float = 4.0, pan_gain: float = 4.0
    ) -> None:
        if env.config.action_mode == "joint":
            raise ValueError("the planner commands task-space velocities (cylindrical or task mode)")
        self.env = env
        self.max_orders = max_orders
        self.gain, self.pan_gain = gain, pan_gain
        self._rng = np.random.default_rng(seed)
        self.chosen: Rollout | None = None
        self.rollouts = 0
        self._play = PrioritisedController(env, gain=gain, pan_gain=pan_gain)

    def reset(self) -> None:
        env = self.env
        snap = env.snapshot()
        best: Rollout | None = None
        for order, clearance in itertools.product(candidate_orders(env.n, self.max_orders, self._rng), CLEARANCES):
            trial = self._simulate(order, clearance, snap)
            if best is None or trial.rank() < best.rank():
                best = trial
            if trial.success:
                break
        assert best is not None
        self.chosen = best
        if env.config.right_of_way:  # the agents see the order the demonstration follows
            env.set_right_of_way(best.order)
        self._play = self._rule(best.order, best.clearance)
        self._play.reset()

    def _rule(self, order: tuple[int, ...], clearance: float) -> PrioritisedController:
        return PrioritisedController(self.env, clearance=clearance, order=order, gain=self.gain, pan_gain=self.pan_gain)

    def _simulate(self, order: tuple[int, ...], clearance: float, start: EnvSnapshot) -> Rollout:
        """Play one schedule from ``start`` to the episode's end, then go back to it.

        The simulation runs without the env's action filter (a safety layer the planner
        does not know of, like any controller): it plans, the layer guards what it plays."""
        env = self.env
        ctrl = self._rule(order, clearance)
        ctrl.reset()
        obs = env.observe()
        info: dict[str, Any] = {}
        steps = 0
        guard, env.action_filter = env.action_filter, None
        try:
            while env.agents:
                obs, _, _, _, infos = env.step(ctrl(obs))
                info, steps = infos[env.possible_agents[0]], steps + 1
        finally:
            env.restore(start)
            env.action_filter = guard
        self.rollouts += 1
        reached = sum(bool(i["reached"]) for i in infos.values())
        return Rollout(order, clearance, bool(info["team_success"]), bool(info["team_collision"]), reached, steps)

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        return self._play(obs)
