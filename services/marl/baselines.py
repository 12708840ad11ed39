"""Hand-written controllers evaluated in the same harness as the learned policy.

* ``scripted``: solve each arm's IK once, then a synchronised joint-space interpolation
  at up to 180 deg/s (``joint`` action mode). No collision reasoning.
* ``cartesian``: proportional flange velocity toward the target (``task`` mode).
* ``cylindrical``: proportional in the base's cylindrical frame (radial, pan rate,
  vertical), so the flange swings around the pan axis instead of through it.
* ``prioritised``: the cylindrical law, but arms move in a fixed priority order and an
  arm holds still while any higher-priority arm's links are within ``clearance`` of its
  own. Slow but safe: it shows the price of not coordinating.
* ``planned``: not a controller but a look-ahead planner (``services.marl.planner``):
  it simulates the prioritised rule under every priority order and two clearances
  before the episode and plays the best. Privileged; the demonstrator.
* ``ompl``: the classical reference (``services.marl.motion``): OMPL plans every arm's
  joints at once before the episode (validity: MuJoCo contact at a 2 cm clearance), ruckig
  times the path at the joint limits, and the arms track it. Centralised and privileged;
  the demonstrator of the headline policy.

Each baseline names the action mode it commands (``services.marl.registry.BASELINE_MODES``);
the harness builds the environment in that mode and records it in the result.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from services.sim.env import MultiUR5Env
from services.sim.ik import solve_position_ik
from services.sim.observation import OBS, POSITION_SCALE
from services.sim.ur5 import MAX_JOINT_SPEED

FloatArray = NDArray[np.float64]
Obs = dict[str, NDArray[Any]]


class ScriptedIKController:
    """Joint-space interpolation to an IK solution (needs ``action_mode='joint'``)."""

    def __init__(self, env: MultiUR5Env, *, gain: float = 0.5) -> None:
        if env.config.action_mode != "joint":
            raise ValueError("the scripted IK baseline commands joint speeds (action_mode='joint')")
        self.env = env
        self.gain = gain
        self._scratch = mujoco.MjData(env.model)
        self.goals = np.zeros((env.n, 6))

    def reset(self) -> None:
        env = self.env
        for i in range(env.n):
            best, best_err = env.data.qpos[env.qadr[i]].copy(), np.inf
            # A few seeds around the current pose; keep the closest good solution.
            for k in range(4):
                self._scratch.qpos[:] = env.data.qpos
                self._scratch.qpos[env.qadr[i][0]] += (k - 1.5) * 0.4 if k else 0.0
                q, err = solve_position_ik(
                    env.model,
                    self._scratch,
                    qadr=env.qadr[i],
                    dadr=env.dadr[i],
                    site_id=int(env.flange_ids[i]),
                    target=env.targets[i],
                )
                if err < best_err - 1e-3:
                    best, best_err = q, err
            self.goals[i] = best

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        env = self.env
        out: dict[str, FloatArray] = {}
        dt = 1.0 / env.config.control_hz
        for i, agent in enumerate(env.possible_agents[: env.n]):
            delta = self.goals[i] - env.data.qpos[env.qadr[i]]
            peak = float(np.max(np.abs(delta)))
            # Synchronised: every joint arrives together; the slowest sets the pace.
            speed = min(math.pi, self.gain * peak / dt)
            vel = delta / peak * speed if peak > 1e-9 else np.zeros(6)
            out[agent] = np.clip(vel / math.pi, -1.0, 1.0)
        return out


class CartesianPController:
    """Proportional flange-velocity command ``gain * (target - flange)`` (task mode)."""

    def __init__(self, env: MultiUR5Env, *, gain: float = 4.0) -> None:
        if env.config.action_mode != "task":
            raise ValueError("the Cartesian P-controller commands task-space velocities")
        self.gain = gain

    def reset(self) -> None:
        return None

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        return {
            a: np.clip(np.asarray(x[OBS["delta"]], dtype=np.float64) * self.gain, -1.0, 1.0) for a, x in obs.items()
        }


def cylindrical_command(x: NDArray[Any], gain: float, pan_gain: float) -> FloatArray:
    """Radial, pan-rate and vertical command from one observation (cylindrical mode)."""
    cyl = np.asarray(x[OBS["delta_cyl"]], dtype=np.float64)
    return np.asarray(np.clip(cyl * np.array([gain, pan_gain, gain]), -1.0, 1.0))


def cylindrical_to_task(env: MultiUR5Env, arm: int, cmd: FloatArray) -> FloatArray:
    """The same flange velocity as a ``task``-mode action (direction kept, scaled to +-1)."""
    vmax = env.config.max_flange_speed
    flange = env.data.site_xpos[env.flange_ids[arm]]
    rel = env.base_rot[arm].T @ (flange - env.base_pos[arm])
    rad = max(math.hypot(rel[0], rel[1]), 1e-3)
    cos, sin = rel[0] / rad, rel[1] / rad
    radial, tang = cmd[0] * vmax, cmd[1] * MAX_JOINT_SPEED * rad
    v = np.array([radial * cos - tang * sin, radial * sin + tang * cos, cmd[2] * vmax]) / vmax
    peak = float(np.max(np.abs(v)))
    return np.asarray(v / peak if peak > 1.0 else v)


class CylindricalPController:
    """Proportional control in the base's cylindrical frame (cylindrical or task mode)."""

    def __init__(self, env: MultiUR5Env, *, gain: float = 4.0, pan_gain: float = 4.0) -> None:
        if env.config.action_mode == "joint":
            raise ValueError("the cylindrical P-controller needs a task-space action mode")
        self.env = env
        self.gain = gain
        self.pan_gain = pan_gain

    def reset(self) -> None:
        return None

    def command(self, arm: int, x: NDArray[Any]) -> FloatArray:
        cmd = cylindrical_command(x, self.gain, self.pan_gain)
        if self.env.config.action_mode == "task":
            return cylindrical_to_task(self.env, arm, cmd)
        return cmd

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        return {a: self.command(i, obs[a]) for i, a in enumerate(self.env.possible_agents[: self.env.n]) if a in obs}


class PrioritisedController(CylindricalPController):
    """Cylindrical P-control in priority order with a clearance rule.

    Arm ``k`` moves to its target only while every higher-priority arm's link points are
    at least ``clearance`` from its own; otherwise it backs off toward its start position
    and waits there (higher-priority arms never yield). ``order`` lists the arms from the
    highest priority down (default: by index).
    """

    def __init__(
        self, env: MultiUR5Env, *, clearance: float = 0.25, order: Sequence[int] | None = None, **gains: float
    ) -> None:
        super().__init__(env, **gains)
        self.clearance = clearance
        self.order = None if order is None else tuple(order)
        self._home = np.zeros((env.n, 3))

    def reset(self) -> None:
        self._home = self.env.data.site_xpos[self.env.flange_ids].copy()

    def _retreat(self, k: int, x: NDArray[Any]) -> FloatArray:
        """The cylindrical law toward the start flange position instead of the target."""
        env = self.env
        scale = 1.0 / POSITION_SCALE
        home = env.base_rot[k].T @ (self._home[k] - env.base_pos[k])
        flange = np.asarray(x[OBS["flange"]], dtype=np.float64) / scale
        dphi = math.atan2(home[1], home[0]) - math.atan2(flange[1], flange[0])
        dphi = (dphi + math.pi) % (2 * math.pi) - math.pi
        cyl = np.array(
            [
                (math.hypot(home[0], home[1]) - math.hypot(flange[0], flange[1])) * scale,
                dphi / math.pi,
                (home[2] - flange[2]) * scale,
            ]
        )
        cmd = np.clip(cyl * np.array([self.gain, self.pan_gain, self.gain]), -1.0, 1.0)
        return cylindrical_to_task(env, k, cmd) if env.config.action_mode == "task" else cmd

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        env = self.env
        pts = env.link_points()
        order = self.order if self.order is not None else tuple(range(env.n))
        out: dict[str, FloatArray] = {}
        for rank, k in enumerate(order):
            agent = env.possible_agents[k]
            if agent not in obs:
                continue
            blocked = False
            for j in order[:rank]:
                gap = np.linalg.norm(pts[k][:, None, :] - pts[j][None, :, :], axis=2).min()
                if gap < self.clearance:
                    blocked = True
                    break
            x = obs[agent]
            out[agent] = self._retreat(k, x) if blocked else self.command(k, x)
        return out
