"""The OMPL reference: validity at a clearance, timing at the joint limits, a solved episode."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from services.marl.config import EvalConfig
from services.marl.demonstrations import relabel_task_actions
from services.marl.evaluate import baseline_report
from services.marl.motion.clearance import ClearanceChecker
from services.marl.motion.ompl_planner import OmplConfig, plan_episode
from services.marl.motion.reference import OmplReferenceController
from services.marl.motion.timing import parametrise
from services.marl.registry import BASELINE_MODES, BASELINES, CENTRALISED, PRIVILEGED
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.ik import solve_position_ik
from services.sim.observation import OBS, POSITION_SCALE
from services.sim.ur5 import MAX_JOINT_SPEED

EASY_SEED = 10_006
"""An easy evaluation episode (4 arms, contested) that RRT-Connect solves in well under a second."""


def test_the_clearance_margin_flags_near_misses_and_ignores_the_fixed_base() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2))
    env.reset(seed=0)
    start = env.data.qpos.copy()
    assert ClearanceChecker(env, 0.02).valid(start)  # the bases stand on the table
    scratch = mujoco.MjData(env.model)
    scratch.qpos[:] = start
    point = env.data.site_xpos[env.flange_ids[0]].copy()
    point[2] = 0.04  # the wrist capsule comes within about 1 cm of the table
    q, err = solve_position_ik(
        env.model, scratch, qadr=env.qadr[0], dadr=env.dadr[0], site_id=int(env.flange_ids[0]), target=point
    )
    assert err < 1e-3
    low = start.copy()
    low[env.qadr[0]] = q
    checker = ClearanceChecker(env, 0.02)
    assert not checker.valid(low)
    assert (0, -1) in checker.pairs(low)
    assert checker.arm_alone_valid(low, 1) and not checker.arm_alone_valid(low, 0)


def test_timing_respects_the_joint_speed_and_ends_at_rest_on_the_last_waypoint() -> None:
    waypoints = np.array([[0.0, 0.0], [1.5, -0.5], [1.5, 1.0]])
    traj = parametrise(waypoints, dt=0.04, max_acceleration=15.0, max_jerk=500.0)
    assert np.abs(traj.velocities).max() <= MAX_JOINT_SPEED + 1e-6
    assert traj.positions[0] == pytest.approx(waypoints[0])
    assert traj.positions[-1] == pytest.approx(waypoints[-1])
    assert traj.duration >= 1.5 / MAX_JOINT_SPEED + 1.5 / MAX_JOINT_SPEED
    # phase synchronisation: every sample of the first segment lies on its straight line
    first = traj.positions[traj.positions[:, 0] < 1.5 - 1e-9]
    assert np.allclose(first[:, 1], -first[:, 0] / 3.0, atol=1e-6)


def test_the_plan_is_valid_at_the_clearance_and_ends_in_the_goal_region() -> None:
    env = MultiUR5Env(EnvConfig(action_mode="joint"))
    env.reset(seed=EASY_SEED)
    cfg = OmplConfig(time_limit_s=5.0)
    result = plan_episode(env, cfg)
    assert result.solved and result.waypoints is not None
    checker = ClearanceChecker(env, cfg.clearance)
    for a, b in zip(result.waypoints[:-1], result.waypoints[1:], strict=True):
        steps = int(np.ceil(np.linalg.norm(b - a) / cfg.resolution_rad)) + 1
        assert all(checker.valid(a + (b - a) * t) for t in np.linspace(0, 1, steps))
    final = result.waypoints[-1]
    scratch = mujoco.MjData(env.model)
    scratch.qpos[:] = final
    mujoco.mj_kinematics(env.model, scratch)
    errors = np.linalg.norm(scratch.site_xpos[env.flange_ids] - env.targets, axis=1)
    assert errors.max() <= cfg.goal_radius + 1e-9


def test_the_reference_is_a_centralised_privileged_baseline_that_solves_an_easy_episode() -> None:
    assert BASELINE_MODES["ompl"] == "joint" and "ompl" in PRIVILEGED and "ompl" in CENTRALISED
    env = MultiUR5Env(EnvConfig(action_mode="joint"))
    report = baseline_report(env, "ompl", EvalConfig(episodes=1, seed=EASY_SEED))
    assert report.success_rate == 1.0 and report.collision_rate == 0.0
    assert report.extra["privileged"] and report.extra["centralised"]
    planning = report.extra["planning"]["all"]
    assert planning["planned_share"] == 1.0 and planning["planning_s_p50"] > 0.0


def test_the_reference_refuses_cylindrical_mode() -> None:
    with pytest.raises(ValueError, match="joint"):
        OmplReferenceController(MultiUR5Env(EnvConfig(action_mode="cylindrical")))
    assert callable(BASELINES["ompl"])


def test_relabelled_actions_name_the_flange_displacement_in_the_base_frame() -> None:
    cfg = EnvConfig(n_arms=2)
    obs = np.zeros((2, 102), dtype=np.float32)
    nxt = obs.copy()
    nxt[0, OBS["flange"]] = np.array([0.012, 0.0, -0.006]) / POSITION_SCALE  # 1.2 cm, -0.6 cm per step
    nxt[1, OBS["flange"]] = np.array([1.0, 0.0, 0.0]) / POSITION_SCALE  # far beyond one step
    acts = relabel_task_actions(obs, nxt, cfg)
    per_step = cfg.max_flange_speed / cfg.control_hz
    assert acts[0] == pytest.approx([0.012 / per_step, 0.0, -0.006 / per_step], abs=1e-5)
    assert acts[1] == pytest.approx([1.0, 0.0, 0.0])
