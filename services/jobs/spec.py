"""What a training job trains: a validated environment + training spec and a budget.

The spec is the MARL configuration Algorithm 1 produces (reward weights, observation
radius, action mode, agents and layout as :class:`EnvConfig` fields) plus the few
Algorithm 2 hyper-parameters a caller may tune. Paths (``out_dir``, ``init_policy``)
and process knobs (threads, device) are never accepted from a request: the worker
sets them, so no request can make a worker read or write a file of its choosing.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import fields
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, field_validator

from services.marl.config import TrainConfig
from services.sim.config import EnvConfig

# EnvConfig fields a request may not set: the seed is the job's, `extra` is provenance.
_ENV_EXCLUDED = frozenset({"seed", "extra"})
ENV_FIELDS = frozenset(f.name for f in fields(EnvConfig)) - _ENV_EXCLUDED
TRAIN_FIELDS = frozenset(
    {
        "learning_rate",
        "buffer_size",
        "batch_size",
        "gamma",
        "tau",
        "train_freq",
        "gradient_steps",
        "learning_starts",
        "net_arch",
        "ent_coef",
        "target_entropy",
        "curriculum",
        "curriculum_start_tolerance",
        "curriculum_factor",
        "curriculum_threshold",
        "success_window",
        "target_success_rate",
        "eval_every",
        "eval_episodes",
        "eval_seed",
        "max_collision_rate",
        "checkpoint_every",
        "report_every",
    }
)
_ENV_ADAPTER: TypeAdapter[EnvConfig] = TypeAdapter(EnvConfig)
_TRAIN_ADAPTER: TypeAdapter[TrainConfig] = TypeAdapter(TrainConfig)


class Budget(BaseModel):
    """Bounds on one training run; without any, training stops at the target success
    rate or after ``TrainConfig.total_timesteps``."""

    model_config = ConfigDict(extra="forbid")

    timesteps: int | None = Field(default=None, ge=1, description="Agent transitions to train for at most.")
    wall_clock_s: float | None = Field(default=None, gt=0, description="Seconds of training at most.")


def _check_train_overrides(value: dict[str, Any]) -> dict[str, Any]:
    unknown = sorted(set(value) - TRAIN_FIELDS)
    if unknown:
        raise ValueError(f"unknown or not settable training fields {unknown}")
    _TRAIN_ADAPTER.validate_python(value)
    return value


class TrainingOptions(BaseModel):
    """How to train (not what): Algorithm 2 hyper-parameters and the final evaluation."""

    model_config = ConfigDict(extra="forbid")

    train: dict[str, Any] = Field(
        default_factory=dict,
        description="Algorithm 2 hyper-parameters (learning_rate, batch_size, gamma, tau, eval_every, ...).",
        examples=[{"learning_starts": 200, "batch_size": 64}],
    )
    final_eval_episodes: int = Field(
        default=20, ge=1, le=1_000, description="Deterministic evaluation episodes behind the Policy's success_rate."
    )

    @field_validator("train")
    @classmethod
    def _check_train(cls, value: dict[str, Any]) -> dict[str, Any]:
        return _check_train_overrides(value)


class TrainingSpec(TrainingOptions):
    """Environment (EnvConfig fields) plus the training options (TrainConfig overrides)."""

    env: dict[str, Any] = Field(
        default_factory=dict,
        description="EnvConfig fields (n_arms, action_mode, tolerance, obs_radius, reward weights, layout, ...); "
        "omitted ones keep the trained-and-measured defaults.",
        examples=[{"n_arms": 4, "action_mode": "task"}],
    )

    @field_validator("env")
    @classmethod
    def _check_env(cls, value: dict[str, Any]) -> dict[str, Any]:
        unknown = sorted(set(value) - ENV_FIELDS)
        if unknown:
            raise ValueError(f"unknown or not settable environment fields {unknown}")
        env_config(value)  # types and ranges (raises ValidationError / ValueError)
        return value

    def env_config(self) -> EnvConfig:
        return env_config(self.env)

    def config_hash(self) -> str:
        return config_hash(self.env_config())

    def train_config(self, *, out_dir: Path, seed: int, budget: Budget, torch_threads: int) -> TrainConfig:
        """The full TrainConfig the worker runs; the budget caps total_timesteps."""
        base = _TRAIN_ADAPTER.validate_python(self.train)
        changes: dict[str, Any] = {
            "env": self.env_config(),
            "out_dir": out_dir,
            "seed": seed,
            "torch_threads": torch_threads,
            "tensorboard": False,
        }
        if budget.timesteps is not None:
            changes["total_timesteps"] = budget.timesteps
            # A replay buffer larger than the whole run only costs memory (SB3 allocates it up front).
            changes["buffer_size"] = max(1, min(base.buffer_size, budget.timesteps))
        return base.with_(**changes)


def env_config(values: dict[str, Any]) -> EnvConfig:
    """EnvConfig from partial values over the EnvConfig defaults (the measured ones)."""
    merged = {**EnvConfig().to_dict(), **values}
    for name in _ENV_EXCLUDED:
        merged.pop(name, None)
    return _ENV_ADAPTER.validate_python(merged)


def config_hash(env: EnvConfig) -> str:
    """sha256 of the canonical environment configuration: equal hashes are equivalent tasks.

    The seed and free-form provenance are left out and the layout is resolved (``None``
    is the compact layout), so the same task trained with another seed, or found
    through another path in the graph, hashes the same.
    """
    data = env.with_(seed=None, extra={}, layout=env.resolved_layout()).to_dict()
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()
