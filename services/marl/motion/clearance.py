"""Validity of a joint configuration of every arm: MuJoCo contact with a clearance margin.

A scratch copy of the scene's model carries a collision margin on the moving links, so
``mj_collision`` reports every pair closer than the margin together with its distance.
The base and the shoulder-pan link keep no margin: their distance to the table does not
change with the joints, so a margin there would flag every configuration.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np
from numpy.typing import NDArray

from services.sim.env import MultiUR5Env

FloatArray = NDArray[np.float64]

MOVING_LINKS: tuple[str, ...] = ("link_2", "link_3", "link_4", "link_5", "link_6")
"""Geoms whose name contains one of these get the margin (upper arm, forearm, wrists)."""


class ClearanceChecker:
    """``gap(qpos)``: the smallest distance (m) between two arms or an arm and the table,
    capped at ``margin``; a configuration is valid when the gap is at least ``margin``."""

    def __init__(self, env: MultiUR5Env, margin: float) -> None:
        self.margin = float(margin)
        self.model = copy.deepcopy(env.model)
        moving = [g for g in range(self.model.ngeom) if any(k in self.model.geom(g).name for k in MOVING_LINKS)]
        self.model.geom_margin[:] = 0.0
        self.model.geom_margin[moving] = self.margin
        self.data = mujoco.MjData(self.model)
        self.geom_arm = env.geom_arm
        self.qpos = env.data.qpos.copy()
        self.checks = 0

    def gap(self, qpos: FloatArray) -> float:
        """Smallest pair distance at ``qpos`` (the whole scene's ``qpos``), at most the margin."""
        d = self.data
        d.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_collision(self.model, d)
        self.checks += 1
        if d.ncon == 0:
            return self.margin
        return float(min(self.margin, float(d.contact.dist[: d.ncon].min())))

    def valid(self, qpos: FloatArray) -> bool:
        return self.gap(qpos) >= self.margin

    def arm_alone_valid(self, qpos: FloatArray, arm: int) -> bool:
        """No pair of ``arm`` with the table or an obstacle closer than the margin (the other
        arms are ignored): a goal candidate for one arm."""
        d = self.data
        d.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_collision(self.model, d)
        self.checks += 1
        if d.ncon == 0:
            return True
        owners = self.geom_arm[d.contact.geom[: d.ncon]]
        close = d.contact.dist[: d.ncon] < self.margin
        mine = ((owners[:, 0] == arm) & (owners[:, 1] < 0)) | ((owners[:, 1] == arm) & (owners[:, 0] < 0))
        return not bool(np.any(mine & close))

    def pairs(self, qpos: FloatArray) -> dict[tuple[int, int], float]:
        """Every pair closer than the margin at ``qpos`` with its distance: ``(a, b)`` with
        ``a < b`` for two arms, ``(a, -1)`` for an arm and the table or an obstacle."""
        d = self.data
        d.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_collision(self.model, d)
        self.checks += 1
        out: dict[tuple[int, int], float] = {}
        n = d.ncon
        if n == 0:
            return out
        owners = self.geom_arm[d.contact.geom[:n]].tolist()
        # Plain Python over the few contacts: numpy's per-call cost exceeds the work here.
        for (a, b), gap in zip(owners, d.contact.dist[:n].tolist(), strict=True):
            if a == b or gap >= self.margin:
                continue
            key = (b, -1) if a < 0 else (a, -1) if b < 0 else (a, b) if a < b else (b, a)
            if gap < out.get(key, np.inf):
                out[key] = gap
        return out
