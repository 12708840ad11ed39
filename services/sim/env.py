"""PettingZoo ``ParallelEnv``: N UR5 arms reaching their own targets without collision.

This is the manufacturing environment of the paper's section 4: the POMG of section
3.2.1 with one local observation, action and reward per agent. Every agent ends the
episode at the same time (team success, collision, or horizon), which keeps the
shared-parameter training of Algorithm 2 (lines 9-12) a plain vectorised loop.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from services.sim.config import ActionMode, EnvConfig
from services.sim.observation import ARM_FIELDS, OWN_FIELDS, POSITION_SCALE, obs_size_for
from services.sim.rewards import reward_terms
from services.sim.scene import LayoutSpec, build_spec
from services.sim.targets import Difficulty, difficulty, sample_targets
from services.sim.ur5 import DH_D, JOINT_NAMES, MAX_JOINT_SPEED

__all__ = ["READY_Q", "EnvConfig", "LayoutSpec", "MultiUR5Env", "obs_size"]

FloatArray = NDArray[np.float64]

READY_Q: tuple[float, ...] = (0.0, -1.9, 2.0, -1.67, -math.pi / 2, 0.0)
"""Compact start pose: flange ~0.37 m out and 0.37 m up, pointing down."""
_READY_FLANGE_ANGLE = math.atan2(-0.109, -0.347)  # flange azimuth at READY_Q, base frame

POINT_GEOMS: tuple[str, ...] = (
    "link_2_geom",
    "link_3_geom",
    "link_4_geom",
    "link_5_geom",
    "link_6_geom",
)
"""Link capsules whose end and centre points stand for the arm in observations and the
proximity penalty (upper arm, forearm: both ends and centre; wrists: centre)."""
_CAPSULE_WITH_ENDS = 2  # the first two geoms (upper arm, forearm) also give their ends
POINTS_PER_ARM = _CAPSULE_WITH_ENDS * 3 + (len(POINT_GEOMS) - _CAPSULE_WITH_ENDS) + 1


def obs_size(config: EnvConfig) -> int:
    """Observation length: own features plus 4 numbers per neighbour point slot."""
    return obs_size_for(config.n_neighbour_points, config.n_neighbour_arms, config.right_of_way)


def action_size(mode: ActionMode) -> int:
    return 6 if mode == "joint" else 3


_STATE = mujoco.mjtState.mjSTATE_INTEGRATION
"""Everything ``mj_step`` reads (positions, speeds, controls, warm start): restoring it
makes the following steps bit-identical."""


@dataclass(frozen=True)
class EnvSnapshot:
    """A point of an episode to come back to (look-ahead planning on the same env)."""

    physics: FloatArray
    step: int
    hold: int
    prev_dist: FloatArray
    prev_flanges: FloatArray
    first_reach: NDArray[np.int64]
    agents: tuple[str, ...]
    tolerance: float


class MultiUR5Env(ParallelEnv[str, FloatArray, FloatArray]):  # type: ignore[misc]
    """N UR5 arms, agents ``ur5_0 .. ur5_{N-1}``, each reaching target ``target_i``.

    Observation of agent i: the fields of ``services.sim.observation.OWN_FIELDS`` in
    its own base frame, then ``n_neighbour_arms`` slots of the arms with the nearest
    bases (``ARM_FIELDS``), then ``n_neighbour_points`` slots ``(x, y, z, valid)`` of the
    other arms' link points within ``obs_radius`` of its shoulder, nearest first.
    Reward: the paper's three terms, ``services.sim.rewards``.
    """

    metadata = {"name": "multi_ur5_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None) -> None:
        self.config = config or EnvConfig()
        cfg = self.config
        if cfg.right_of_way and cfg.n_neighbour_arms < 1:
            raise ValueError("right_of_way is observed in the neighbour-arm slots: set n_neighbour_arms >= 1")
        self.render_mode = render_mode
        self.n = cfg.n_arms
        self.possible_agents = [f"ur5_{i}" for i in range(self.n)]
        self.agents: list[str] = []
        self._build(cfg.resolved_layout())
        self.tolerance = cfg.tolerance
        self._substeps = cfg.substeps
        self._obs_space = spaces.Box(-np.inf, np.inf, shape=(obs_size(cfg),), dtype=np.float32)
        self._act_space = spaces.Box(-1.0, 1.0, shape=(action_size(cfg.action_mode),), dtype=np.float32)
        self._rng = np.random.default_rng(cfg.seed)
        self._step = 0
        self._hold = 0
        self._prev_dist = np.zeros(self.n)
        self._first_reach = np.full(self.n, -1, dtype=np.int64)
        self._rules = cfg.target_rules()
        self._start_flanges = np.zeros((self.n, 3))
        self._prev_flanges = np.zeros((self.n, 3))
        self.action_filter: Callable[[FloatArray], FloatArray] | None = None
        """Applied to the clipped actions (arms x action size) before each step, unknown to
        the controller: the deployment's safety layer (``services.marl.safety``)."""

    # ----------------------------------------------------------------- spaces
    @functools.cache  # noqa: B019 - spaces must be the same object
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    # ------------------------------------------------------------ model index
    def _build(self, layout: LayoutSpec) -> None:
        """Compile the scene of ``layout`` (a few ms: cheap enough to redo every episode).
        Its arm count may be below ``n_arms`` (``EnvConfig.min_arms``): the first agents play."""
        self.layout = layout
        self.n = layout.n_arms
        self.model = build_spec(layout, timestep=self.config.physics_dt).compile()
        self.data = mujoco.MjData(self.model)
        self._jac = np.zeros((3, self.model.nv))
        self._index_model()

    def _index_model(self) -> None:
        m = self.model
        n = self.n
        self.qadr = np.array([[m.jnt_qposadr[m.joint(f"ur5_{i}/{j}").id] for j in JOINT_NAMES] for i in range(n)])
        self.dadr = np.array([[m.jnt_dofadr[m.joint(f"ur5_{i}/{j}").id] for j in JOINT_NAMES] for i in range(n)])
        self.act_ids = np.array([[m.actuator(f"ur5_{i}/{j}").id for j in JOINT_NAMES] for i in range(n)])
        self.flange_ids = np.array([m.site(f"ur5_{i}/flange").id for i in range(n)])
        self.target_ids = np.array([m.site(f"target_{i}").id for i in range(n)])
        self.base_pos = np.array(self.layout.base_positions, dtype=np.float64)
        yaws = np.array(self.layout.base_yaws)
        # base_rot[i] maps base-frame vectors to world: columns are the base axes.
        self.base_rot = np.zeros((n, 3, 3))
        self.base_rot[:, 0, 0] = np.cos(yaws)
        self.base_rot[:, 0, 1] = -np.sin(yaws)
        self.base_rot[:, 1, 0] = np.sin(yaws)
        self.base_rot[:, 1, 1] = np.cos(yaws)
        self.base_rot[:, 2, 2] = 1.0
        self.shoulder = self.base_pos + np.array([0.0, 0.0, DH_D[0]])
        # geom -> owning arm (-1 for table / obstacles)
        self.geom_arm = np.full(m.ngeom, -1, dtype=np.int64)
        for g in range(m.ngeom):
            name = m.geom(g).name
            if name.startswith("ur5_"):
                self.geom_arm[g] = int(name.split("/")[0][4:])
        self.point_geoms = np.array([[m.geom(f"ur5_{i}/{g}").id for g in POINT_GEOMS] for i in range(n)])
        self.capsule_half = m.geom_size[self.point_geoms[0, :_CAPSULE_WITH_ENDS], 1].copy()
        owner = np.repeat(np.arange(n), POINTS_PER_ARM)
        self._point_owner = owner
        self.rank = np.arange(n)
        self._same_arm = owner[:, None] == owner[None, :]
        self._own_points = np.arange(n)[:, None] == owner[None, :]
        self._shoulder_up = np.array([0.0, 0.0, DH_D[0]])
        self._act_flat = self.act_ids.ravel()
        self._lam2_eye = self.config.dls_damping**2 * np.eye(3)
        self._neighbour_arms = self._nearest_bases(self.config.n_neighbour_arms)
        centroid = self.base_pos[:, :2].mean(axis=0)
        self.outward = np.zeros(n)
        for i in range(n):
            out = self.base_pos[i, :2] - centroid
            if np.linalg.norm(out) < 1e-6:
                out = np.array([-1.0, 0.0])  # single arm: face along -x, UR's zero pose
            local = self.base_rot[i, :2, :2].T @ out
            self.outward[i] = math.atan2(local[1], local[0])

    def _nearest_bases(self, k: int) -> NDArray[np.int64]:
        """Per arm, the ``k`` other arms with the nearest bases (-1 pads), fixed for the
        episode so a slot keeps its arm."""
        gaps = np.linalg.norm(self.base_pos[:, None, :2] - self.base_pos[None, :, :2], axis=2)
        np.fill_diagonal(gaps, np.inf)
        order = np.argsort(gaps, axis=1, kind="stable")[:, : max(0, min(k, self.n - 1))]
        out = np.full((self.n, k), -1, dtype=np.int64)
        out[:, : order.shape[1]] = order
        return out

    # ------------------------------------------------------------------ reset
    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, FloatArray], dict[str, dict[str, Any]]]:
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        if self.config.layout_randomisation and self.config.layout is None:
            self._build(self.config.random_layout(self._rng))
        m, d = self.model, self.data
        for _ in range(50):
            mujoco.mj_resetData(m, d)
            for i in range(self.n):
                q = np.array(READY_Q) + self._rng.uniform(-1, 1, 6) * self.config.init_noise
                pan = self.outward[i] - _READY_FLANGE_ANGLE
                pan += self._rng.uniform(-3, 3) * self.config.init_noise
                q[0] = (pan + math.pi) % (2 * math.pi) - math.pi
                d.qpos[self.qadr[i]] = q
            mujoco.mj_forward(m, d)
            if not self._arm_contacts()[0].any():
                break
        self._start_flanges = self.data.site_xpos[self.flange_ids].copy()
        self._prev_flanges = self._start_flanges.copy()
        self.targets = self._sample_targets()
        m.site_pos[self.target_ids] = self.targets
        if self.config.right_of_way:  # drawn last, so the other draws of a seed stay as they were
            self.set_right_of_way(self._rng.permutation(self.n))
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        self.agents = self.possible_agents[: self.n]
        self._step = 0
        self._hold = 0
        self._first_reach = np.full(self.n, -1, dtype=np.int64)
        self._prev_dist = self._distances()
        obs = self._observe()
        infos = {a: {"distance": float(self._prev_dist[i])} for i, a in enumerate(self.agents)}
        return obs, infos

    def snapshot(self) -> EnvSnapshot:
        """The episode's state now; :meth:`restore` returns to it (same layout only)."""
        physics = np.empty(mujoco.mj_stateSize(self.model, _STATE))
        mujoco.mj_getState(self.model, self.data, physics, _STATE)
        return EnvSnapshot(
            physics=physics,
            step=self._step,
            hold=self._hold,
            prev_dist=self._prev_dist.copy(),
            prev_flanges=self._prev_flanges.copy(),
            first_reach=self._first_reach.copy(),
            agents=tuple(self.agents),
            tolerance=self.tolerance,
        )

    def restore(self, snap: EnvSnapshot) -> None:
        mujoco.mj_setState(self.model, self.data, snap.physics, _STATE)
        mujoco.mj_forward(self.model, self.data)
        self._step, self._hold, self.tolerance = snap.step, snap.hold, snap.tolerance
        self._prev_dist = snap.prev_dist.copy()
        self._prev_flanges = snap.prev_flanges.copy()
        self._first_reach = snap.first_reach.copy()
        self.agents = list(snap.agents)

    def observe(self) -> dict[str, FloatArray]:
        """Every playing agent's observation of the current state."""
        return self._observe()

    def set_right_of_way(self, order: Any) -> None:
        """Arms from the first to give way to down to the last (``right_of_way``)."""
        self.rank = np.empty(self.n, dtype=np.int64)
        self.rank[np.asarray(order, dtype=np.int64)] = np.arange(self.n)

    def set_tolerance(self, tolerance: float) -> None:
        """Curriculum hook: change the reach tolerance from the next step on."""
        self.tolerance = float(tolerance)

    def _sample_targets(self) -> FloatArray:
        """Targets under the configured distribution (``services.sim.targets``)."""
        return sample_targets(
            self._rng,
            self._rules,
            shoulders=self.shoulder,
            base_positions=self.base_pos,
            flanges=self.data.site_xpos[self.flange_ids].copy(),
            workspace_low=np.array(self.layout.workspace_low),
            workspace_high=np.array(self.layout.workspace_high),
        )

    def move_targets(self) -> FloatArray:
        """New targets mid-episode (Ha et al.'s moving targets): drawn like the episode's
        from the env's stream, around the flanges where they are now. The reach bookkeeping
        starts over; the step count does not."""
        self.targets = self._sample_targets()
        self.model.site_pos[self.target_ids] = self.targets
        mujoco.mj_kinematics(self.model, self.data)
        self._hold = 0
        self._first_reach[:] = -1
        self._prev_dist = self._distances()
        return self.targets

    def difficulty(self) -> Difficulty:
        """How contested this episode is (from the start flanges and the targets)."""
        return difficulty(self._start_flanges, self.targets, self.config.crossing_distance)

    # ------------------------------------------------------------------- step
    def step(
        self, actions: dict[str, FloatArray]
    ) -> tuple[
        dict[str, FloatArray],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        cfg = self.config
        act = np.zeros((self.n, self._act_space.shape[0]))
        for i, agent in enumerate(self.possible_agents[: self.n]):
            if agent in actions:
                act[i] = np.clip(np.asarray(actions[agent], dtype=np.float64), -1.0, 1.0)
        if self.action_filter is not None:
            act = self.action_filter(act)
        self.advance(act)
        self._step += 1

        dist = self._distances()
        collided, _ = self._arm_contacts()
        pts = self.link_points()
        min_clear = self._min_clearance(pts)
        reached = dist < self.tolerance
        all_reached = bool(reached.all())
        self._hold = self._hold + 1 if all_reached else 0
        success = self._hold >= cfg.hold_steps
        newly = reached & (self._first_reach < 0)
        self._first_reach[newly] = self._step

        parts = reward_terms(
            cfg,
            tolerance=self.tolerance,
            prev_dist=self._prev_dist,
            dist=dist,
            all_reached=all_reached,
            success=success,
            collided=collided,
            min_clearance=min_clear,
            action=act,
        )
        reward = parts.total()
        self._prev_dist = dist

        any_collision = bool(collided.any())
        terminated = success or (cfg.collision_termination and any_collision)
        truncated = (not terminated) and self._step >= cfg.horizon
        obs = self._observe(pts)
        self._prev_flanges = self.data.site_xpos[self.flange_ids].copy()
        agents = self.agents
        rewards = {a: float(reward[i]) for i, a in enumerate(self.possible_agents) if a in agents}
        terms = {a: terminated for a in agents}
        truncs = {a: truncated for a in agents}
        infos: dict[str, dict[str, Any]] = {}
        for i, a in enumerate(self.possible_agents):
            if a not in agents:
                continue
            infos[a] = {
                "distance": float(dist[i]),
                "reached": bool(reached[i]),
                "collision": bool(collided[i]),
                "team_collision": any_collision,
                "team_success": success,
                "first_reach_step": int(self._first_reach[i]),
                "step": self._step,
            }
        obs = {a: o for a, o in obs.items() if a in agents}
        if terminated or truncated:
            self.agents = []
        return obs, rewards, terms, truncs, infos

    def advance(self, act: FloatArray) -> None:
        """The physics of one control step under ``act`` (arms x action size, in [-1, 1]),
        without the episode's bookkeeping: ``step`` uses it, and so does a look-ahead
        between :meth:`snapshot` and :meth:`restore`."""
        self._apply_action(act)
        mujoco.mj_step(self.model, self.data, nstep=self._substeps)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)

    def _apply_action(self, act: FloatArray) -> None:
        self.data.ctrl[self._act_flat] = self.joint_velocities(act).ravel()

    def joint_velocities(self, act: FloatArray) -> FloatArray:
        """The joint velocities (rad/s, arms x 6) that ``act`` commands in the current
        configuration: the velocity actuators' set points (a look-ahead's kinematics)."""
        return self.joint_velocity_map()(act)

    def joint_velocity_map(self) -> Callable[[FloatArray], FloatArray]:
        """``act -> joint_velocities(act)`` at the current configuration. The Jacobians and
        the damped least-squares solve are taken once, so a caller that tries several
        commands in one configuration (the safety layer) pays for them once."""
        if self.config.action_mode == "joint":
            return lambda act: np.asarray(act * MAX_JOINT_SPEED)
        to_local = self._flange_velocity_local()
        d = self.data
        jacs = np.empty((self.n, 3, 6))
        for i in range(self.n):
            mujoco.mj_jacSite(self.model, d, self._jac, None, int(self.flange_ids[i]))
            jacs[i] = self._jac[:, self.dadr[i]]
        jjt = jacs @ jacs.transpose(0, 2, 1) + self._lam2_eye
        base_rot = self.base_rot

        def qdot_of(act: FloatArray) -> FloatArray:
            v = np.einsum("nij,nj->ni", base_rot, to_local(act))
            # Damped least squares: qdot = J^T (J J^T + lambda^2 I)^-1 v, batched over arms.
            qdot = np.einsum("nji,nj->ni", jacs, np.linalg.solve(jjt, v[:, :, None])[:, :, 0])
            peak = np.max(np.abs(qdot), axis=1, keepdims=True)
            # keep the direction, respect 180 deg/s
            return np.asarray(qdot * np.minimum(1.0, MAX_JOINT_SPEED / np.maximum(peak, 1e-12)))

        return qdot_of

    def _flange_velocity_local(self) -> Callable[[FloatArray], FloatArray]:
        """``act -> `` the flange velocity each arm's base frame is asked for (m/s)."""
        vmax = self.config.max_flange_speed
        if self.config.action_mode != "cylindrical":
            return lambda act: np.asarray(act * vmax)
        flange = self.data.site_xpos[self.flange_ids]
        rel = np.einsum("nji,nj->ni", self.base_rot, flange - self.base_pos)
        rad = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-3)
        cos, sin = rel[:, 0] / rad, rel[:, 1] / rad

        def local(act: FloatArray) -> FloatArray:
            tang = act[:, 1] * MAX_JOINT_SPEED * rad  # pan rate times radius
            radial = act[:, 0] * vmax
            return np.stack([radial * cos - tang * sin, radial * sin + tang * cos, act[:, 2] * vmax], axis=1)

        return local

    # ------------------------------------------------------------ measurements
    def _distances(self) -> FloatArray:
        flange = self.data.site_xpos[self.flange_ids]
        return np.asarray(np.linalg.norm(flange - self.targets, axis=1))

    def _arm_contacts(self) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """Per arm: in contact with anything (other arm, table, obstacle); with an arm."""
        collided = np.zeros(self.n, dtype=bool)
        with_arm = np.zeros(self.n, dtype=bool)
        ncon = self.data.ncon
        if ncon == 0:
            return collided, with_arm
        geoms = self.data.contact.geom[:ncon]
        touching = self.data.contact.dist[:ncon] <= 0.0
        owners = self.geom_arm[geoms[touching]]  # (k, 2)
        for a1, a2 in owners:
            for a, other in ((a1, a2), (a2, a1)):
                if a >= 0:
                    collided[a] = True
                    if other >= 0:
                        with_arm[a] = True
        return collided, with_arm

    def link_points(self) -> FloatArray:
        """World positions of each arm's representative link points, shape (N, P, 3)."""
        d = self.data
        ids = self.point_geoms
        centres = d.geom_xpos[ids]  # (N, G, 3)
        axes = d.geom_xmat[ids[:, :_CAPSULE_WITH_ENDS]][..., 2::3]  # local z axis (N, 2, 3)
        half = self.capsule_half[None, :, None]
        ends_a = centres[:, :_CAPSULE_WITH_ENDS] - axes * half
        ends_b = centres[:, :_CAPSULE_WITH_ENDS] + axes * half
        flange = d.site_xpos[self.flange_ids][:, None, :]
        return np.concatenate([centres, ends_a, ends_b, flange], axis=1)

    def _min_clearance(self, pts: FloatArray) -> FloatArray:
        """Smallest centre-line distance between each arm's points and other arms'."""
        if self.n == 1:
            return np.full(1, np.inf)
        flat = pts.reshape(-1, 3)
        sq = np.einsum("ij,ij->i", flat, flat)
        d2 = sq[:, None] + sq[None, :] - 2.0 * flat @ flat.T
        d2[self._same_arm] = np.inf
        if self.config.right_of_way:  # only the arms ranked above count: the lower one keeps clear
            point_rank = self.rank[self._point_owner]
            d2[point_rank[None, :] > point_rank[:, None]] = np.inf
        per_point = d2.min(axis=1).reshape(self.n, -1).min(axis=1)
        return np.asarray(np.sqrt(np.maximum(per_point, 0.0)))

    def _observe(self, pts: FloatArray | None = None) -> dict[str, FloatArray]:
        """All agents' observations at once (see the class docstring for the layout)."""
        cfg = self.config
        d = self.data
        n = self.n
        scale = 1.0 / POSITION_SCALE
        rot = self.base_rot
        q = d.qpos[self.qadr]
        qd = d.qvel[self.dadr] / MAX_JOINT_SPEED
        f_local = np.einsum("nji,nj->ni", rot, d.site_xpos[self.flange_ids] - self.base_pos)
        t_local = np.einsum("nji,nj->ni", rot, self.targets - self.base_pos)
        delta = t_local - f_local
        dist = np.linalg.norm(delta, axis=1)
        f_r = np.hypot(f_local[:, 0], f_local[:, 1])
        t_r = np.hypot(t_local[:, 0], t_local[:, 1])
        dphi = np.arctan2(t_local[:, 1], t_local[:, 0]) - np.arctan2(f_local[:, 1], f_local[:, 0])
        dphi = (dphi + math.pi) % (2 * math.pi) - math.pi
        k = cfg.n_neighbour_points
        neigh = np.zeros((n, k, 4))
        if n > 1:
            pts = self.link_points() if pts is None else pts
            flat = pts.reshape(-1, 3)
            rel = np.einsum("nji,nmj->nmi", rot, flat[None, :, :] - self.shoulder[:, None, :])
            r = np.linalg.norm(rel, axis=2)
            r[self._own_points] = np.inf
            r[r > cfg.obs_radius] = np.inf
            m = min(k, r.shape[1])
            idx = np.argsort(r, axis=1)[:, :m]
            valid = np.isfinite(np.take_along_axis(r, idx, axis=1))
            sel = np.take_along_axis(rel, idx[:, :, None], axis=1)
            neigh[:, :m, :3] = (sel + self._shoulder_up) * scale * valid[:, :, None]
            neigh[:, :m, 3] = valid
        own = {
            "sin_q": np.sin(q),
            "cos_q": np.cos(q),
            "qdot": qd,
            "flange": f_local * scale,
            "target": t_local * scale,
            "delta": delta * scale,
            "delta_10cm": np.clip(delta / 0.1, -1.0, 1.0),
            "delta_2cm": np.clip(delta / 0.02, -1.0, 1.0),
            "delta_cyl": np.stack([(t_r - f_r) * scale, dphi / math.pi, delta[:, 2] * scale], 1),
            "distance": (dist * scale)[:, None],
            "time_left": np.full((n, 1), 1.0 - self._step / cfg.horizon),
        }
        parts = [own[f.name] for f in OWN_FIELDS]
        arms = self._observe_arms(scale)
        obs = np.concatenate([*parts, arms, neigh.reshape(n, -1)], axis=1).astype(np.float32)
        return {agent: obs[i] for i, agent in enumerate(self.possible_agents[: self.n])}

    def _observe_arms(self, scale: float) -> FloatArray:
        """The neighbour-arm slots (``ARM_FIELDS``, then the right of way) of every agent."""
        idx = self._neighbour_arms
        if idx.shape[1] == 0:
            return np.zeros((self.n, 0))
        flanges = self.data.site_xpos[self.flange_ids]
        velocity = (flanges - self._prev_flanges) * self.config.control_hz / self.config.max_flange_speed
        valid = idx >= 0
        safe = np.where(valid, idx, 0)
        rot_t = self.base_rot.transpose(0, 2, 1)[:, None]  # world -> observer's base frame
        base = self.base_pos[:, None, :]
        fields = {
            "flange": np.einsum("nkij,nkj->nki", rot_t, flanges[safe] - base) * scale,
            "target": np.einsum("nkij,nkj->nki", rot_t, self.targets[safe] - base) * scale,
            "velocity": np.einsum("nkij,nkj->nki", rot_t, velocity[safe]),
            "valid": np.ones((*idx.shape, 1)),
        }
        slots = np.concatenate([fields[f.name] for f in ARM_FIELDS], axis=2) * valid[..., None]
        parts = [slots.reshape(self.n, -1)]
        if self.config.right_of_way:
            parts.append(np.where(self.rank[safe] < self.rank[:, None], 1.0, -1.0) * valid)
        return np.concatenate(parts, axis=1)

    # ---------------------------------------------------------------- render
    def render(self) -> Any:
        from services.sim.render import render_rgb

        return render_rgb(self.model, self.data)

    def close(self) -> None:
        return None

    def state(self) -> FloatArray:
        return np.concatenate([self.data.qpos, self.data.qvel, self.targets.ravel()])
