"""The named observation layout is the one the environment writes."""

from __future__ import annotations

import numpy as np
import pytest

from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env, obs_size
from services.sim.observation import ARM_WIDTH, OBS, OWN_OBS, POSITION_SCALE, layout_table


def test_layout_slices_match_the_observation() -> None:
    env = MultiUR5Env(EnvConfig(n_arms=2))
    obs, _ = env.reset(seed=1)
    x = obs["ur5_0"]
    assert x.shape == (obs_size(env.config),)
    assert np.allclose(x[OBS["sin_q"]] ** 2 + x[OBS["cos_q"]] ** 2, 1.0, atol=1e-5)
    assert np.allclose(x[OBS["delta"]], x[OBS["target"]] - x[OBS["flange"]], atol=1e-5)
    dist = env._distances()[0] / POSITION_SCALE
    assert x[OBS["distance"]][0] == np.float32(dist)
    assert x[OBS["time_left"]][0] == 1.0
    rows = layout_table(env.config.n_neighbour_points)
    assert rows[-1]["start"] == OWN_OBS and rows[-1]["stop"] == x.shape[0]
    assert [r["stop"] for r in rows[:-1]] == [r["start"] for r in rows[1:]]


def test_neighbour_arm_slots_carry_the_neighbours_own_target_and_motion() -> None:
    cfg = EnvConfig(n_arms=3, n_neighbour_arms=3)
    env = MultiUR5Env(cfg)
    obs, _ = env.reset(seed=4)
    rows = layout_table(cfg.n_neighbour_points, cfg.n_neighbour_arms)
    arms = next(r for r in rows if r["name"] == "neighbour_arms")
    assert [r["stop"] for r in rows[:-1]] == [r["start"] for r in rows[1:]]
    assert rows[-1]["stop"] == obs["ur5_0"].shape[0] == obs_size(cfg)
    slots = obs["ur5_0"][arms["start"] : arms["stop"]].reshape(3, ARM_WIDTH)  # type: ignore[misc]
    assert slots[:, -1].tolist() == [1.0, 1.0, 0.0]  # two other arms, one padded slot
    assert np.all(slots[2] == 0.0) and np.all(slots[:, 6:9] == 0.0)  # at rest after reset
    j = int(env._neighbour_arms[0, 0])
    world_target = env.base_rot[0] @ (slots[0, 3:6] * POSITION_SCALE) + env.base_pos[0]
    assert np.allclose(world_target, env.targets[j], atol=1e-5)
    before = env.data.site_xpos[env.flange_ids[j]].copy()
    obs, *_ = env.step({a: np.full(3, 0.5) for a in env.agents})
    moved = env.data.site_xpos[env.flange_ids[j]] - before
    slots = obs["ur5_0"][arms["start"] : arms["stop"]].reshape(3, ARM_WIDTH)  # type: ignore[misc]
    velocity = env.base_rot[0] @ slots[0, 6:9] * cfg.max_flange_speed
    assert np.allclose(velocity, moved * cfg.control_hz, atol=1e-4)
    assert np.linalg.norm(velocity) > 0.05


def test_right_of_way_is_observed_per_slot_and_only_the_lower_arm_keeps_clear() -> None:
    cfg = EnvConfig(n_arms=3, n_neighbour_arms=3, right_of_way=True)
    env = MultiUR5Env(cfg)
    obs, _ = env.reset(seed=2)
    rows = {r["name"]: r for r in layout_table(cfg.n_neighbour_points, 3, right_of_way=True)}
    assert rows["neighbours"]["stop"] == obs["ur5_0"].shape[0] == obs_size(cfg)
    env.set_right_of_way([2, 0, 1])  # arm 2 goes first, arm 1 gives way to both
    obs = env.observe()
    way = rows["right_of_way"]
    for i, agent in enumerate(env.agents):
        seen = obs[agent][way["start"] : way["stop"]]  # type: ignore[misc]
        slots = env._neighbour_arms[i]
        expected = [0.0 if j < 0 else (1.0 if env.rank[j] < env.rank[i] else -1.0) for j in slots]
        assert seen.tolist() == expected
    clearance = env._min_clearance(env.link_points())
    assert np.isinf(clearance[2]) and np.isfinite(clearance[1]) and np.isfinite(clearance[0])
    with pytest.raises(ValueError, match="n_neighbour_arms"):
        MultiUR5Env(EnvConfig(right_of_way=True))


def test_right_of_way_leaves_the_episode_of_a_seed_as_it_was() -> None:
    plain = MultiUR5Env(EnvConfig(n_arms=3, n_neighbour_arms=2))
    ranked = MultiUR5Env(EnvConfig(n_arms=3, n_neighbour_arms=2, right_of_way=True))
    plain.reset(seed=9)
    ranked.reset(seed=9)
    assert np.array_equal(plain.targets, ranked.targets)
    assert np.array_equal(plain.data.qpos, ranked.data.qpos)
