"""Centralised joint-space planning for every arm at once with OMPL (the classical reference).

The state is the composite configuration of the first five joints of every arm (the sixth
turns the flange about its own axis and moves neither the flange nor a capsule). Validity
is MuJoCo contact with a clearance margin (``services.marl.motion.clearance``); motions
are checked every ``resolution_rad`` of joint-space distance, set as an absolute step
because OMPL's resolution is a fraction of the space's extent (tens of radians here).

Goals are a region, not one IK solution per arm: every arm's flange within ``goal_radius``
of its target (inside the 2 cm success tolerance, leaving room for tracking). The region
is sampled from a pool of IK solutions to points in that ball, combined into whole-cell
configurations that are valid together.

Planners (``OmplConfig.planner``):

* ``rrtconnect``: bidirectional RRT (RRT-Connect, the BiRRT of Ha et al.), then shortcut.
* ``bitstar``: Batch Informed Trees (BIT*), asymptotically optimal in path length, stopped
  once a path within ``bitstar_cost_factor`` of the straight-line bound is found or at the
  time limit.
* ``lift``: lift-then-reach. RRT-Connect to a lifted whole-cell waypoint (every flange
  ``lift_height`` above the higher of its start and target), then to the goal region.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any, Literal

import mujoco
import numpy as np
import ompl.base as ob
import ompl.geometric as og
import ompl.util as ou
from numpy.typing import NDArray

from services.marl.motion.clearance import ClearanceChecker
from services.sim.env import MultiUR5Env
from services.sim.ik import solve_position_ik

FloatArray = NDArray[np.float64]
PlannerName = Literal["rrtconnect", "bitstar", "lift"]
PLANNERS: tuple[str, ...] = ("rrtconnect", "bitstar", "lift")
PLANNED_JOINTS = 5
"""Joints per arm in the planning space (the sixth stays where it starts)."""

ou.setLogLevel(ou.LogLevel.LOG_ERROR)
_SEEDED: list[int] = []


def _seed_once(seed: int) -> None:
    """OMPL takes its global seed once per process, before the first planner draws."""
    if not _SEEDED:
        ou.RNG.setSeed(seed)
        _SEEDED.append(seed)


@dataclass(frozen=True)
class OmplConfig:
    """Every setting of the OMPL reference."""

    planner: PlannerName = "rrtconnect"
    """``rrtconnect`` | ``bitstar`` | ``lift`` (module docstring)."""
    clearance: float = 0.02
    """Validity margin (m): no two arms, and no arm and the table, closer than this (1 cm
    left a tracking error touching in 1 of 10 probe episodes; 2 cm none)."""
    time_limit_s: float = 3.0
    """Planning time per episode (process CPU seconds). Probe: the episodes RRT-Connect
    had not solved after 3 s were still unsolved after 20 s (2 of 2)."""
    resolution_rad: float = 0.02
    """Joint-space distance (rad) between two validity checks along a motion."""
    range_rad: float = 1.0
    """Longest tree extension (rad)."""
    goal_radius: float = 0.012
    """Goal region: every flange within this distance (m) of its target."""
    goal_ik_attempts: int = 24
    """IK attempts per arm for the goal pool (random points of the goal ball, perturbed starts)."""
    goal_combinations: int = 16
    """Whole-cell goal configurations sampled from the pools (valid together)."""
    goal_draws: int = 4000
    """Random draws from the pools to find ``goal_combinations`` valid ones."""
    lift_height: float = 0.15
    """``lift``: height (m) of the waypoint above the higher of start and target."""
    bitstar_cost_factor: float = 1.5
    """``bitstar``: stop once the path is at most this times the start-to-goal distance."""
    simplify: bool = True
    """Shortcut and smooth the path (``PathSimplifier``), checked at the same resolution."""
    seed: int = 0
    """The goal sampler's seed (every episode) and OMPL's (once per process: its planners
    draw from one global stream, and they stop on CPU time, so a plan is repeatable only
    as far as the machine's speed is)."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class PlanResult:
    """One episode's plan: whole-scene ``qpos`` waypoints, or none."""

    solved: bool
    planning_s: float
    waypoints: FloatArray | None
    validity_checks: int
    reason: str = ""


class _FlangeGoal(ob.GoalSampleableRegion):  # type: ignore[misc]
    """Every flange within ``radius`` of its target; samples the valid combinations."""

    def __init__(self, si: Any, problem: CellProblem, combos: list[FloatArray], radius: float) -> None:
        super().__init__(si)
        self.setThreshold(radius)
        self.problem, self.combos, self._next = problem, combos, 0

    def distanceGoal(self, state: Any) -> float:
        return self.problem.flange_error(self.problem.to_qpos(state))

    def sampleGoal(self, state: Any) -> None:
        combo = self.combos[self._next % len(self.combos)]
        self._next += 1
        for i, v in enumerate(combo):
            state[i] = float(v)

    def maxSampleCount(self) -> int:
        return len(self.combos)


class CellProblem:
    """The planning problem of the env's current episode (start, targets, validity)."""

    def __init__(self, env: MultiUR5Env, config: OmplConfig) -> None:
        self.env, self.config = env, config
        self.start_qpos = env.data.qpos.copy()
        self.idx = np.asarray(env.qadr[:, :PLANNED_JOINTS]).ravel()
        self.dim = len(self.idx)
        self.checker = ClearanceChecker(env, config.clearance)
        self._fk = mujoco.MjData(env.model)
        self.rng = np.random.default_rng(config.seed)
        self._qpos = self.start_qpos.copy()

    # -------------------------------------------------------------- states
    def to_qpos(self, state: Any) -> FloatArray:
        q = self._qpos
        q[self.idx] = [state[i] for i in range(self.dim)]
        return np.asarray(q, dtype=np.float64)

    def start_vector(self) -> FloatArray:
        return np.asarray(self.start_qpos[self.idx])

    def flanges(self, qpos: FloatArray) -> FloatArray:
        self._fk.qpos[:] = qpos
        mujoco.mj_kinematics(self.env.model, self._fk)
        return np.asarray(self._fk.site_xpos[self.env.flange_ids])

    def flange_error(self, qpos: FloatArray) -> float:
        return float(np.linalg.norm(self.flanges(qpos) - self.env.targets, axis=1).max())

    def valid(self, state: Any) -> bool:
        return self.checker.valid(self.to_qpos(state))

    # -------------------------------------------------------------- goals
    def _ik(self, arm: int, point: FloatArray, seed_q: FloatArray) -> FloatArray | None:
        env = self.env
        scratch = self._fk
        scratch.qpos[:] = self.start_qpos
        scratch.qpos[env.qadr[arm]] = seed_q
        q, err = solve_position_ik(
            env.model, scratch, qadr=env.qadr[arm], dadr=env.dadr[arm], site_id=int(env.flange_ids[arm]), target=point
        )
        if err > 1e-3:
            return None
        start = self.start_qpos[env.qadr[arm]]
        q = start + (q - start + math.pi) % (2 * math.pi) - math.pi  # the nearest equivalent angles
        q[PLANNED_JOINTS:] = start[PLANNED_JOINTS:]
        return np.asarray(q)

    def arm_pool(self, arm: int, centre: FloatArray, radius: float, attempts: int) -> list[FloatArray]:
        """IK solutions of ``arm`` to random points within ``radius`` of ``centre``, free of
        the table at the margin (the other arms stay where they start)."""
        env = self.env
        start = self.start_qpos[env.qadr[arm]]
        pool = []
        for k in range(attempts):
            offset = self.rng.normal(size=3)
            offset *= radius * self.rng.uniform() ** (1 / 3) / max(np.linalg.norm(offset), 1e-9)
            seed_q = start + (self.rng.uniform(-1, 1, 6) * np.array([0.5, 0.8, 0.8, 1.5, 1.5, 0.0]) if k else 0.0)
            q = self._ik(arm, centre + (offset if k else 0.0), seed_q)
            if q is None:
                continue
            qpos = self.start_qpos.copy()
            qpos[env.qadr[arm]] = q
            if self.checker.arm_alone_valid(qpos, arm):
                pool.append(q)
        return pool

    def combinations(self, centres: FloatArray, radius: float) -> list[FloatArray]:
        """Whole-cell configurations (planning vectors) with every arm in its ball, valid together."""
        cfg = self.config
        env = self.env
        pools = [self.arm_pool(i, centres[i], radius, cfg.goal_ik_attempts) for i in range(env.n)]
        if not all(pools):
            return []
        found: list[FloatArray] = []
        seen: set[tuple[int, ...]] = set()
        for _ in range(cfg.goal_draws):
            pick = tuple(int(self.rng.integers(len(p))) for p in pools)
            if pick in seen:
                continue
            seen.add(pick)
            qpos = self.start_qpos.copy()
            for i, j in enumerate(pick):
                qpos[env.qadr[i]] = pools[i][j]
            if self.checker.valid(qpos):
                found.append(np.asarray(qpos[self.idx]))
                if len(found) >= cfg.goal_combinations:
                    break
        return found

    def lift_centres(self) -> FloatArray:
        """Per arm: above the midpoint of its start flange and its target, ``lift_height``
        over the higher of the two."""
        start = self.flanges(self.start_qpos)
        targets = self.env.targets
        mid = (start + targets) / 2
        mid[:, 2] = np.maximum(start[:, 2], targets[:, 2]) + self.config.lift_height
        return np.asarray(mid)


def _space(problem: CellProblem) -> ob.RealVectorStateSpace:
    space = ob.RealVectorStateSpace(problem.dim)
    bounds = ob.RealVectorBounds(problem.dim)
    start = problem.start_vector()
    for i in range(problem.dim):
        bounds.setLow(i, float(start[i] - math.pi))
        bounds.setHigh(i, float(start[i] + math.pi))
    space.setBounds(bounds)
    return space


def _solve(
    problem: CellProblem,
    start: FloatArray,
    combos: list[FloatArray],
    radius: float,
    planner: str,
    time_limit: float,
) -> list[FloatArray] | None:
    """One OMPL query from ``start`` to the region sampled by ``combos``; the path's states."""
    cfg = problem.config
    space = _space(problem)
    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(problem.valid)
    si = setup.getSpaceInformation()
    si.setStateValidityCheckingResolution(cfg.resolution_rad / space.getMaximumExtent())
    state = space.allocState()
    for i, v in enumerate(start):
        state[i] = float(v)
    setup.setStartState(state)
    goal = _FlangeGoal(si, problem, combos, radius)
    setup.setGoal(goal)
    if planner == "bitstar":
        objective = ob.PathLengthOptimizationObjective(si)
        nearest = min(float(np.linalg.norm(c - start)) for c in combos)
        objective.setCostThreshold(ob.Cost(cfg.bitstar_cost_factor * nearest))
        setup.setOptimizationObjective(objective)
        setup.setPlanner(og.BITstar(si))
    else:
        rrt = og.RRTConnect(si)
        rrt.setRange(cfg.range_rad)
        setup.setPlanner(rrt)
    # Process CPU time, not wall clock: on a shared machine the wall clock measures the neighbours.
    deadline = time.process_time() + time_limit
    status = setup.solve(ob.PlannerTerminationCondition(lambda: time.process_time() > deadline))
    if not setup.haveExactSolutionPath() or "Exact" not in str(status):
        return None
    if cfg.simplify:
        simplify_until = time.process_time() + min(1.0, time_limit)
        setup.simplifySolution(ob.PlannerTerminationCondition(lambda: time.process_time() > simplify_until))
    path = setup.getSolutionPath()
    return [np.array([path.getState(k)[i] for i in range(problem.dim)]) for k in range(path.getStateCount())]


def plan_episode(env: MultiUR5Env, config: OmplConfig) -> PlanResult:
    """Plan the env's current episode from its current state; whole-scene qpos waypoints."""
    _seed_once(config.seed)
    t0 = time.process_time()
    problem = CellProblem(env, config)
    start = problem.start_vector()

    def done(path: list[FloatArray] | None, reason: str = "") -> PlanResult:
        waypoints = None
        if path is not None:
            waypoints = np.stack([problem.start_qpos.copy() for _ in path])
            waypoints[:, problem.idx] = np.stack(path)
        return PlanResult(path is not None, time.process_time() - t0, waypoints, problem.checker.checks, reason)

    if not problem.checker.valid(problem.start_qpos):
        return done(None, "start closer than the clearance")
    goals = problem.combinations(env.targets, config.goal_radius)
    if not goals:
        return done(None, "no goal configuration found")
    remaining = config.time_limit_s - (time.process_time() - t0)
    if config.planner != "lift":
        return done(_solve(problem, start, goals, config.goal_radius, config.planner, max(remaining, 0.1)))
    lifts = problem.combinations(problem.lift_centres(), 0.05)
    if not lifts:
        return done(None, "no lifted waypoint found")
    first = _solve(problem, start, lifts, 0.05, "rrtconnect", max(remaining / 2, 0.1))
    if first is None:
        return done(None, "no path to the lifted waypoint")
    remaining = config.time_limit_s - (time.process_time() - t0)
    second = _solve(problem, first[-1], goals, config.goal_radius, "rrtconnect", max(remaining, 0.1))
    return done(None if second is None else [*first, *second[1:]])
