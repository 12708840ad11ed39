"""The OMPL reference as a controller: plan before the episode, then track the timed path.

Centralised and privileged: it reads every arm's state and target from the simulator and
plans for all of them at once before the first step. In ``joint`` mode it commands the
reference joint speed plus a proportional correction. In ``task`` mode it tracks the
planned flange path with flange velocities, so the joints follow the damped-least-squares
map rather than the plan (in 10 probe episodes that collided in 7: the demonstrations
therefore play in ``joint`` mode, ``services.marl.demonstrations``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np
from numpy.typing import NDArray

from services.marl.motion.ompl_planner import OmplConfig, PlanResult, plan_episode
from services.marl.motion.timing import JointTrajectory, parametrise
from services.sim.env import MultiUR5Env
from services.sim.ur5 import MAX_JOINT_SPEED

FloatArray = NDArray[np.float64]
Obs = dict[str, NDArray[Any]]

MAX_ACCELERATION = 15.0
"""Joint acceleration limit (rad/s^2) of the timed path: reachable by the velocity servos
under the UR5's torque limits with the arm stretched out."""
MAX_JERK = 500.0
"""Joint jerk limit (rad/s^3) of the timed path."""
TRACKING_GAIN = 25.0
"""Proportional correction (1/s) on the joint position error toward the next step's reference
(8/s let the servos lag 0.06 rad and an upper arm touch the table in a probe episode)."""


@dataclass
class EpisodePlan:
    """What the reference did in one episode (for the per-difficulty report)."""

    solved: bool
    planning_s: float
    duration_s: float | None
    validity_checks: int
    reason: str


@dataclass
class OmplReferenceController:
    """``reset()`` plans the current episode; ``__call__`` plays it (``Controller`` protocol)."""

    env: MultiUR5Env
    config: OmplConfig = field(default_factory=OmplConfig)
    plans: list[EpisodePlan] = field(default_factory=list)
    cache: dict[bytes, PlanResult] | None = None
    """Plans by episode (start state and targets): a second pass over the same episodes
    (e.g. under the safety layer) plays the same plans instead of planning anew."""
    _traj: JointTrajectory | None = None
    _flanges: FloatArray | None = None
    _k: int = 0

    def __post_init__(self) -> None:
        if self.env.config.action_mode == "cylindrical":
            raise ValueError("the OMPL reference commands joint speeds (joint) or flange velocities (task)")

    def reset(self) -> None:
        env = self.env
        key = env.data.qpos.tobytes() + env.targets.tobytes()
        cached = None if self.cache is None else self.cache.get(key)
        result: PlanResult = cached if cached is not None else plan_episode(env, self.config)
        if self.cache is not None:
            self.cache[key] = result
        self._k = 0
        self._traj = None
        duration = None
        if result.solved and result.waypoints is not None:
            self._traj = parametrise(
                result.waypoints,
                dt=1.0 / env.config.control_hz,
                max_acceleration=MAX_ACCELERATION,
                max_jerk=MAX_JERK,
            )
            duration = self._traj.duration
            if env.config.action_mode != "joint":
                self._flanges = self._flange_path(self._traj)
        self.plans.append(
            EpisodePlan(result.solved, result.planning_s, duration, result.validity_checks, result.reason)
        )

    def _flange_path(self, traj: JointTrajectory) -> FloatArray:
        env = self.env
        scratch = mujoco.MjData(env.model)
        out = np.empty((len(traj.positions), env.n, 3))
        for k, q in enumerate(traj.positions):
            scratch.qpos[:] = q
            mujoco.mj_kinematics(env.model, scratch)
            out[k] = scratch.site_xpos[env.flange_ids]
        return out

    def __call__(self, obs: Obs) -> dict[str, FloatArray]:
        env = self.env
        agents = [a for a in env.possible_agents[: env.n] if a in obs]
        width = 6 if env.config.action_mode == "joint" else 3
        if self._traj is None:
            return {a: np.zeros(width) for a in agents}
        k = self._k
        self._k += 1
        if env.config.action_mode == "joint":
            ref_q, ref_v = self._traj.at_step(k + 1)
            q = env.data.qpos
            out = {}
            for i, a in enumerate(agents):
                adr = env.qadr[i]
                cmd = ref_v[adr] + TRACKING_GAIN * (ref_q[adr] - q[adr])
                out[a] = np.clip(cmd / MAX_JOINT_SPEED, -1.0, 1.0)
            return out
        return self._flange_command(agents, k)

    def _flange_command(self, agents: list[str], k: int) -> dict[str, FloatArray]:
        """Flange velocity toward the next planned flange position, in each base frame."""
        env = self.env
        assert self._flanges is not None
        dt = 1.0 / env.config.control_hz
        nxt = self._flanges[min(k + 1, len(self._flanges) - 1)]
        now = env.data.site_xpos[env.flange_ids]
        out = {}
        for i, a in enumerate(agents):
            v_world = (nxt[i] - now[i]) / dt
            v_local = env.base_rot[i].T @ v_world / env.config.max_flange_speed
            peak = float(np.max(np.abs(v_local)))
            out[a] = v_local / peak if peak > 1.0 else v_local
        return out


def plan_summary(plans: list[EpisodePlan], grades: list[str], horizon_s: float) -> dict[str, Any]:
    """Per difficulty: planned share, planning time p50 / p95, path duration p50, the share
    whose timed path fits the horizon."""

    def stats(rows: list[EpisodePlan]) -> dict[str, Any]:
        times = [p.planning_s for p in rows]
        durations = [p.duration_s for p in rows if p.duration_s is not None]
        return {
            "episodes": len(rows),
            "planned_share": float(np.mean([p.solved for p in rows])) if rows else 0.0,
            "planning_s_p50": float(np.percentile(times, 50)) if times else None,
            "planning_s_p95": float(np.percentile(times, 95)) if times else None,
            "path_duration_s_p50": float(np.percentile(durations, 50)) if durations else None,
            "path_fits_horizon_share": float(np.mean([d <= horizon_s for d in durations])) * len(durations) / len(rows)
            if rows and durations
            else 0.0,
        }

    out = {"all": stats(plans)}
    for grade in sorted(set(grades)):
        out[grade] = stats([p for p, g in zip(plans, grades, strict=True) if g == grade])
    return out
