"""Baselines in the evaluation harness: each reaches on easy targets, each records its
action mode, the prioritised one yields to higher-priority arms."""

from __future__ import annotations

import numpy as np
import pytest

from services.marl.baselines import (
    CylindricalPController,
    PrioritisedController,
    ScriptedIKController,
    cylindrical_to_task,
)
from services.marl.evaluate import run_episodes
from services.marl.planner import CLEARANCES, PlannedController, candidate_orders
from services.marl.registry import BASELINE_MODES, BASELINES
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.ik import solve_position_ik
from services.sim.observation import OBS


def test_ik_solves_reachable_targets() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1))
    env.reset(seed=0)
    import mujoco

    scratch = mujoco.MjData(env.model)
    scratch.qpos[:] = env.data.qpos
    target = env.targets[0]
    q, err = solve_position_ik(
        env.model,
        scratch,
        qadr=env.qadr[0],
        dadr=env.dadr[0],
        site_id=int(env.flange_ids[0]),
        target=target,
    )
    assert err < 1e-3
    assert q.shape == (6,)


def test_scripted_ik_baseline_reaches_single_arm() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="joint"))
    report = run_episodes(env, ScriptedIKController(env), episodes=10, seed=10_000)
    assert report.mean_reach_rate >= 0.6
    assert report.mean_steps_to_reach is not None


@pytest.mark.parametrize("kind", sorted(BASELINES))
def test_every_baseline_reaches_spread_targets_and_records_its_mode(kind: str) -> None:
    cfg = EnvConfig(n_arms=2, target_distribution="spread", action_mode=BASELINE_MODES[kind])
    env = MultiUR5Env(cfg)
    report = run_episodes(env, BASELINES[kind](env), episodes=4, seed=10_000, controller_name=kind)
    assert report.env_config["action_mode"] == BASELINE_MODES[kind]
    assert report.env_config["target_distribution"] == "spread"
    assert report.mean_reach_rate > 0.5


def test_baselines_refuse_the_wrong_action_mode() -> None:
    with pytest.raises(ValueError, match="joint"):
        ScriptedIKController(MultiUR5Env(EnvConfig(n_arms=1, action_mode="task")))
    with pytest.raises(ValueError):
        CylindricalPController(MultiUR5Env(EnvConfig(n_arms=1, action_mode="joint")))


def test_prioritised_lower_arm_backs_off_when_too_close() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2, action_mode="cylindrical"))
    obs, _ = env.reset(seed=0)
    free = CylindricalPController(env)(obs)
    far = PrioritisedController(env, clearance=0.0)
    far.reset()
    assert np.allclose(far(obs)["ur5_1"], free["ur5_1"])  # never blocked
    near = PrioritisedController(env, clearance=10.0)
    near.reset()
    acts = near(obs)
    assert np.allclose(acts["ur5_0"], free["ur5_0"])  # the first arm never yields
    assert not np.allclose(acts["ur5_1"], free["ur5_1"])  # the second backs off home


def test_cylindrical_command_converts_to_the_same_task_velocity() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="task"))
    obs, _ = env.reset(seed=2)
    cmd = np.array([0.1, 0.0, -0.2])  # no pan: radial and vertical only
    act = cylindrical_to_task(env, 0, cmd)
    flange = np.asarray(obs["ur5_0"][OBS["flange"]], dtype=np.float64)
    radial = flange[:2] / np.linalg.norm(flange[:2])
    assert np.allclose(act[:2], 0.1 * radial, atol=1e-6)
    assert act[2] == pytest.approx(-0.2)


def test_candidate_orders_cover_every_order_or_a_seeded_sample() -> None:
    rng = np.random.default_rng(0)
    assert len(set(candidate_orders(4, 24, rng))) == 24
    sample = candidate_orders(5, 10, rng)
    assert sample[0] == (0, 1, 2, 3, 4) and len(set(sample)) == 10
    assert all(sorted(o) == list(range(5)) for o in sample)


def test_planner_picks_an_order_the_index_rule_misses_and_plays_what_it_simulated() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=4, action_mode="cylindrical"))
    obs, _ = env.reset(seed=25)
    before = env.data.qpos.copy()
    planner = PlannedController(env)
    planner.reset()
    assert np.array_equal(env.data.qpos, before)  # the look-ahead left no trace
    chosen = planner.chosen
    assert chosen is not None and chosen.success and chosen.order != (0, 1, 2, 3)
    assert not planner._simulate((0, 1, 2, 3), max(CLEARANCES), env.snapshot()).success
    env.reset(seed=25)
    planner.reset()
    steps, info = 0, {}
    while env.agents:
        obs, _, _, _, infos = env.step(planner(obs))
        info, steps = infos["ur5_0"], steps + 1
    assert info["team_success"] and steps == chosen.steps


def test_the_planner_makes_its_order_the_observed_right_of_way() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=4, action_mode="cylindrical", n_neighbour_arms=3, right_of_way=True))
    env.reset(seed=25)
    planner = PlannedController(env)
    planner.reset()
    assert planner.chosen is not None
    assert tuple(int(k) for k in np.argsort(env.rank)) == planner.chosen.order
