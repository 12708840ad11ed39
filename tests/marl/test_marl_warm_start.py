"""The warm start fits the actor and the critics to the demonstrations in the buffer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch as th

from services.marl.config import TrainConfig
from services.marl.demonstrations import add_demonstrations
from services.marl.train import make_model, train
from services.marl.vec_env import AgentSlotVecEnv
from services.marl.warm_start import ACTION_CLIP, warm_start
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env


def small_config(out: Path, **kw: object) -> TrainConfig:
    env = EnvConfig(n_arms=2, target_distribution="spread", horizon=40)
    base = TrainConfig(
        env=env,
        total_timesteps=200,
        seed=1,
        out_dir=out,
        learning_starts=100,
        batch_size=64,
        buffer_size=5_000,
        net_arch=(32, 32),
        checkpoint_every=0,
        eval_every=0,
        tensorboard=False,
    )
    return base.with_(**kw)


def test_the_cloned_actor_moves_like_the_demonstrations(tmp_path: Path) -> None:
    cfg = small_config(tmp_path)
    venv = AgentSlotVecEnv(MultiUR5Env(cfg.env), seed=1)
    model = make_model(cfg, venv)
    buffer = model.replay_buffer
    assert buffer is not None
    add_demonstrations(buffer, cfg.env, controller="cylindrical", episodes=2, seed=0)
    rows = buffer.size()
    obs = th.as_tensor(buffer.observations[:rows].reshape(rows * 2, -1))
    demo = np.clip(buffer.actions[:rows].reshape(rows * 2, -1), -ACTION_CLIP, ACTION_CLIP)

    def error() -> float:
        with th.no_grad():
            acted = model.actor(obs, deterministic=True).numpy()
        return float(np.abs(acted - demo).mean())

    before = error()
    info = warm_start(model, rows=rows, steps=300, batch_size=64, seed=0)
    after = error()
    venv.close()
    assert info["steps"] == 300 and info["demonstration_rows"] == rows
    assert info["actor_nll_last"] < info["actor_nll_first"]
    assert after < 0.5 * before, (before, after)


def test_training_records_the_warm_start_with_its_demonstrations(tmp_path: Path) -> None:
    cfg = small_config(tmp_path / "run", demo_episodes=1, demo_controller="cylindrical", warm_start_steps=50)
    result = train(cfg)
    demos = result.demonstrations
    assert demos is not None
    ws = demos["warm_start"]
    assert ws["steps"] == 50 and ws["demonstration_rows"] * 2 == demos["transitions"]
    assert np.isfinite(ws["critic_loss_last"]) and ws["cpu_s"] > 0


def test_no_warm_start_without_steps(tmp_path: Path) -> None:
    result = train(small_config(tmp_path / "run", demo_episodes=1, demo_controller="cylindrical"))
    assert result.demonstrations is not None and result.demonstrations["warm_start"] == {"steps": 0}
