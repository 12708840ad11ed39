"""One VecEnv slot per agent: N transitions per vector step into one buffer."""

from __future__ import annotations

import numpy as np

from services.marl.vec_env import ActiveSlotReplayBuffer, AgentSlotVecEnv
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env


def test_slots_shapes_and_episode_end() -> None:
    venv = AgentSlotVecEnv(MultiUR5Env(EnvConfig(n_arms=3, horizon=4)), seed=1)
    assert venv.num_envs == 3
    obs = venv.reset()
    assert obs.shape == (3, venv.observation_space.shape[0])
    for _step in range(4):
        obs, rew, dones, infos = venv.step(np.zeros((3, *venv.action_space.shape), dtype=np.float32))
        assert rew.shape == (3,)
    assert dones.all()
    for info in infos:
        assert info["TimeLimit.truncated"] is True
        assert info["terminal_observation"].shape == obs.shape[1:]
        assert "is_success" in info
    assert venv.env.agents  # auto-reset


def test_seed_makes_reset_reproducible() -> None:
    a = AgentSlotVecEnv(MultiUR5Env(EnvConfig(n_arms=2)))
    b = AgentSlotVecEnv(MultiUR5Env(EnvConfig(n_arms=2)))
    a.seed(4)
    b.seed(4)
    assert np.array_equal(a.reset(), b.reset())
    assert a.env_method("set_tolerance", 0.07) == [None, None]
    assert a.get_attr("tolerance") == [0.07, 0.07]


def test_idle_slots_are_marked_and_the_buffer_keeps_only_active_transitions() -> None:
    """With fewer arms drawn than the vector has slots, the idle slots carry zeros and
    ``active: False``, and :class:`ActiveSlotReplayBuffer` stores only the active rows."""
    cfg = EnvConfig(n_arms=4, min_arms=2, layout_randomisation=True, horizon=2)
    venv = AgentSlotVecEnv(MultiUR5Env(cfg), seed=0)
    buffer = ActiveSlotReplayBuffer(100, venv.observation_space, venv.action_space, device="cpu", n_envs=4)
    stored = 0
    for _episode in range(6):
        obs = venv.reset()
        active = venv.env.n
        assert not obs[active:].any() and obs[:active].any()
        for _step in range(2):
            action = np.zeros((4, *venv.action_space.shape), dtype=np.float32)
            next_obs, rew, dones, infos = venv.step(action)
            assert [info["active"] for info in infos] == [i < active for i in range(4)]
            assert [("episode" in info) for info in infos] == [bool(dones[0]) and i < active for i in range(4)]
            buffer.add(obs, next_obs, action, rew, dones, infos)
            stored += active
            obs = next_obs
    assert buffer.size() == stored < 6 * 2 * 4
    batch = buffer.sample(stored)
    assert batch.observations.abs().sum(dim=1).min() > 0  # no idle (all-zero) row was stored
