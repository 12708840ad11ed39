"""The limits a training job must fit before any work is done (OWASP API4).

The spec's own fields are bounded by the ranges of ``EnvConfig`` and ``TrainConfig``
(checked while the request is parsed). These are the operator's caps on what one job
may consume, from the settings: transitions, wall-clock time and replay-buffer memory.
The same check runs on every path that creates a job (``POST /v1/jobs``,
``/v1/configure`` with ``train``), re-enqueues one (the reconciler) and starts one (the
claim), so a job recorded before a cap was lowered cannot run past it either.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import ValidationError

from services.core.settings import Settings
from services.jobs.spec import Budget, TrainingSpec
from services.marl.config import TrainConfig
from services.ontology.violations import Violation, VType


def _too_many_timesteps(where: tuple[str, ...], timesteps: int, settings: Settings) -> Violation:
    message = f"{timesteps} timesteps; at most {settings.job_max_timesteps} (IKG_JOB_MAX_TIMESTEPS)"
    return Violation(where, message, VType.OUT_OF_RANGE)


def stated_budget_violations(budget: Budget, settings: Settings) -> list[Violation]:
    """The operator's caps on what ``budget`` states (the Budget schema's maxima), checked
    wherever a budget is taken, before any work, whether or not a job follows."""
    out: list[Violation] = []
    if budget.timesteps is not None and budget.timesteps > settings.job_max_timesteps:
        out.append(_too_many_timesteps(("budget", "timesteps"), budget.timesteps, settings))
    if budget.wall_clock_s is not None and budget.wall_clock_s > settings.job_max_wall_clock_s:
        out.append(
            Violation(
                ("budget", "wall_clock_s"),
                f"at most {settings.job_max_wall_clock_s:g} s (IKG_JOB_MAX_WALL_CLOCK_S)",
                VType.OUT_OF_RANGE,
            )
        )
    return out


def budget_violations(spec: TrainingSpec, budget: Budget, settings: Settings) -> list[Violation]:
    """Every cap the job exceeds, located in the request (``budget.timesteps``, ...)."""
    out = stated_budget_violations(budget, settings)
    timesteps = budget.timesteps if budget.timesteps is not None else TrainConfig().total_timesteps
    if budget.timesteps is None and timesteps > settings.job_max_timesteps:
        out.append(_too_many_timesteps(("budget",), timesteps, settings))
    # The replay buffer the run allocates (judged at the timesteps cap when past it).
    within = budget if timesteps <= settings.job_max_timesteps else Budget(timesteps=settings.job_max_timesteps)
    config = spec.train_config(out_dir=Path(), seed=0, budget=within, torch_threads=1)
    replay = config.replay_buffer_bytes()
    if replay > settings.job_max_replay_bytes:
        out.append(
            Violation(
                ("spec", "train", "buffer_size"),
                f"a replay buffer of {config.buffer_size} transitions takes {replay / 2**20:.0f} MiB; "
                f"at most {settings.job_max_replay_bytes / 2**20:.0f} MiB (IKG_JOB_MAX_REPLAY_BYTES)",
                VType.OUT_OF_RANGE,
            )
        )
    return out


def wall_clock_limit(budget: Budget, settings: Settings) -> float:
    """Seconds the job may train: its budget, never more than the operator's cap."""
    if budget.wall_clock_s is None:
        return settings.job_max_wall_clock_s
    return min(budget.wall_clock_s, settings.job_max_wall_clock_s)


def stored_job_problems(job: dict[str, Any], settings: Settings) -> list[str]:
    """Why a recorded training job may not run (unreadable spec, caps exceeded); empty if it may.

    Read from the Job node the service wrote; re-checked because the caps may have been
    lowered since, and because a node that fails this was not written by this service."""
    if job.get("kind", "training") != "training":
        return []
    try:
        spec = TrainingSpec.model_validate_json(job.get("spec_json") or "{}")
        budget = Budget.model_validate_json(job.get("budget_json") or "{}")
    except (ValidationError, ValueError) as exc:
        return [f"the recorded spec is not valid: {exc}"[:500]]
    return [v.as_dict()["path"] + ": " + v.message for v in budget_violations(spec, budget, settings)]
