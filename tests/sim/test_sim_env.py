"""MultiUR5Env: PettingZoo API, seeding, observation, each reward term, collisions."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

from services.marl.baselines import CartesianPController, CylindricalPController
from services.sim.config import EnvConfig
from services.sim.env import _READY_FLANGE_ANGLE, MultiUR5Env, obs_size
from services.sim.scene import LayoutSpec
from services.sim.ur5 import MAX_JOINT_SPEED

ZERO_W = {
    "w_progress": 0.0,
    "w_reach": 0.0,
    "w_precision": 0.0,
    "w_group": 0.0,
    "w_success": 0.0,
    "w_collision": 0.0,
    "w_proximity": 0.0,
    "w_action": 0.0,
}


def test_pettingzoo_parallel_api() -> None:
    parallel_api_test(MultiUR5Env(EnvConfig(n_arms=3)), num_cycles=100)


def test_pettingzoo_seed_test() -> None:
    parallel_seed_test(lambda: MultiUR5Env(EnvConfig(n_arms=2, action_mode="task")), num_cycles=60)


def test_observation_size_is_independent_of_n() -> None:
    sizes = set()
    for n in (1, 2, 4, 5):
        env = MultiUR5Env(EnvConfig(n_arms=n))
        obs, _ = env.reset(seed=0)
        assert env.agents == [f"ur5_{i}" for i in range(n)]
        sizes |= {o.shape[0] for o in obs.values()}
    assert sizes == {obs_size(EnvConfig())}


def test_reset_is_deterministic_and_seeds_differ() -> None:
    a, b = MultiUR5Env(EnvConfig()), MultiUR5Env(EnvConfig())
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=5)
    assert all(np.array_equal(oa[k], ob[k]) for k in oa)
    b.reset(seed=6)
    assert not np.allclose(a.targets, b.targets)


def test_targets_are_reachable_separated_and_overlap() -> None:
    env = MultiUR5Env(EnvConfig(target_distribution="spread"))
    in_other_reach = 0
    for seed in range(40):
        env.reset(seed=seed)
        t = env.targets
        r = np.linalg.norm(t - env.shoulder, axis=1)
        assert np.all(r <= env.config.target_max_radius + 1e-9)
        assert np.all(r >= env.config.target_min_radius - 1e-9)
        assert np.all(t[:, 2] >= env.config.target_min_height - 1e-9)
        for i in range(4):
            for j in range(i + 1, 4):
                assert np.linalg.norm(t[i] - t[j]) >= env.config.target_min_separation
            others = np.delete(env.shoulder, i, axis=0)
            in_other_reach += int(np.min(np.linalg.norm(others - t[i], axis=1)) < 0.85)
    assert in_other_reach > 10  # the overlap region is sampled too


def _put_targets_on_flanges(env: MultiUR5Env, arms: list[int]) -> None:
    flange = env.data.site_xpos[env.flange_ids].copy()
    for i in arms:
        env.targets[i] = flange[i]
    env.model.site_pos[env.target_ids] = env.targets
    env._prev_dist = env._distances()


def test_progress_term() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="task", **{**ZERO_W, "w_progress": 10.0}))
    obs, _ = env.reset(seed=1)
    d0 = env._distances()[0]
    ctrl = CartesianPController(env)
    _, rew, _, _, info = env.step(ctrl(obs))
    d1 = info["ur5_0"]["distance"]
    assert d1 < d0
    assert rew["ur5_0"] == pytest.approx(10.0 * (d0 - d1))


def test_reach_and_group_terms() -> None:
    cfg = EnvConfig(n_arms=2, action_mode="joint", **{**ZERO_W, "w_reach": 1.0, "w_group": 3.0}, hold_steps=100)
    env = MultiUR5Env(cfg)
    env.reset(seed=2)
    _put_targets_on_flanges(env, [0])
    zero = {a: np.zeros(6) for a in env.agents}
    _, rew, _, _, info = env.step(zero)
    assert info["ur5_0"]["reached"] and not info["ur5_1"]["reached"]
    assert rew["ur5_0"] == pytest.approx(1.0)
    assert rew["ur5_1"] == pytest.approx(0.0)
    _put_targets_on_flanges(env, [0, 1])
    _, rew, _, _, _ = env.step(zero)
    assert rew["ur5_0"] == pytest.approx(4.0)
    assert rew["ur5_1"] == pytest.approx(4.0)


def test_success_ends_episode_after_hold() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2, action_mode="joint", hold_steps=3, **{**ZERO_W, "w_success": 5.0}))
    env.reset(seed=3)
    _put_targets_on_flanges(env, [0, 1])
    zero = {a: np.zeros(6) for a in env.agents}
    for _ in range(2):
        _, rew, term, _, _ = env.step(zero)
        assert not any(term.values())
    _, rew, term, _, info = env.step(zero)
    assert all(term.values()) and info["ur5_0"]["team_success"]
    assert rew["ur5_0"] == pytest.approx(5.0)
    assert env.agents == []


def test_action_penalty() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="joint", **{**ZERO_W, "w_action": 0.5}))
    env.reset(seed=4)
    a = np.array([0.2, -0.2, 0.1, 0.0, 0.0, 0.1])
    _, rew, _, _, _ = env.step({"ur5_0": a})
    assert rew["ur5_0"] == pytest.approx(-0.5 * float(np.mean(a**2)))


def _head_on_env(**weights: float) -> MultiUR5Env:
    layout = LayoutSpec(base_positions=((-0.45, 0.0, 0.0), (0.45, 0.0, 0.0)), base_yaws=(0.0, 3.1416))
    cfg = EnvConfig(n_arms=2, layout=layout, action_mode="cylindrical", horizon=60, **{**ZERO_W, **weights})
    return MultiUR5Env(cfg)


def _drive_together(env: MultiUR5Env) -> tuple[list[dict[str, float]], list[dict[str, bool]], list]:
    obs, _ = env.reset(seed=0)
    for i in range(2):  # both flanges face the other arm
        env.data.qpos[env.qadr[i][0]] = -_READY_FLANGE_ANGLE
    mujoco.mj_forward(env.model, env.data)
    meeting = np.array([0.0, 0.0, 0.35])
    env.targets[:] = meeting  # both arms are sent to the same point
    env.model.site_pos[env.target_ids] = env.targets
    env._prev_dist = env._distances()
    ctrl = CylindricalPController(env)
    rewards, terms, infos = [], [], []
    while env.agents:
        obs = env._observe()
        obs, rew, term, _, info = env.step(ctrl(obs))
        rewards.append(rew)
        terms.append(term)
        infos.append(info)
    return rewards, terms, infos


def test_two_arms_driven_into_each_other_are_penalised_and_terminated() -> None:
    env = _head_on_env(w_collision=10.0)
    rewards, terms, infos = _drive_together(env)
    last = infos[-1]
    assert last["ur5_0"]["collision"] and last["ur5_1"]["collision"]
    assert all(terms[-1].values())
    assert len(rewards) < 60
    assert rewards[-1]["ur5_0"] == pytest.approx(-10.0)
    assert all(r["ur5_0"] == 0.0 for r in rewards[:-1])


def test_collision_termination_can_be_disabled_and_proximity_penalty() -> None:
    env = _head_on_env(w_proximity=1.0)
    env.config = env.config.with_(collision_termination=False)
    rewards, _, infos = _drive_together(env)
    assert len(rewards) == 60  # ran to the horizon despite contacts
    assert any(i["ur5_0"]["collision"] for i in infos)
    assert min(r["ur5_0"] for r in rewards) < -0.5


def test_table_contact_is_a_collision() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="joint", **{**ZERO_W, "w_collision": 2.0}))
    env.reset(seed=0)
    # Shoulder lift down at full speed: the upper arm swings into the table.
    act = np.array([0.0, 1.0, -1.0, 0.0, 0.0, 0.0])
    info: dict = {}
    for _ in range(30):
        _, rew, term, _, info = env.step({"ur5_0": act})
        if term["ur5_0"]:
            break
    assert info["ur5_0"]["collision"]
    assert rew["ur5_0"] == pytest.approx(-2.0)


def test_horizon_truncates() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2, action_mode="joint", horizon=5))
    env.reset(seed=0)
    for _k in range(5):
        _, _, term, trunc, _ = env.step({a: np.zeros(6) for a in env.agents})
    assert all(trunc.values()) and not any(term.values())
    assert env.agents == []


@pytest.mark.parametrize("mode", ["task", "cylindrical"])
def test_task_space_modes_reach_with_a_p_controller(mode: str) -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode=mode))  # type: ignore[arg-type]
    ctrl = CartesianPController(env) if mode == "task" else CylindricalPController(env)
    wins = 0
    for seed in range(10):
        obs, _ = env.reset(seed=seed)
        info: dict = {}
        while env.agents:
            obs, _, _, _, info = env.step(ctrl(obs))
        wins += int(info["ur5_0"]["team_success"])
    assert wins >= 8


def test_neighbour_points_are_observed_within_radius() -> None:
    layout = LayoutSpec(base_positions=((-0.4, 0.0, 0.0), (0.4, 0.0, 0.0)), base_yaws=(0.0, 3.1416))
    env = MultiUR5Env(EnvConfig(n_arms=2, layout=layout))
    obs, _ = env.reset(seed=0)
    slots = obs["ur5_0"][-4 * env.config.n_neighbour_points :].reshape(-1, 4)
    valid = slots[slots[:, 3] == 1.0]
    assert len(valid) > 0
    assert np.all(np.linalg.norm(valid[:, :3] * 0.85 - [0, 0, 0.089159], axis=1) <= 0.85 + 1e-5)
    single = MultiUR5Env(EnvConfig(n_arms=1))
    o1, _ = single.reset(seed=0)
    assert np.all(o1["ur5_0"][-4 * single.config.n_neighbour_points :] == 0.0)


def test_precision_term_pays_for_converging() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=1, action_mode="joint", tolerance=0.02, **{**ZERO_W, "w_precision": 2.0}))
    env.reset(seed=5)
    flange = env.data.site_xpos[env.flange_ids[0]].copy()
    env.targets[0] = flange + np.array([0.01, 0.0, 0.0])  # 1 cm away: half the tolerance
    env.model.site_pos[env.target_ids] = env.targets
    _, rew, _, _, info = env.step({"ur5_0": np.zeros(6)})
    d = info["ur5_0"]["distance"]
    assert d == pytest.approx(0.01, abs=2e-3)
    assert rew["ur5_0"] == pytest.approx(2.0 * (1.0 - d / 0.02))
    env.targets[0] = flange + np.array([0.05, 0.0, 0.0])  # outside the tolerance: nothing
    env.model.site_pos[env.target_ids] = env.targets
    _, rew, _, _, _ = env.step({"ur5_0": np.zeros(6)})
    assert rew["ur5_0"] == 0.0


def test_layout_randomisation_draws_a_new_scene_each_reset_and_is_seeded() -> None:
    cfg = EnvConfig(n_arms=3, layout_randomisation=True)
    a, b = MultiUR5Env(cfg), MultiUR5Env(cfg)
    a.reset(seed=3)
    first = a.layout
    b.reset(seed=3)
    assert b.layout == first and np.array_equal(a.targets, b.targets)
    a.reset(seed=4)
    assert a.layout != first and a.layout != LayoutSpec.compact(3)
    np.testing.assert_allclose(a.model.body("ur5_0/base").pos, a.layout.base_positions[0], atol=1e-9)
    obs, *_ = a.step({agent: np.zeros(3) for agent in a.agents})
    assert set(obs) == set(a.agents)
    fixed = MultiUR5Env(cfg.with_(layout=LayoutSpec.compact(3)))
    fixed.reset(seed=4)
    assert fixed.layout == LayoutSpec.compact(3)  # an explicit layout is kept


def test_min_arms_draws_each_episodes_arm_count_and_the_first_agents_play() -> None:
    cfg = EnvConfig(n_arms=5, min_arms=2, layout_randomisation=True, horizon=3)
    env = MultiUR5Env(cfg)
    assert env.possible_agents == [f"ur5_{i}" for i in range(5)]
    counts = set()
    for seed in range(12):
        obs, infos = env.reset(seed=seed)
        counts.add(env.n)
        assert env.layout.n_arms == env.n and 2 <= env.n <= 5
        assert env.agents == env.possible_agents[: env.n] == list(obs) == list(infos)
        obs, rew, term, trunc, info = env.step({a: np.zeros(3) for a in env.possible_agents})
        assert list(obs) == list(rew) == list(info) == env.possible_agents[: env.n]
    assert counts == {2, 3, 4, 5}
    with pytest.raises(ValueError, match="min_arms"):
        MultiUR5Env(cfg.with_(min_arms=6)).reset(seed=0)


def test_restoring_a_snapshot_replays_the_episode_bit_for_bit() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=3, n_neighbour_arms=2))
    env.reset(seed=5)
    rng = np.random.default_rng(0)
    actions = [{a: rng.uniform(-1, 1, 3) for a in env.possible_agents} for _ in range(40)]
    for act in actions[:5]:
        env.step(act)
    snap = env.snapshot()

    def play() -> list[tuple[np.ndarray, float]]:
        out = []
        for act in actions[5:]:
            if not env.agents:
                break
            obs, rewards, *_ = env.step(act)
            out.append((obs["ur5_0"].copy(), rewards["ur5_0"]))
        return out

    first = play()
    env.restore(snap)
    second = play()
    assert len(first) == len(second) > 0
    assert all(np.array_equal(a, b) and r == s for (a, r), (b, s) in zip(first, second, strict=True))


def test_joint_velocities_are_the_actuator_set_points_of_a_step() -> None:
    """``joint_velocities`` (the safety layer's kinematic look-ahead) is what a step commands."""
    env = MultiUR5Env(EnvConfig(n_arms=2, action_mode="task"))
    env.reset(seed=3)
    act = np.random.default_rng(0).uniform(-1, 1, size=(2, 3))
    qdot = env.joint_velocities(act)
    env.step({a: act[i] for i, a in enumerate(env.possible_agents)})
    assert qdot.shape == (2, 6)
    assert np.allclose(env.data.ctrl[env.act_ids.ravel()], qdot.ravel())
    assert np.abs(qdot).max() <= MAX_JOINT_SPEED + 1e-9
