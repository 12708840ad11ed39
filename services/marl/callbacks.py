"""Training callbacks in SB3's parent/child pattern; data flows through ``self.parent``.

* :class:`TeamEpisodeMonitor` (parent) records every team episode and, after each one,
  runs its child :class:`ToleranceCurriculum`, which reads the parent's rolling success.
* :class:`TeamEvalCallback` (parent, throttled by SB3's ``EveryNTimesteps``) runs the
  deterministic evaluation and then its child :class:`StopOnTeamSuccess`, which reads
  the parent's last report, like SB3's ``EvalCallback`` -> ``StopTrainingOnRewardThreshold``,
  and :class:`KeepBestEvaluation`, which keeps the curve and the best policy on disk.
* :class:`ProgressCallback` (``report(progress) -> bool``; False cancels cleanly) is
  handed the monitor and the evaluator to read from, never shared mutable state.
* :class:`UpdateCounter` counts gradient steps from the rollout boundaries (SB3 runs one
  update phase after each rollout once ``learning_starts`` has passed).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, EventCallback

if TYPE_CHECKING:
    from services.marl.config import CurriculumMetric
    from services.marl.evaluate import EvalReport
    from services.sim.env import MultiUR5Env

ReportFn = Callable[[dict[str, Any]], bool]


@dataclass(frozen=True)
class TeamEpisode:
    """One finished training episode (stochastic actions, curriculum tolerance)."""

    timesteps: int
    success: bool
    collision: bool
    reach: float
    tolerance: float


class TeamEpisodeMonitor(EventCallback):
    """Records team episodes (all slots end together); runs its child after each one.

    Rolling rates cover the last ``window`` episodes at the *current* tolerance, so a
    curriculum step starts a fresh window without anyone clearing shared state.
    """

    def __init__(self, window: int, *, every: int, callback: BaseCallback | None = None) -> None:
        super().__init__(callback)
        self.window = window
        self.every = max(1, every)
        self.episodes: list[TeamEpisode] = []
        self.rows: list[dict[str, float]] = []
        self._t0, self._c0 = time.perf_counter(), time.process_time()
        self._last_row = 0

    def _on_training_start(self) -> None:
        self._t0, self._c0 = time.perf_counter(), time.process_time()
        super()._on_training_start()

    @property
    def tolerance(self) -> float:
        return float(self.training_env.get_attr("tolerance", [0])[0])

    def _recent(self) -> list[TeamEpisode]:
        tol = self.tolerance
        current = [e for e in self.episodes[-4 * self.window :] if e.tolerance == tol]
        return current[-self.window :]

    @property
    def full(self) -> bool:
        return len(self._recent()) >= self.window

    @property
    def success_rate(self) -> float:
        recent = self._recent()
        return float(np.mean([e.success for e in recent])) if recent else 0.0

    @property
    def collision_rate(self) -> float:
        recent = self._recent()
        return float(np.mean([e.collision for e in recent])) if recent else 0.0

    @property
    def reach_rate(self) -> float:
        recent = self._recent()
        return float(np.mean([e.reach for e in recent])) if recent else 0.0

    def _on_step(self) -> bool:
        keep_going = True
        if bool(self.locals["dones"][0]):
            infos = self.locals["infos"]
            self.episodes.append(
                TeamEpisode(
                    timesteps=self.num_timesteps,
                    success=bool(infos[0].get("team_success", False)),
                    collision=bool(infos[0].get("team_collision", False)),
                    reach=float(np.mean([bool(i.get("reached", False)) for i in infos])),
                    tolerance=self.tolerance,
                )
            )
            self.logger.record("rollout/team_success_rate", self.success_rate)
            self.logger.record("rollout/team_collision_rate", self.collision_rate)
            self.logger.record("rollout/tolerance", self.tolerance)
            keep_going = self._on_event()
        if self.num_timesteps - self._last_row >= self.every:
            self._last_row = self.num_timesteps
            self.rows.append(self.snapshot())
        return keep_going

    def snapshot(self) -> dict[str, float]:
        return {
            "timesteps": float(self.num_timesteps),
            "wall_s": time.perf_counter() - self._t0,
            "cpu_s": time.process_time() - self._c0,
            "success_rate": self.success_rate,
            "collision_rate": self.collision_rate,
            "reach_rate": self.reach_rate,
            "tolerance": self.tolerance,
            "episodes": float(len(self.episodes)),
        }


class ToleranceCurriculum(BaseCallback):
    """Child of :class:`TeamEpisodeMonitor`: shrinks the reach tolerance (10 -> 2 cm)
    by ``factor`` whenever the parent's rolling ``metric`` (team success or per-arm
    reach) reaches ``threshold``."""

    parent: TeamEpisodeMonitor

    def __init__(
        self, *, start: float, final: float, factor: float, threshold: float, metric: CurriculumMetric
    ) -> None:
        super().__init__()
        self.metric = metric
        self.final = final
        self.factor = factor
        self.threshold = threshold
        self.tolerance = max(start, final)
        self.history: list[tuple[int, float]] = []

    def _on_training_start(self) -> None:
        self._set(self.tolerance)

    def _set(self, tolerance: float) -> None:
        self.tolerance = tolerance
        self.training_env.env_method("set_tolerance", tolerance)
        self.history.append((self.num_timesteps, tolerance))

    def _on_step(self) -> bool:
        if self.tolerance > self.final and self.parent.full:
            rate = self.parent.success_rate if self.metric == "success" else self.parent.reach_rate
            if rate >= self.threshold:
                shrunk = max(self.final, self.tolerance * self.factor)
                self._set(self.final if shrunk < self.final * 1.05 else shrunk)
        return True


class TeamEvalCallback(EventCallback):
    """Deterministic evaluation on fixed seeded episodes at the final tolerance.

    Training success is stochastic and at the curriculum tolerance; this is the number
    that matters. Wrap it in ``EveryNTimesteps`` to throttle it; after each evaluation it
    runs ``callback_after_eval`` (e.g. :class:`StopOnTeamSuccess`).
    """

    def __init__(
        self,
        make_env: Callable[[], MultiUR5Env],
        *,
        episodes: int,
        seed: int,
        callback_after_eval: BaseCallback | None = None,
    ) -> None:
        super().__init__(callback_after_eval)
        self.make_env = make_env
        self.episodes = episodes
        self.seed = seed
        self.rows: list[dict[str, float]] = []
        self.last_report: EvalReport | None = None
        self._env: MultiUR5Env | None = None
        self._t0, self._c0 = time.perf_counter(), time.process_time()

    def _on_training_start(self) -> None:
        self._t0, self._c0 = time.perf_counter(), time.process_time()
        super()._on_training_start()

    def _on_step(self) -> bool:
        from services.marl.evaluate import PolicyController, run_episodes

        if self._env is None:
            self._env = self.make_env()
        ctrl = PolicyController(self.model, self._env.possible_agents)
        report = run_episodes(self._env, ctrl, episodes=self.episodes, seed=self.seed)
        self.last_report = report
        self.logger.record("eval/success_rate", report.success_rate)
        self.logger.record("eval/collision_rate", report.collision_rate)
        self.logger.record("eval/reach_rate", report.mean_reach_rate)
        self.rows.append(
            {
                "timesteps": float(self.num_timesteps),
                "wall_s": time.perf_counter() - self._t0,
                "cpu_s": time.process_time() - self._c0,
                "success_rate": report.success_rate,
                "collision_rate": report.collision_rate,
                "reach_rate": report.mean_reach_rate,
                "success_rate_5cm": report.success_rate_5cm,
                "tolerance": report.tolerance,
            }
        )
        return self._on_event()

    def close(self) -> None:
        """Close the evaluation env (SB3 does not pass ``on_training_end`` to children)."""
        if self._env is not None:
            self._env.close()
            self._env = None


class StopOnTeamSuccess(BaseCallback):
    """Child of :class:`TeamEvalCallback`: stops once the parent's last evaluation has
    success at least ``target`` and collisions at most ``max_collision``."""

    parent: TeamEvalCallback

    def __init__(self, *, target: float, max_collision: float) -> None:
        super().__init__()
        self.target = target
        self.max_collision = max_collision
        self.reached_at: int | None = None

    def _on_step(self) -> bool:
        report = self.parent.last_report
        if report is None:
            return True
        if report.success_rate >= self.target and report.collision_rate <= self.max_collision:
            self.reached_at = self.num_timesteps
            return False
        return True


class KeepBestEvaluation(BaseCallback):
    """Child of :class:`TeamEvalCallback`: after each evaluation calls ``on_eval(model,
    rows, improved)``, with ``improved`` true when the last evaluation beat every earlier one on
    success minus collisions. The run writes its curve and, when improved, a ``best``
    artifact from it, so a run stopped at any time leaves its curve and best policy."""

    parent: TeamEvalCallback

    def __init__(self, on_eval: Callable[[Any, list[dict[str, float]], bool], None]) -> None:
        super().__init__()
        self.on_eval = on_eval
        self.best_score = -np.inf

    def _on_step(self) -> bool:
        row = self.parent.rows[-1]
        score = row["success_rate"] - row["collision_rate"]
        improved = score > self.best_score
        self.best_score = max(self.best_score, score)
        self.on_eval(self.model, self.parent.rows, improved)
        return True


class UpdateCounter(BaseCallback):
    """Gradient steps done so far: one update phase per rollout after ``learning_starts``."""

    def __init__(self, *, learning_starts: int, gradient_steps: int) -> None:
        super().__init__()
        self.learning_starts = learning_starts
        self.gradient_steps = gradient_steps
        self.updates = 0

    def _on_rollout_end(self) -> None:
        if self.num_timesteps > self.learning_starts:
            self.updates += self.gradient_steps

    def _on_step(self) -> bool:
        return True


class ProgressCallback(BaseCallback):
    """Calls ``report(progress)`` every ``every`` transitions; False cancels training.

    ``progress`` holds ``timesteps``, ``total_timesteps``, ``fraction``, ``elapsed_s``,
    ``eta_s``, ``episodes``, ``success_rate``, ``collision_rate``, ``tolerance`` and the
    last periodic evaluation's ``eval_success_rate`` / ``eval_collision_rate``.
    The worker hands this to Celery; the CLI drives a progress bar with it.
    """

    def __init__(self, report: ReportFn, *, total_timesteps: int | None = None, every: int = 2_000) -> None:
        super().__init__()
        self.report = report
        self.total = total_timesteps
        self.every = max(1, every)
        self.cancelled = False
        self.monitor: TeamEpisodeMonitor | None = None
        self.evaluator: TeamEvalCallback | None = None
        self._t0 = time.perf_counter()
        self._last = 0
        self._start = 0

    def read_from(self, monitor: TeamEpisodeMonitor | None, evaluator: TeamEvalCallback | None) -> None:
        """Where the statistics come from (``train()`` passes its callbacks)."""
        self.monitor = monitor
        self.evaluator = evaluator

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()
        self._last = self._start = self.num_timesteps  # a resumed run starts past 0
        if self.total is None:
            self.total = int(self.locals.get("total_timesteps", 0)) or None

    def progress(self) -> dict[str, Any]:
        elapsed = time.perf_counter() - self._t0
        total = self.total or max(self.num_timesteps, 1)
        frac = min(1.0, self.num_timesteps / total)
        ran = self.num_timesteps - self._start
        eta = elapsed / ran * max(0, total - self.num_timesteps) if ran > 0 else float("inf")
        mon = self.monitor
        last = self.evaluator.last_report if self.evaluator is not None else None
        return {
            "timesteps": int(self.num_timesteps),
            "total_timesteps": int(total),
            "fraction": frac,
            "elapsed_s": elapsed,
            "eta_s": eta,
            "episodes": len(mon.episodes) if mon else 0,
            "success_rate": mon.success_rate if mon else 0.0,
            "collision_rate": mon.collision_rate if mon else 0.0,
            "tolerance": mon.tolerance if mon else float("nan"),
            "eval_success_rate": None if last is None else last.success_rate,
            "eval_collision_rate": None if last is None else last.collision_rate,
        }

    def _on_step(self) -> bool:
        if self.num_timesteps - self._last < self.every:
            return True
        self._last = self.num_timesteps
        if not self.report(self.progress()):
            self.cancelled = True
            return False
        return True
