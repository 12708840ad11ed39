"""Disruptions: a stopped arm stays where it stopped; moved targets are new and observed."""

from __future__ import annotations

import numpy as np
import pytest

from services.marl.baselines import CylindricalPController
from services.marl.disruption import KINDS, DisruptionConfig, _Freeze, run_disrupted
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.observation import OBS, POSITION_SCALE


def test_a_stopped_arm_holds_its_pose_while_the_other_keeps_moving() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2, target_distribution="spread", action_mode="cylindrical"))
    obs, _ = env.reset(seed=10_000)
    ctrl = CylindricalPController(env)
    for _ in range(5):
        obs, *_ = env.step(ctrl(obs))
    env.action_filter = _Freeze(env, 0)
    still = env.data.qpos[env.qadr[0]].copy()
    other = env.data.qpos[env.qadr[1]].copy()
    for _ in range(10):
        obs, *_ = env.step(ctrl(obs))
    assert np.abs(env.data.qpos[env.qadr[0]] - still).max() < 0.02  # the servos brake it within a step
    assert np.abs(env.data.qpos[env.qadr[1]] - other).max() > 0.05


def test_moved_targets_are_new_and_in_the_observation() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2))
    env.reset(seed=10_000)
    before = env.targets.copy()
    after = env.move_targets()
    assert not np.allclose(before, after)
    obs = env.observe()["ur5_0"]
    local = env.base_rot[0].T @ (after[0] - env.base_pos[0])
    assert obs[OBS["target"]] * POSITION_SCALE == pytest.approx(local, abs=1e-5)


def test_run_disrupted_reports_only_disrupted_episodes_and_restores_the_filter() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2, target_distribution="spread", action_mode="cylindrical"))
    ctrl = CylindricalPController(env)
    for kind in KINDS:
        out = run_disrupted(env, ctrl, DisruptionConfig(kind=kind), episodes=3, seed=10_000)
        assert env.action_filter is None
        assert out["disrupted_episodes"] == sum(r["disrupted"] for r in out["rows"])
        assert all(10 <= r["step"] <= 30 for r in out["rows"])
    assert out["success_rate"] is not None
