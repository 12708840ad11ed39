"""Demonstrations in the replay buffer, after Ha et al. (CoRL 2020), who mix planner
(BiRRT) transitions into SAC's buffer. Ours come from a hand-written baseline
(``services.marl.baselines``) acting in the training action mode; only episodes in
which the team succeeds are kept, so the buffer starts with examples of coordination
rather than of the baseline's collisions.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer

from services.marl.baselines import BASELINES
from services.marl.vec_env import AgentSlotVecEnv
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env


def add_demonstrations(
    buffer: ReplayBuffer,
    env_config: EnvConfig,
    *,
    controller: str,
    episodes: int,
    seed: int,
    max_attempts_factor: int = 20,
) -> dict[str, Any]:
    """Run ``controller`` until ``episodes`` successful team episodes were stored.

    Every agent's transition goes in, exactly as the training loop stores them (the
    terminal observation replaces the auto-reset one). Gives up after
    ``episodes * max_attempts_factor`` attempts. Returns counts for the run record.
    """
    env = MultiUR5Env(env_config.with_(seed=seed))
    venv = AgentSlotVecEnv(env, seed=seed)
    ctrl = BASELINES[controller](env)
    stored = attempts = transitions = 0
    cpu0, wall0 = time.process_time(), time.perf_counter()
    try:
        obs = np.asarray(venv.reset())
        while stored < episodes and attempts < episodes * max_attempts_factor:
            attempts += 1
            ctrl.reset()
            obs = venv.observe()
            episode: list[tuple[Any, ...]] = []
            done = False
            while not done:
                acts = ctrl({a: obs[i] for i, a in enumerate(venv.agent_ids)})
                idle = np.zeros(venv.action_space.shape or (), dtype=np.float32)  # arms sitting out
                action = np.stack([acts.get(a, idle) for a in venv.agent_ids]).astype(np.float32)
                stepped, rewards, dones, infos = venv.step(action)
                next_obs = np.asarray(stepped)
                done = bool(dones[0])
                real_next = next_obs.copy()
                if done:
                    real_next = np.stack([info["terminal_observation"] for info in infos])
                episode.append((obs.copy(), real_next, action, rewards, dones, infos))
                obs = next_obs
            if not bool(episode[-1][5][0]["team_success"]):
                continue
            for o, nxt, a, r, d, inf in episode:
                buffer.add(o, nxt, a, r, d, inf)
            stored += 1
            transitions += sum(bool(info.get("active", True)) for step in episode for info in step[5])
    finally:
        venv.close()
    return {
        "controller": controller,
        "episodes_stored": stored,
        "episodes_attempted": attempts,
        "transitions": transitions,
        "cpu_s": time.process_time() - cpu0,
        "wall_s": time.perf_counter() - wall0,
    }
