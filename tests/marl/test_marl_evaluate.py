"""The deployed policy's decision: one batched forward pass, the same actions as SB3's."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from services.marl.artifact import load_policy_artifact
from services.marl.evaluate import PolicyController, eval_env_config, use_eval_threads
from services.sim.env import MultiUR5Env

COMMITTED = Path(__file__).resolve().parents[2] / "bench" / "results" / "policies" / "ur5x4_contested"


def test_the_deterministic_decision_is_sb3s_predict() -> None:
    """``PolicyController`` skips ``model.predict``'s per-call checks; its actions are
    ``predict(deterministic=True)``'s, bit for bit, along an evaluation episode."""
    use_eval_threads()
    model, meta = load_policy_artifact(COMMITTED)
    env = MultiUR5Env(eval_env_config(meta["env_config"], n_arms=4, layout=None, tolerance=None))
    controller = PolicyController(model, env.possible_agents)
    obs, _ = env.reset(seed=10000)
    steps = 0
    while env.agents and steps < 20:
        ours = controller(obs)
        batch = np.stack([obs[a] for a in env.possible_agents if a in obs])
        theirs, _ = model.predict(batch, deterministic=True)
        for i, agent in enumerate(a for a in env.possible_agents if a in obs):
            np.testing.assert_array_equal(ours[agent], np.asarray(theirs[i], dtype=np.float64))
        obs, *_ = env.step(ours)
        steps += 1
    assert steps == 20
