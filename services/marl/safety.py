"""A safety layer for any controller: speed and separation monitoring (after ISO/TS 15066).

Before each control step it predicts whether, over ``lookahead_steps`` control steps, two
arms would come closer than ``clearance`` (or an arm would touch the table): either by
rolling the commanded actions out on a snapshot of the same simulator
(``MultiUR5Env.snapshot`` / ``advance`` / ``restore``; ``prediction="rollout"``) or from
the forward kinematics of the commanded joint velocities, ``q + k dt qdot`` at the end of
each look-ahead step (``prediction="kinematic"``: no physics step, only the clearance
check at each predicted configuration). If so it scales the command of the
pair's lower-priority arm down through ``scales`` (0 stops it) until the prediction is
clear, then the higher-priority arm's if stopping the other is not enough. A pair already
inside the clearance may move apart but not closer. The controller never learns of it:
the layer is the env's ``action_filter``, so the policy, a baseline, the evaluation and
the worker's evaluation all run under it the same way, and so does a robot-side
controller that runs the exported ONNX actor (docs/marl.md).

The policy artifact records the layer it is deployed with (``deployment.safety_layer``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from services.marl.config import SafetyConfig
from services.marl.motion.clearance import ClearanceChecker
from services.sim.env import MultiUR5Env

FloatArray = NDArray[np.float64]
__all__ = ["SafetyConfig", "SafetyLayer", "deployed_safety", "install_safety_layer"]


@dataclass
class SafetyStats:
    """How often the layer stepped in (reset with the env's episodes by the caller)."""

    steps: int = 0
    interventions: int = 0
    stops: int = 0
    predictions: int = 0

    def summary(self) -> dict[str, float]:
        """Counts and the share of control steps the layer changed."""
        return {
            "steps": self.steps,
            "interventions": self.interventions,
            "intervention_share": self.interventions / self.steps if self.steps else 0.0,
            "stopped_arm_steps": self.stops,
            "predictions": self.predictions,
        }


class SafetyLayer:
    """The env's ``action_filter``: ``install(env)`` puts it in place."""

    def __init__(self, env: MultiUR5Env, config: SafetyConfig | None = None) -> None:
        self.env = env
        self.config = config or SafetyConfig()
        self._build()
        self.stats = SafetyStats()

    def install(self) -> SafetyLayer:
        self.env.action_filter = self
        return self

    def _build(self) -> None:
        self.checker = ClearanceChecker(self.env, self.config.clearance)
        self.screen = ClearanceChecker(self.env, self.config.screen_distance)
        self._model_id = id(self.env.model)

    def _pairs(self, qpos: FloatArray) -> dict[tuple[int, int], float]:
        """Closest distance of every pair (arm, arm) or (arm, -1 for the table) within the clearance."""
        if id(self.env.model) != self._model_id:  # a randomised layout compiled a new scene
            self._build()
        return self.checker.pairs(qpos)

    def _near_pairs(self) -> dict[tuple[int, int], float]:
        """Every pair within ``screen_distance`` now, with its distance."""
        if id(self.env.model) != self._model_id:
            self._build()
        return self.screen.pairs(self.env.data.qpos)

    def _anything_near(self, near: dict[tuple[int, int], float]) -> bool:
        """Two arms within ``screen_distance``, or (with ``table``) an arm within half of it
        of the table."""
        half = self.config.screen_distance / 2  # one arm alone closes on the table
        return any(b >= 0 or (self.config.table and d < half) for (_, b), d in near.items())

    def _predictor(self) -> Callable[[FloatArray], dict[tuple[int, int], float]]:
        """``act -> `` the closest distance of each close pair over the look-ahead with
        ``act`` held, in the current configuration."""
        if self.config.prediction == "rollout":
            return self._predict_rollout
        # The commanded joint velocities are linear in the Jacobians of this configuration:
        # take them once for every command the layer tries in this step.
        velocities = self.env.joint_velocity_map()
        return lambda act: self._predict_kinematic(velocities(act))

    def _predict_kinematic(self, qdot: FloatArray) -> dict[tuple[int, int], float]:
        """The same from the commanded joint velocities: ``q(t) = q + t qdot`` at the end of
        each control step of the look-ahead (forward kinematics and a clearance check only)."""
        env = self.env
        dt = env.config.substeps * env.config.physics_dt
        base = env.data.qpos.copy()
        worst: dict[tuple[int, int], float] = {}
        for k in range(1, self.config.lookahead_steps + 1):
            qpos = base.copy()
            qpos[env.qadr] += k * dt * qdot
            for pair, dist in self._pairs(qpos).items():
                worst[pair] = min(dist, worst.get(pair, np.inf))
        self.stats.predictions += 1
        return worst

    def _predict_rollout(self, act: FloatArray) -> dict[tuple[int, int], float]:
        env = self.env
        snap = env.snapshot()
        worst: dict[tuple[int, int], float] = {}
        try:
            for _ in range(self.config.lookahead_steps):
                env.advance(act)
                for pair, dist in self._pairs(env.data.qpos).items():
                    worst[pair] = min(dist, worst.get(pair, np.inf))
        finally:
            env.restore(snap)
        self.stats.predictions += 1
        return worst

    def _yielding(self, a: int, b: int) -> tuple[int, int]:
        """(the arm that yields, the other) of pair ``(a, b)``."""
        if self.config.priority == "index":
            return (max(a, b), min(a, b))
        env = self.env
        dist = np.linalg.norm(env.data.site_xpos[env.flange_ids[[a, b]]] - env.targets[[a, b]], axis=1)
        return (a, b) if dist[0] >= dist[1] else (b, a)

    def _violations(
        self, predicted: dict[tuple[int, int], float], now: dict[tuple[int, int], float]
    ) -> list[tuple[int, int]]:
        cfg = self.config
        out = []
        for pair, dist in predicted.items():
            if pair[1] < 0 and not cfg.table:
                continue
            limit = cfg.clearance if pair[1] >= 0 else 0.0
            # Inside the clearance already: moving apart (or holding the distance) is allowed.
            if dist < limit and dist < now.get(pair, cfg.clearance) - 1e-4:
                out.append(pair)
        return out

    def __call__(self, act: FloatArray) -> FloatArray:
        """The actions to execute instead of ``act`` (arms x action size)."""
        env = self.env
        self.stats.steps += 1
        near = self._near_pairs()
        if not self._anything_near(near):
            return act
        levels = np.zeros(env.n, dtype=np.int64)  # index into (1.0, *scales)
        factors = np.array((1.0, *self.config.scales))
        # The screen's distances are the clearance checker's (the margin only decides which
        # pairs are reported), so the pairs inside the clearance now need no second check.
        now = (
            {pair: dist for pair, dist in near.items() if dist < self.config.clearance}
            if self.config.screen_distance >= self.config.clearance
            else self._pairs(env.data.qpos)
        )
        predict = self._predictor()
        for _ in range(env.n * len(factors)):
            scaled = act * factors[levels][:, None]
            bad = self._violations(predict(scaled), now)
            if not bad:
                break
            changed = False
            for a, b in bad:
                order = [a] if b < 0 else list(self._yielding(a, b))
                for arm in order:
                    if levels[arm] < len(factors) - 1:
                        levels[arm] += 1
                        changed = True
                        break
            if not changed:
                break
        if levels.any():
            self.stats.interventions += 1
            self.stats.stops += int((factors[levels] == 0).sum())
        return np.asarray(act * factors[levels][:, None])


def install_safety_layer(env: MultiUR5Env, config: SafetyConfig | dict[str, Any] | None) -> SafetyLayer | None:
    """Put the layer of ``config`` (a ``SafetyConfig``, its dict or ``None``: no layer) on ``env``."""
    if config is None:
        env.action_filter = None
        return None
    if isinstance(config, dict):
        config = SafetyConfig.from_dict(config)
    return SafetyLayer(env, config).install()


def deployed_safety(meta: dict[str, Any]) -> dict[str, Any] | None:
    """The safety layer a policy artifact's metadata says it is deployed with (or ``None``)."""
    deployment = meta.get("deployment") or {}
    layer = deployment.get("safety_layer")
    return dict(layer) if layer else None
