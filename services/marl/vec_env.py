"""A stable-baselines3 ``VecEnv`` with one slot per agent of a ``MultiUR5Env``.

This is how one SAC learns from every agent's transitions (Algorithm 2, lines 9-12):
each vector step yields N transitions ``(o_i, a_i, r_i, o_i')`` into the one replay
buffer, and the shared policy acts for every agent (decentralised execution).
All agents end together, so an episode end resets the whole scene.

With ``EnvConfig.min_arms`` an episode may have fewer arms than the vector has slots: the
slots of arms that sit it out carry zero observations and ``info["active"] = False``, and
:class:`ActiveSlotReplayBuffer` stores only the active slots' transitions.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.vec_env.base_vec_env import (
    VecEnv,
    VecEnvIndices,
    VecEnvObs,
    VecEnvStepReturn,
)

from services.sim.env import MultiUR5Env


class AgentSlotVecEnv(VecEnv):
    """Slot ``i`` of the vector is agent ``ur5_i`` of one shared scene."""

    def __init__(self, env: MultiUR5Env, seed: int | None = None) -> None:
        self.env = env
        self.agent_ids = list(env.possible_agents)
        first = self.agent_ids[0]
        super().__init__(len(self.agent_ids), env.observation_space(first), env.action_space(first))
        self._actions: np.ndarray = np.zeros((self.num_envs, *(self.action_space.shape or ())))
        self._next_seed = seed
        self.episode_returns = np.zeros(self.num_envs)
        self.episode_length = 0

    def _stack(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        idle = np.zeros(self.observation_space.shape or (), dtype=np.float32)
        return np.stack([obs.get(a, idle) for a in self.agent_ids]).astype(np.float32)

    def reset(self) -> VecEnvObs:
        return self._reset()

    def observe(self) -> np.ndarray:
        """Every slot's observation of the current state, e.g. after a controller changed
        what the agents see (the planner sets the right of way)."""
        return self._stack(self.env.observe())

    def _reset(self) -> np.ndarray:
        seed = self._seeds[0] if self._seeds[0] is not None else self._next_seed
        self._next_seed = None
        obs, infos = self.env.reset(seed=seed)
        self._reset_seeds()
        self.reset_infos = [infos.get(a, {"active": False}) for a in self.agent_ids]
        self.episode_returns[:] = 0.0
        self.episode_length = 0
        return self._stack(obs)

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self) -> VecEnvStepReturn:
        acts = {a: self._actions[i] for i, a in enumerate(self.agent_ids)}
        obs, rew, term, trunc, info = self.env.step(acts)
        rewards = np.array([rew.get(a, 0.0) for a in self.agent_ids], dtype=np.float32)
        self.episode_returns += rewards
        self.episode_length += 1
        done = not self.env.agents
        infos: list[dict[str, Any]] = [
            {**info[a], "active": True} if a in info else {"active": False} for a in self.agent_ids
        ]
        stacked = self._stack(obs)
        dones = np.full(self.num_envs, done)
        if done:
            truncated = bool(trunc[self.agent_ids[0]]) and not bool(term[self.agent_ids[0]])
            for i, item in enumerate(infos):
                item["terminal_observation"] = stacked[i]
                item["TimeLimit.truncated"] = truncated
                if item["active"]:
                    item["episode"] = {"r": float(self.episode_returns[i]), "l": self.episode_length}
                    item["is_success"] = item["team_success"]
            stacked = self._reset()
        return stacked, rewards, dones, infos

    def close(self) -> None:
        self.env.close()

    def _indices(self, indices: VecEnvIndices) -> Sequence[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return list(indices)

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return [getattr(self.env, attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(
        self, method_name: str, *method_args: Any, indices: VecEnvIndices = None, **kwargs: Any
    ) -> list[Any]:
        """Calls the shared scene's method once and returns its result for every slot."""
        result = getattr(self.env, method_name)(*method_args, **kwargs)
        return [result for _ in self._indices(indices)]

    def env_is_wrapped(
        self, wrapper_class: type[gym.Wrapper[Any, Any, Any, Any]], indices: VecEnvIndices = None
    ) -> list[bool]:
        return [False for _ in self._indices(indices)]


class ActiveSlotReplayBuffer(ReplayBuffer):
    """A replay buffer that stores one row per *active* agent's transition.

    SB3's buffer keeps one row per vector step with a column per slot, so it would also
    keep the idle slots of arms that sit an episode out (``EnvConfig.min_arms``). This one
    is laid out for a single slot and adds the active slots one by one: the same capacity
    in transitions, and sampling draws only real ones."""

    def __init__(
        self,
        buffer_size: int,
        observation_space: gym.spaces.Space[Any],
        action_space: gym.spaces.Space[Any],
        device: Any = "auto",
        n_envs: int = 1,
        **kwargs: Any,
    ) -> None:
        del n_envs  # the vector's slot count: rows here are single transitions
        super().__init__(buffer_size, observation_space, action_space, device, n_envs=1, **kwargs)

    def add(
        self,
        obs: np.ndarray,
        next_obs: np.ndarray,
        action: np.ndarray,
        reward: np.ndarray,
        done: np.ndarray,
        infos: list[dict[str, Any]],
    ) -> None:
        for i, info in enumerate(infos):
            if info.get("active", True):
                one = slice(i, i + 1)
                super().add(obs[one], next_obs[one], action[one], reward[one], done[one], [info])
