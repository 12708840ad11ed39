"""One VecEnv slot per agent: N transitions per vector step into one buffer."""

from __future__ import annotations

import numpy as np

from services.marl.vec_env import AgentSlotVecEnv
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
