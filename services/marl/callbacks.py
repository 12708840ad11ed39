"""Training callbacks: episode statistics, curriculum, early stop, progress and cancel.

Written as SB3 ``BaseCallback`` subclasses: returning False from ``_on_step`` stops
``learn()`` cleanly, which is how a cancelled job (or an early success) ends.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

ReportFn = Callable[[dict[str, Any]], bool]


class EpisodeStats:
    """Rolling team-episode statistics shared by the callbacks below."""

    def __init__(self, window: int = 50) -> None:
        self.success: deque[bool] = deque(maxlen=window)
        self.collision: deque[bool] = deque(maxlen=window)
        self.reach: deque[float] = deque(maxlen=window)
        self.episodes = 0
        self.tolerance = float("nan")
        self.window = window
        self.eval_success: float | None = None
        """Deterministic success at the final tolerance from the last periodic eval."""
        self.eval_collision: float | None = None

    def record(self, infos: list[dict[str, Any]]) -> None:
        self.episodes += 1
        self.success.append(bool(infos[0].get("team_success", False)))
        self.collision.append(bool(infos[0].get("team_collision", False)))
        self.reach.append(float(np.mean([bool(i.get("reached", False)) for i in infos])))

    def clear(self) -> None:
        self.success.clear()
        self.collision.clear()
        self.reach.clear()

    @property
    def full(self) -> bool:
        return len(self.success) >= self.window

    @property
    def success_rate(self) -> float:
        return float(np.mean(self.success)) if self.success else 0.0

    @property
    def collision_rate(self) -> float:
        return float(np.mean(self.collision)) if self.collision else 0.0

    @property
    def reach_rate(self) -> float:
        return float(np.mean(self.reach)) if self.reach else 0.0


class StatsCallback(BaseCallback):
    """Feeds :class:`EpisodeStats` from the VecEnv infos (all slots end together)."""

    def __init__(self, stats: EpisodeStats) -> None:
        super().__init__()
        self.stats = stats

    def _on_step(self) -> bool:
        dones = self.locals["dones"]
        if bool(dones[0]):
            self.stats.record(self.locals["infos"])
            self.logger.record("rollout/team_success_rate", self.stats.success_rate)
            self.logger.record("rollout/team_collision_rate", self.stats.collision_rate)
            self.logger.record("rollout/tolerance", self.stats.tolerance)
        return True


class CurriculumCallback(BaseCallback):
    """Shrinks the reach tolerance (e.g. 10 cm -> 2 cm) once the team succeeds often."""

    def __init__(self, stats: EpisodeStats, *, start: float, final: float, factor: float, threshold: float) -> None:
        super().__init__()
        self.stats = stats
        self.final = final
        self.factor = factor
        self.threshold = threshold
        self.tolerance = max(start, final)
        self.stats.tolerance = self.tolerance
        self.history: list[tuple[int, float]] = []

    def _on_training_start(self) -> None:
        self.training_env.env_method("set_tolerance", self.tolerance)
        self.history.append((self.num_timesteps, self.tolerance))

    def _on_step(self) -> bool:
        train_ok = self.stats.full and self.stats.success_rate >= self.threshold
        eval_ok = (self.stats.eval_success or 0.0) >= self.threshold
        if self.tolerance > self.final and (train_ok or eval_ok):
            self.tolerance = max(self.final, self.tolerance * self.factor)
            if self.tolerance < self.final * 1.05:
                self.tolerance = self.final
            self.training_env.env_method("set_tolerance", self.tolerance)
            self.stats.tolerance = self.tolerance
            self.stats.clear()
            self.history.append((self.num_timesteps, self.tolerance))
        return True


class EarlyStopCallback(BaseCallback):
    """Stops once success at the final tolerance reaches the target.

    With periodic deterministic evaluation, that evaluation decides (success at the
    final tolerance and collision rate at most ``max_collision``); otherwise the rolling
    training success once the curriculum has reached the final tolerance.
    """

    def __init__(
        self,
        stats: EpisodeStats,
        *,
        target: float,
        final_tolerance: float,
        max_collision: float = 1.0,
        use_eval: bool = False,
    ) -> None:
        super().__init__()
        self.stats = stats
        self.target = target
        self.final_tolerance = final_tolerance
        self.max_collision = max_collision
        self.use_eval = use_eval
        self.reached_at: int | None = None

    def _on_step(self) -> bool:
        if self.use_eval:
            ok = (
                self.stats.eval_success is not None
                and self.stats.eval_success >= self.target
                and (self.stats.eval_collision or 0.0) <= self.max_collision
            )
            if ok:
                self.reached_at = self.num_timesteps
                return False
            return True
        at_final = self.stats.tolerance <= self.final_tolerance * 1.0001 or np.isnan(self.stats.tolerance)
        if at_final and self.stats.full and self.stats.success_rate >= self.target:
            self.reached_at = self.num_timesteps
            return False
        return True


class CurveCallback(BaseCallback):
    """Appends ``(timesteps, wall, success, collision, tolerance)`` rows for the plots."""

    def __init__(self, stats: EpisodeStats, every: int) -> None:
        super().__init__()
        self.stats = stats
        self.every = max(1, every)
        self.rows: list[dict[str, float]] = []
        self._t0 = time.perf_counter()
        self._last = 0

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()

    def _on_step(self) -> bool:
        if self.num_timesteps - self._last >= self.every:
            self._last = self.num_timesteps
            self.rows.append(
                {
                    "timesteps": float(self.num_timesteps),
                    "wall_s": time.perf_counter() - self._t0,
                    "success_rate": self.stats.success_rate,
                    "collision_rate": self.stats.collision_rate,
                    "reach_rate": self.stats.reach_rate,
                    "tolerance": self.stats.tolerance,
                    "episodes": float(self.stats.episodes),
                    "eval_success_rate": _nan(self.stats.eval_success),
                    "eval_collision_rate": _nan(self.stats.eval_collision),
                }
            )
        return True


class ProgressCallback(BaseCallback):
    """Calls ``report(progress)`` every ``every`` transitions; False cancels training.

    ``progress`` holds ``timesteps``, ``total_timesteps``, ``fraction``, ``elapsed_s``,
    ``eta_s``, ``episodes``, ``success_rate``, ``collision_rate`` and ``tolerance``.
    The worker hands this to Celery; the CLI drives a progress bar with it.
    """

    def __init__(
        self,
        report: ReportFn,
        *,
        total_timesteps: int | None = None,
        every: int = 2_000,
        stats: EpisodeStats | None = None,
    ) -> None:
        super().__init__()
        self.report = report
        self.total = total_timesteps
        self.every = max(1, every)
        self.stats = stats
        self.cancelled = False
        self._t0 = time.perf_counter()
        self._last = 0

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()
        if self.total is None:
            self.total = int(self.locals.get("total_timesteps", 0)) or None

    def progress(self) -> dict[str, Any]:
        elapsed = time.perf_counter() - self._t0
        total = self.total or max(self.num_timesteps, 1)
        frac = min(1.0, self.num_timesteps / total)
        eta = elapsed / frac * (1.0 - frac) if frac > 0 else float("inf")
        stats = self.stats
        return {
            "timesteps": int(self.num_timesteps),
            "total_timesteps": int(total),
            "fraction": frac,
            "elapsed_s": elapsed,
            "eta_s": eta,
            "episodes": stats.episodes if stats else 0,
            "success_rate": stats.success_rate if stats else 0.0,
            "collision_rate": stats.collision_rate if stats else 0.0,
            "tolerance": stats.tolerance if stats else float("nan"),
            "eval_success_rate": stats.eval_success if stats else None,
            "eval_collision_rate": stats.eval_collision if stats else None,
        }

    def _on_step(self) -> bool:
        if self.num_timesteps - self._last < self.every:
            return True
        self._last = self.num_timesteps
        if not self.report(self.progress()):
            self.cancelled = True
            return False
        return True


def _nan(value: float | None) -> float:
    return float("nan") if value is None else float(value)


class PeriodicEvalCallback(BaseCallback):
    """Deterministic evaluation on fixed seeded episodes at the final tolerance.

    Training success is measured with stochastic actions at the curriculum tolerance;
    this is the number that matters, so it drives early stopping and the curves.
    """

    def __init__(
        self,
        stats: EpisodeStats,
        make_env: Callable[[], Any],
        *,
        every: int,
        episodes: int,
        seed: int,
    ) -> None:
        super().__init__()
        self.stats = stats
        self.make_env = make_env
        self.every = max(1, every)
        self.episodes = episodes
        self.seed = seed
        self.rows: list[dict[str, float]] = []
        self._env: Any = None
        self._last = 0
        self._t0 = time.perf_counter()

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()

    def _on_step(self) -> bool:
        if self.num_timesteps - self._last < self.every:
            return True
        self._last = self.num_timesteps
        from services.marl.evaluate import PolicyController, run_episodes

        if self._env is None:
            self._env = self.make_env()
        ctrl = PolicyController(self.model, self._env.possible_agents)
        report = run_episodes(self._env, ctrl, episodes=self.episodes, seed=self.seed)
        self.stats.eval_success = report.success_rate
        self.stats.eval_collision = report.collision_rate
        self.logger.record("eval/success_rate", report.success_rate)
        self.logger.record("eval/collision_rate", report.collision_rate)
        self.logger.record("eval/reach_rate", report.mean_reach_rate)
        self.rows.append(
            {
                "timesteps": float(self.num_timesteps),
                "wall_s": time.perf_counter() - self._t0,
                "success_rate": report.success_rate,
                "collision_rate": report.collision_rate,
                "reach_rate": report.mean_reach_rate,
                "success_rate_5cm": report.success_rate_5cm,
                "tolerance": report.tolerance,
            }
        )
        return True
