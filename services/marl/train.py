"""Shared-parameter SAC training (the paper's Algorithm 2).

One SB3 SAC (twin Q networks, target networks with Polyak factor tau, automatic
temperature by Eq. 9) acts for every agent and learns from every agent's transitions:
the :class:`AgentSlotVecEnv` puts N transitions per vector step into one replay buffer
(Algorithm 2 lines 9-12); each update phase (lines 13-18) minimises Eqs. 11 and 12.

``train()`` is build -> callbacks -> learn -> summarise -> package, one function each.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import torch
from stable_baselines3 import SAC
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EveryNTimesteps
from stable_baselines3.common.utils import set_random_seed

from services.marl.artifact import load_policy_artifact, save_policy_artifact
from services.marl.callbacks import (
    KeepBestEvaluation,
    ProgressCallback,
    StopOnTeamSuccess,
    TeamEpisodeMonitor,
    TeamEvalCallback,
    ToleranceCurriculum,
    UpdateCounter,
)
from services.marl.checkpoint import CHECKPOINT_DIR, Checkpoint, ResumableCheckpoints, config_digest, restore
from services.marl.config import TrainConfig
from services.marl.demonstrations import add_demonstrations
from services.marl.plots import plot_learning_curves
from services.marl.safety import install_safety_layer
from services.marl.vec_env import ActiveSlotReplayBuffer, AgentSlotVecEnv
from services.marl.warm_start import warm_start
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env

DEMO_SEED_OFFSET = 1_000_000
"""Demonstration episodes use ``seed + DEMO_SEED_OFFSET``, a stream apart from training."""


@dataclass
class TrainResult:
    """What a training run produced."""

    artifact_path: Path
    timesteps: int
    wall_time_s: float
    stopped_early: bool
    cancelled: bool
    final_tolerance: float
    success_rate: float
    collision_rate: float
    updates_per_s: float
    transitions_per_s: float
    target_reached_at: int | None = None
    eval_success_rate: float | None = None
    eval_collision_rate: float | None = None
    curve: list[dict[str, float]] = field(default_factory=list)
    eval_curve: list[dict[str, float]] = field(default_factory=list)
    curve_png: Path | None = None
    demonstrations: dict[str, Any] | None = None
    stored_transitions: int | None = None
    """Transitions in the replay buffer at the end (demonstrations included, at most its
    capacity): below ``timesteps`` when some agents sat episodes out (``min_arms``)."""
    resumed_from: int | None = None
    """Transitions of the checkpoint this run continued from (None: from scratch)."""

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["artifact_path"] = str(self.artifact_path)
        data["curve_png"] = None if self.curve_png is None else str(self.curve_png)
        return data


@dataclass
class RunCallbacks:
    """The callbacks of one run and the ones whose data the summary reads."""

    all: list[BaseCallback]
    monitor: TeamEpisodeMonitor
    updates: UpdateCounter
    evaluator: TeamEvalCallback | None = None
    stopper: StopOnTeamSuccess | None = None


def deployed_env(env_config: EnvConfig, config: TrainConfig) -> MultiUR5Env:
    """An env under the run's safety layer, if it trains with one (``TrainConfig.safety_layer``)."""
    env = MultiUR5Env(env_config)
    install_safety_layer(env, config.safety if config.safety_layer else None)
    return env


def make_model(config: TrainConfig, venv: AgentSlotVecEnv) -> SAC:
    """SAC with the configured hyper-parameters (Algorithm 2 lines 1-5)."""
    if config.n_steps > 1 and config.env.min_arms is not None:
        raise ValueError("n_steps > 1 needs every slot active (min_arms stores only active rows)")
    tb = str(config.out_dir / "tb") if config.tensorboard else None
    return SAC(
        "MlpPolicy",
        venv,
        learning_rate=config.learning_rate,
        buffer_size=config.buffer_size,
        learning_starts=config.learning_starts,
        batch_size=config.batch_size,
        tau=config.tau,
        gamma=config.gamma,
        n_steps=config.n_steps,
        train_freq=config.train_freq,
        gradient_steps=config.gradient_steps,
        ent_coef=config.ent_coef,
        target_entropy=config.target_entropy if config.target_entropy is not None else "auto",
        policy_kwargs={"net_arch": list(config.net_arch)},
        # Only when episodes may leave slots idle: the default buffer keeps past runs exact.
        replay_buffer_class=ActiveSlotReplayBuffer if config.env.min_arms is not None else None,
        tensorboard_log=tb,
        seed=config.seed,
        device=config.device,
        verbose=0,
    )


def build(config: TrainConfig, resume: Checkpoint | None = None) -> tuple[AgentSlotVecEnv, SAC, dict[str, Any] | None]:
    """Training env, model (optionally fine-tuned from an artifact, or restored from a
    checkpoint of an earlier attempt), demonstrations."""
    torch.set_num_threads(config.torch_threads)
    # A resumed run draws fresh episodes: the seed moves on by the transitions done.
    seed = config.seed if resume is None else config.seed + resume.timesteps
    set_random_seed(seed)
    Path(config.out_dir).mkdir(parents=True, exist_ok=True)
    venv = AgentSlotVecEnv(deployed_env(config.env.with_(seed=seed), config), seed=seed)
    model = make_model(config, venv)
    if resume is not None:  # its buffer already holds any demonstrations
        restore(model, resume, digest=config_digest(config.to_dict()))
        return venv, model, None
    if config.init_policy is not None:
        init, _ = load_policy_artifact(config.init_policy, device=config.device)
        model.policy.load_state_dict(init.policy.state_dict())
    demos = None
    if config.demo_episodes > 0 and model.replay_buffer is not None:
        demos = add_demonstrations(
            model.replay_buffer,
            config.env,
            controller=config.demo_controller,
            episodes=config.demo_episodes,
            seed=config.seed + DEMO_SEED_OFFSET,
            safety=config.safety if config.safety_layer else None,
        )
        demos["warm_start"] = warm_start(
            model,
            rows=model.replay_buffer.size(),
            steps=config.warm_start_steps,
            batch_size=config.batch_size,
            seed=config.seed,
        )
    return venv, model, demos


BEST_DIR = "best"
"""Subdirectory of ``out_dir`` holding the artifact of the best periodic evaluation so far."""


def keep_evaluation(model: SAC, config: TrainConfig, rows: list[dict[str, float]], improved: bool) -> None:
    """After each periodic evaluation: ``eval_curve.json`` and, when it improved, the
    ``best`` artifact (its evaluation row in ``metrics``), so a run stopped at any point
    leaves its curve and its best policy."""
    out = Path(config.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "eval_curve.json").write_text(json.dumps(rows))
    if improved:
        save_policy_artifact(
            model,
            out / BEST_DIR,
            train_config=config.to_dict(),
            env_config=config.env.to_dict(),
            metrics={"periodic_eval": rows[-1]},
            seed=config.seed,
            deployment=config.deployment(),
        )


def build_callbacks(config: TrainConfig, user: BaseCallback | None, resume: Checkpoint | None = None) -> RunCallbacks:
    """Monitor -> curriculum, EveryNTimesteps -> evaluation -> early stop, checkpoints."""
    final_tol = config.env.tolerance
    curriculum = None
    if config.curriculum:
        curriculum = ToleranceCurriculum(
            start=config.curriculum_start_tolerance if resume is None else resume.tolerance,
            final=final_tol,
            factor=config.curriculum_factor,
            threshold=config.curriculum_threshold,
            metric=config.curriculum_metric,
        )
    monitor = TeamEpisodeMonitor(config.success_window, every=config.report_every, callback=curriculum)
    updates = UpdateCounter(learning_starts=config.learning_starts, gradient_steps=config.gradient_steps)
    run = RunCallbacks(all=[monitor, updates], monitor=monitor, updates=updates)
    if config.eval_every > 0:
        if config.target_success_rate is not None:
            run.stopper = StopOnTeamSuccess(target=config.target_success_rate, max_collision=config.max_collision_rate)
        # Judged on the compact layout even when training draws random ones (the headline).
        eval_cfg = config.env.with_(seed=None, layout_randomisation=False)
        after_eval: list[BaseCallback] = [KeepBestEvaluation(lambda m, r, b: keep_evaluation(m, config, r, b))]
        if run.stopper is not None:
            after_eval.append(run.stopper)
        run.evaluator = TeamEvalCallback(
            lambda: deployed_env(eval_cfg, config),
            episodes=config.eval_episodes,
            seed=config.eval_seed,
            callback_after_eval=CallbackList(after_eval),
        )
        run.all.append(EveryNTimesteps(config.eval_every, run.evaluator))
    if config.checkpoint_every > 0:
        run.all.append(
            ResumableCheckpoints(
                Path(config.out_dir) / CHECKPOINT_DIR,
                every=config.checkpoint_every,
                digest=config_digest(config.to_dict()),
                episodes=0 if resume is None else resume.episodes,
            )
        )
    if isinstance(user, ProgressCallback):
        user.read_from(monitor, run.evaluator)
    if user is not None:
        run.all.append(user)
    return run


def learn(model: SAC, config: TrainConfig, callbacks: RunCallbacks) -> float:
    """Algorithm 2's loop up to ``total_timesteps`` (counting a resumed run's earlier
    transitions); returns the wall-clock seconds it took."""
    t0 = time.perf_counter()
    done = int(model.num_timesteps)
    model.learn(
        total_timesteps=max(0, config.total_timesteps - done),
        callback=CallbackList(callbacks.all),
        tb_log_name="sac",
        reset_num_timesteps=done == 0,
        progress_bar=False,
    )
    return time.perf_counter() - t0


def summarise(
    model: SAC,
    run: RunCallbacks,
    *,
    wall: float,
    user: BaseCallback | None,
    demos: dict[str, Any] | None,
    resumed_from: int | None = None,
) -> TrainResult:
    """The run's figures, read from the callbacks that measured them (rates per second
    over this run's own transitions)."""
    last = run.evaluator.last_report if run.evaluator is not None else None
    reached_at = run.stopper.reached_at if run.stopper is not None else None
    steps = int(model.num_timesteps)
    ran = steps - (resumed_from or 0)
    buffer = model.replay_buffer
    return TrainResult(
        artifact_path=Path(),
        timesteps=steps,
        wall_time_s=wall,
        stopped_early=reached_at is not None,
        cancelled=isinstance(user, ProgressCallback) and user.cancelled,
        final_tolerance=run.monitor.tolerance,
        success_rate=run.monitor.success_rate,
        collision_rate=run.monitor.collision_rate,
        updates_per_s=run.updates.updates / wall if wall > 0 else 0.0,
        transitions_per_s=ran / wall if wall > 0 else 0.0,
        target_reached_at=reached_at,
        eval_success_rate=None if last is None else last.success_rate,
        eval_collision_rate=None if last is None else last.collision_rate,
        curve=run.monitor.rows,
        eval_curve=run.evaluator.rows if run.evaluator is not None else [],
        demonstrations=demos,
        stored_transitions=None if buffer is None else buffer.size() * buffer.n_envs,
        resumed_from=resumed_from,
    )


def package(model: SAC, config: TrainConfig, result: TrainResult) -> TrainResult:
    """Write the artifact, ``curve.json`` and the learning-curve PNG into ``out_dir``."""
    out = Path(config.out_dir)
    metrics = {k: v for k, v in result.to_dict().items() if k not in ("curve", "eval_curve", "artifact_path")}
    result.artifact_path = save_policy_artifact(
        model,
        out,
        train_config=config.to_dict(),
        env_config=config.env.to_dict(),
        metrics=metrics,
        seed=config.seed,
        deployment=config.deployment(),
    )
    if result.curve:
        (out / "curve.json").write_text(json.dumps({"train": result.curve, "eval": result.eval_curve}))
        n = config.env.n_arms
        result.curve_png = plot_learning_curves(
            {f"{n} arms (train, stochastic)": result.curve, f"{n} arms (eval)": result.eval_curve},
            out / "learning_curve.png",
            title=str(out.name),
        )
    return result


def train(
    config: TrainConfig, *, callback: BaseCallback | None = None, resume: Checkpoint | None = None
) -> TrainResult:
    """Train one shared policy for ``config.env.n_arms`` agents; write the artifact.

    With ``resume`` (a checkpoint an earlier run of this configuration wrote) training
    continues from its state and transition count up to ``total_timesteps``."""
    venv, model, demos = build(config, resume)
    run = build_callbacks(config, callback, resume)
    try:
        wall = learn(model, config, run)
        resumed_from = None if resume is None else resume.timesteps
        result = summarise(model, run, wall=wall, user=callback, demos=demos, resumed_from=resumed_from)
        return package(model, config, result)
    finally:
        if run.evaluator is not None:
            run.evaluator.close()
        venv.close()
