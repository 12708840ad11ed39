"""Deterministic evaluation of a shared policy (or a baseline) on seeded episodes.

Evaluation episodes are seeded ``seed, seed+1, ...`` (``EvalConfig.seed``), far
from the training seed (the training env draws every episode from one stream seeded
with the training seed and is never re-seeded), so targets are never training ones.
The same policy serves any N (the paper's *flexibility* property): its observation
has a fixed size whatever the number of arms.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from services.marl.artifact import load_policy_artifact
from services.marl.config import EvalConfig, SafetyConfig
from services.marl.safety import deployed_safety, install_safety_layer
from services.sim.config import EnvConfig
from services.sim.env import MultiUR5Env
from services.sim.scene import LayoutSpec
from services.sim.targets import DIFFICULTIES

log = logging.getLogger(__name__)
Obs = dict[str, NDArray[Any]]
Actions = dict[str, NDArray[np.float64]]


class Controller(Protocol):
    def reset(self) -> None: ...

    def __call__(self, obs: Obs) -> Actions: ...


@dataclass
class EvalReport:
    """Metrics over ``episodes`` seeded episodes (rates in [0, 1])."""

    n_arms: int
    episodes: int
    seed: int
    tolerance: float
    success_rate: float
    """Episodes in which every arm reached and held its target (within tolerance)."""
    collision_rate: float
    """Episodes with any contact between arms or with the table/obstacles."""
    per_arm_reach_rate: list[float]
    """Per arm: fraction of episodes ending with the flange within tolerance."""
    mean_reach_rate: float
    mean_steps_to_reach: float | None
    """Mean control steps until an arm first came within tolerance (arms that did)."""
    mean_time_to_reach_s: float | None
    success_rate_5cm: float
    """Every arm within 5 cm at the episode's end (panda-gym / Fetch threshold)."""
    per_arm_reach_rate_5cm: list[float]
    mean_final_distance: float
    mean_episode_steps: float
    wall_time_s: float
    layout: str = "compact"
    controller: str = "policy"
    mean_success_time_s: float | None = None
    """Mean episode duration (s) of the successful episodes: time until the team holds."""
    by_difficulty: dict[str, dict[str, float]] = field(default_factory=dict)
    """Per grade (easy / medium / hard): episodes, success and collision rates."""
    env_config: dict[str, Any] = field(default_factory=dict)
    """The whole resolved environment configuration (action mode, distribution, ...)."""
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def run_episodes(
    env: MultiUR5Env,
    controller: Controller,
    *,
    episodes: int,
    seed: int,
    layout_name: str = "compact",
    controller_name: str = "policy",
    on_episode_end: Callable[[int, MultiUR5Env], None] | None = None,
    on_step: Callable[[int, MultiUR5Env], None] | None = None,
) -> EvalReport:
    """Run ``episodes`` episodes with seeds ``seed + k``; aggregate the metrics.
    ``on_step(k, env)`` runs after every control step (e.g. to render the episode)."""
    n = env.n
    reach = np.zeros((episodes, n), dtype=bool)
    reach5 = np.zeros((episodes, n), dtype=bool)
    success = np.zeros(episodes, dtype=bool)
    collision = np.zeros(episodes, dtype=bool)
    first_steps: list[int] = []
    final_dist: list[float] = []
    lengths: list[int] = []
    grades: list[str] = []
    t0 = time.perf_counter()
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        grades.append(env.difficulty())
        controller.reset()
        info: dict[str, dict[str, Any]] = {}
        while env.agents:
            obs, _, _, _, info = env.step(controller(obs))
            if any(v["collision"] for v in info.values()):
                collision[k] = True
            if on_step is not None:
                on_step(k, env)
        for i, agent in enumerate(env.possible_agents):
            item = info[agent]
            reach[k, i] = item["distance"] < env.tolerance
            reach5[k, i] = item["distance"] < 0.05
            final_dist.append(item["distance"])
            if item["first_reach_step"] >= 0:
                first_steps.append(item["first_reach_step"])
        success[k] = bool(info[env.possible_agents[0]]["team_success"])
        lengths.append(int(info[env.possible_agents[0]]["step"]))
        if on_episode_end is not None:
            on_episode_end(k, env)
    steps = float(np.mean(first_steps)) if first_steps else None
    hz = env.config.control_hz
    won = [n_steps for n_steps, ok in zip(lengths, success, strict=True) if ok]
    by_grade: dict[str, dict[str, float]] = {}
    for grade in DIFFICULTIES:
        mask = np.array([g == grade for g in grades])
        if mask.any():
            by_grade[grade] = {
                "episodes": float(mask.sum()),
                "success_rate": float(success[mask].mean()),
                "collision_rate": float(collision[mask].mean()),
            }
    return EvalReport(
        n_arms=n,
        episodes=episodes,
        seed=seed,
        tolerance=env.tolerance,
        success_rate=float(success.mean()),
        collision_rate=float(collision.mean()),
        per_arm_reach_rate=[float(v) for v in reach.mean(axis=0)],
        mean_reach_rate=float(reach.mean()),
        mean_steps_to_reach=steps,
        mean_time_to_reach_s=None if steps is None else steps / hz,
        success_rate_5cm=float(reach5.all(axis=1).mean()),
        per_arm_reach_rate_5cm=[float(v) for v in reach5.mean(axis=0)],
        mean_final_distance=float(np.mean(final_dist)),
        mean_episode_steps=float(np.mean(lengths)),
        wall_time_s=time.perf_counter() - t0,
        layout=layout_name,
        controller=controller_name,
        mean_success_time_s=float(np.mean(won)) / hz if won else None,
        by_difficulty=by_grade,
        env_config=env.config.to_dict(),
    )


class PolicyController:
    """Deterministic shared policy: one batched forward pass for all agents."""

    def __init__(self, model: Any, agents: list[str], *, deterministic: bool = True) -> None:
        self.model = model
        self.agents = agents
        self.deterministic = deterministic

    def reset(self) -> None:
        return None

    def __call__(self, obs: Obs) -> Actions:
        live = [a for a in self.agents if a in obs]
        batch = np.stack([obs[a] for a in live])
        actions = self._act(batch) if self.deterministic else self.model.predict(batch)[0]
        return {a: np.asarray(actions[i], dtype=np.float64) for i, a in enumerate(live)}

    def _act(self, batch: NDArray[np.float64]) -> NDArray[np.float32]:
        """The deterministic action, as ``model.predict`` gives it (the squashed actor mean,
        rescaled to the action space), without its per-call checks and conversions: a
        third of a decision's CPU time (docs/marl.md, decision time)."""
        import torch

        policy = self.model.policy
        with torch.inference_mode():
            mean = policy.actor(torch.as_tensor(batch, dtype=torch.float32), deterministic=True)
        return np.asarray(policy.unscale_action(mean.numpy()))


def eval_env_config(
    meta_env: dict[str, Any],
    *,
    n_arms: int,
    layout: LayoutSpec | None,
    tolerance: float | None,
    overrides: dict[str, Any] | None = None,
) -> EnvConfig:
    base = EnvConfig.from_dict(meta_env)
    # A policy trained on randomised layouts is judged on the layout asked for (compact
    # unless ``layout`` is given), not on fresh random draws.
    cfg = base.with_(n_arms=n_arms, layout=layout, seed=None, layout_randomisation=False)
    if tolerance is not None:
        cfg = cfg.with_(tolerance=tolerance)
    if overrides:
        cfg = cfg.with_(**overrides)
    return cfg


def use_eval_threads(threads: int | None = None) -> None:
    """Run torch on ``threads`` (``None``: ``EvalConfig.torch_threads``) for an evaluation:
    ``ikg marl eval``, the worker's evaluation after training, the benchmarks."""
    import torch

    torch.set_num_threads(EvalConfig().torch_threads if threads is None else threads)


def evaluate(
    policy_path: Path,
    *,
    n_arms: int | None = None,
    episodes: int | None = None,
    seed: int | None = None,
    layout: LayoutSpec | None = None,
    layout_name: str | None = None,
    tolerance: float | None = None,
    deterministic: bool = True,
    env_overrides: dict[str, Any] | None = None,
    render_png: Path | None = None,
    safety: SafetyConfig | None | Literal["artifact"] = "artifact",
    torch_threads: int | None = None,
    render_gif: Path | None = None,
) -> EvalReport:
    """Evaluate a saved policy artifact on ``n_arms`` arms without retraining.

    ``None`` means: the artifact's arm count, ``EvalConfig``'s episodes, seed and torch
    threads. ``render_png`` gets the last episode's final poses, ``render_gif`` the whole
    last episode. ``safety``: the safety layer to run under; ``"artifact"`` (default)
    applies the one the artifact records as its deployment, ``None`` runs without one.
    """
    defaults = EvalConfig()
    use_eval_threads(torch_threads)
    episodes = defaults.episodes if episodes is None else episodes
    seed = defaults.seed if seed is None else seed
    model, meta = load_policy_artifact(policy_path)
    cfg = eval_env_config(
        meta["env_config"],
        n_arms=int(meta["env_config"]["n_arms"]) if n_arms is None else n_arms,
        layout=layout,
        tolerance=tolerance,
        overrides=env_overrides,
    )
    env = MultiUR5Env(cfg)
    layer = install_safety_layer(env, deployed_safety(meta) if safety == "artifact" else safety)
    controller = PolicyController(model, env.possible_agents, deterministic=deterministic)
    hook = None
    if render_png is not None:
        hook = _render_last(episodes, Path(render_png))
    gif = LastEpisodeGif(episodes, Path(render_gif)) if render_gif is not None else None
    report = run_episodes(
        env,
        controller,
        episodes=episodes,
        seed=seed,
        layout_name=layout_name or ("compact" if layout is None else "custom"),
        controller_name=f"policy:{Path(policy_path).name}",
        on_episode_end=gif.on_episode_end if gif is not None else hook,
        on_step=gif.on_step if gif is not None else None,
    )
    if render_png is not None:
        report.extra["render_png"] = str(render_png) if Path(render_png).exists() else None
    if gif is not None:
        report.extra["render_gif"] = None if gif.written is None else str(gif.written)
    report.extra["safety_layer"] = None if layer is None else layer.config.to_dict()
    if layer is not None:
        report.extra["safety_stats"] = layer.stats.summary()
    return report


class LastEpisodeGif:
    """Renders the last of ``episodes`` episodes to an animated GIF, through the
    ``on_step`` / ``on_episode_end`` hooks of :func:`run_episodes`. Without a GL backend it
    records nothing (``written`` stays None) and says why once, in the log."""

    def __init__(self, episodes: int, path: Path) -> None:
        self.last, self.path = episodes - 1, Path(path)
        self.recorder: Any = None
        self.unavailable: str | None = None
        self.written: Path | None = None

    def on_step(self, k: int, env: MultiUR5Env) -> None:
        if k != self.last or self.unavailable is not None:
            return
        if self.recorder is None:
            from services.sim.render import EpisodeRecorder, GLUnavailableError

            try:
                self.recorder = EpisodeRecorder(env.model)
            except GLUnavailableError as exc:
                self.unavailable = str(exc)
                log.warning("no rendered episode: %s", exc)
                return
        self.recorder.capture(env.data)

    def on_episode_end(self, k: int, env: MultiUR5Env) -> None:
        if k == self.last and self.recorder is not None:
            try:
                self.written = self.recorder.write_gif(self.path, control_hz=env.config.control_hz)
            finally:
                self.recorder.close()
                self.recorder = None


def _render_last(episodes: int, path: Path) -> Callable[[int, MultiUR5Env], None]:
    def hook(k: int, env: MultiUR5Env) -> None:
        if k != episodes - 1:
            return
        from services.sim.render import GLUnavailableError, render_env_png

        try:
            render_env_png(env, path)
        except GLUnavailableError:
            pass

    return hook


def baseline_report(
    env: MultiUR5Env,
    kind: str,
    ev: EvalConfig,
    layer: Any = None,
) -> EvalReport:
    """A hand-written controller (``services.marl.baselines``) in the policy's harness, with
    what the safety layer did and, for the references, how they planned."""
    from services.marl.registry import BASELINES, CENTRALISED, PRIVILEGED

    controller = BASELINES[kind](env)
    grades: list[str] = []
    report = run_episodes(
        env,
        controller,
        episodes=ev.episodes,
        seed=ev.seed,
        controller_name=kind,
        on_episode_end=lambda _k, e: grades.append(e.difficulty()),
    )
    report.extra["privileged"] = kind in PRIVILEGED
    report.extra["centralised"] = kind in CENTRALISED
    report.extra["safety_layer"] = None if layer is None else layer.config.to_dict()
    if layer is not None:
        report.extra["safety_stats"] = layer.stats.summary()
    plans = getattr(controller, "plans", None)
    if plans:
        from services.marl.motion.reference import plan_summary

        horizon_s = env.config.horizon / env.config.control_hz
        report.extra["planning"] = plan_summary(plans, grades, horizon_s)
        report.extra["planner_config"] = controller.config.to_dict()
    return report


def machine() -> dict[str, Any]:
    """The CPU a measurement ran on: a CPU-time budget means another number of transitions
    on another CPU."""
    import os
    import platform

    model = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            names = [line.split(":", 1)[1].strip() for line in fh if line.startswith("model name")]
        model = names[0] if names else model
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {"cpu_model": model, "cpus": os.cpu_count(), "load_average": [round(v, 2) for v in load]}


def decision_timing(
    policy_path: Path, *, seed: int, steps: int = 600, safety: SafetyConfig | None = None
) -> dict[str, Any]:
    """Time of one decision for every arm (one batched forward pass of the deployed policy)
    and of the safety layer's check (``safety``, else the deployed one, else the default),
    over ``steps`` control steps of evaluation episodes, in ms (p50 / p95): thread CPU
    time, which a shared machine's load does not inflate, and wall time; ``decision_ms``
    is the two together per step. On ``EvalConfig.torch_threads``, as deployed."""
    use_eval_threads()
    model, meta = load_policy_artifact(policy_path)
    env = MultiUR5Env(
        eval_env_config(meta["env_config"], n_arms=int(meta["env_config"]["n_arms"]), layout=None, tolerance=None)
    )
    layer = install_safety_layer(env, safety or deployed_safety(meta) or SafetyConfig())
    assert layer is not None
    controller = PolicyController(model, env.possible_agents)
    policy: dict[str, list[float]] = {"cpu": [], "wall": []}
    checks: dict[str, list[float]] = {"cpu": [], "wall": []}
    env.action_filter = TimedFilter(layer, checks)
    k = 0
    while len(policy["cpu"]) < steps:
        obs, _ = env.reset(seed=seed + k)
        k += 1
        while env.agents and len(policy["cpu"]) < steps:
            c0, w0 = time.thread_time(), time.perf_counter()
            actions = controller(obs)
            policy["cpu"].append(1e3 * (time.thread_time() - c0))
            policy["wall"].append(1e3 * (time.perf_counter() - w0))
            obs, _, _, _, _ = env.step(actions)

    def pcts(values: dict[str, list[float]]) -> dict[str, float]:
        return {
            f"{clock}_{q}": float(np.percentile(v, int(q[1:]))) for clock, v in values.items() for q in ("p50", "p95")
        }

    both = {clock: list(np.add(policy[clock], checks[clock][: len(policy[clock])])) for clock in policy}
    return {
        "arms": env.n,
        "steps": len(policy["cpu"]),
        "prediction": layer.config.prediction,
        "policy_ms": pcts(policy),
        "safety_layer_ms": pcts(checks),
        "decision_ms": pcts(both),
    }


class TimedFilter:
    """An action filter that records how long the wrapped one takes (ms, thread CPU and wall)."""

    def __init__(
        self, inner: Callable[[NDArray[np.float64]], NDArray[np.float64]], out: dict[str, list[float]]
    ) -> None:
        self.inner, self.out = inner, out

    def __call__(self, act: NDArray[np.float64]) -> NDArray[np.float64]:
        c0, w0 = time.thread_time(), time.perf_counter()
        result = self.inner(act)
        self.out["cpu"].append(1e3 * (time.thread_time() - c0))
        self.out["wall"].append(1e3 * (time.perf_counter() - w0))
        return result
