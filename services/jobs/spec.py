"""What a training job trains: a validated environment + training spec and a budget.

The spec is the MARL configuration Algorithm 1 produces (reward weights, observation
radius, action mode, agents and layout as :class:`EnvConfig` fields) plus the few
Algorithm 2 hyper-parameters a caller may tune. Paths (``out_dir``, ``init_policy``)
and process knobs (threads, device) are never accepted from a request: the worker
sets them, so no request can make a worker read or write a file of its choosing.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt, model_validator

from services.core.dataclass_fields import cross_field_error, request_model
from services.decomposition.marl_spec import MarlSpec, build_env_config
from services.marl.config import EvalConfig, TrainConfig
from services.sim.config import EnvConfig

ENV_NOT_SETTABLE = frozenset({"seed", "extra"})
"""EnvConfig fields a request may not set: the seed is the job's, ``extra`` is provenance."""
TRAIN_NOT_SETTABLE = frozenset(
    {"env", "total_timesteps", "seed", "out_dir", "init_policy", "torch_threads", "device", "tensorboard"}
)
"""TrainConfig fields the worker sets: the environment and the budget have their own
sections, the seed is the job's, and paths and process knobs are never a client's."""
EVAL_NOT_SETTABLE = frozenset({"holdout_episodes", "holdout_seed", "torch_threads"})
"""EvalConfig fields a job does not take: the benchmarks' held-out range (a job
evaluates once) and the threads (the worker's)."""
ENV_FIELDS = frozenset(f.name for f in fields(EnvConfig)) - ENV_NOT_SETTABLE
TRAIN_FIELDS = frozenset(f.name for f in fields(TrainConfig)) - TRAIN_NOT_SETTABLE
EVAL_FIELDS = frozenset(f.name for f in fields(EvalConfig)) - EVAL_NOT_SETTABLE

if TYPE_CHECKING:  # generated classes; mypy sees their base
    EnvFields = BaseModel
    TrainFields = BaseModel
    EvalFields = BaseModel
else:
    EnvFields = request_model(EnvConfig, name="EnvFields", exclude=ENV_NOT_SETTABLE)
    """EnvConfig's settable fields with its defaults, docs and ranges."""
    TrainFields = request_model(TrainConfig, name="TrainFields", exclude=TRAIN_NOT_SETTABLE)
    """TrainConfig's settable fields (Algorithm 2 hyper-parameters) with its defaults, docs and ranges."""
    EvalFields = request_model(EvalConfig, name="EvalFields", exclude=EVAL_NOT_SETTABLE)
    """EvalConfig's fields for the final evaluation behind a Policy's success and collision rates."""


def _given(model: BaseModel) -> dict[str, Any]:
    """The fields a client set, as the validated objects (a layout stays a LayoutSpec)."""
    return {name: getattr(model, name) for name in model.model_fields_set}


class Budget(BaseModel):
    """Bounds on one training run; without any, training stops at the target success
    rate or after ``TrainConfig.total_timesteps``."""

    model_config = ConfigDict(extra="forbid")

    timesteps: StrictInt | None = Field(default=None, ge=1, description="Agent transitions to train for at most.")
    wall_clock_s: StrictFloat | None = Field(default=None, gt=0, description="Seconds of training at most.")


class TrainingOptions(BaseModel):
    """How to train (not what): Algorithm 2 hyper-parameters and the final evaluation."""

    model_config = ConfigDict(extra="forbid")

    train: TrainFields = Field(
        default_factory=TrainFields,
        description="Algorithm 2 hyper-parameters (TrainConfig fields: learning_rate, batch_size, gamma, tau, "
        "eval_every, ...); omitted ones keep TrainConfig's defaults.",
        examples=[{"learning_starts": 200, "batch_size": 64}],
    )
    evaluation: EvalFields = Field(
        default_factory=EvalFields,
        description="The deterministic final evaluation behind the Policy's success and collision rates "
        "(EvalConfig fields: episodes, seed); omitted ones keep EvalConfig's defaults.",
    )

    def train_overrides(self) -> dict[str, Any]:
        return _given(self.train)

    def eval_config(self) -> EvalConfig:
        return EvalConfig(**_given(self.evaluation))


class TrainingSpec(TrainingOptions):
    """Environment (EnvConfig fields) plus the training options (TrainConfig overrides)."""

    env: EnvFields = Field(
        default_factory=EnvFields,
        description="EnvConfig fields (n_arms, action_mode, tolerance, obs_radius, reward weights, layout, ...); "
        "omitted ones keep the trained-and-measured defaults.",
        examples=[{"n_arms": 4, "action_mode": "task"}],
    )

    @model_validator(mode="after")
    def _check_together(self) -> TrainingSpec:
        """The rules between fields (target radii, layout size, ...) that EnvConfig and
        TrainConfig check on construction; each field is in its range already, so what
        fails is a rule between fields."""
        try:
            self.env_config()
            TrainConfig(**self.train_overrides())
        except ValueError as exc:
            raise cross_field_error(exc) from exc
        return self

    def env_config(self) -> EnvConfig:
        return env_config(_given(self.env))

    def config_hash(self) -> str:
        return self.env_config().config_hash()

    def train_config(self, *, out_dir: Path, seed: int, budget: Budget, torch_threads: int) -> TrainConfig:
        """The full TrainConfig the worker runs; the budget caps total_timesteps."""
        base = TrainConfig(**self.train_overrides())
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
    """EnvConfig from validated partial values over the EnvConfig defaults (the measured ones)."""
    return EnvConfig(**{k: v for k, v in values.items() if k not in ENV_NOT_SETTABLE})


def env_fields(spec: MarlSpec) -> dict[str, Any]:
    """The environment of a marl_spec as a job's ``spec.env`` (no seed, no provenance):
    ``TrainingSpec(env=env_fields(s)).config_hash() == config_hash(s)``."""
    return {k: v for k, v in build_env_config(spec).to_dict().items() if k in ENV_FIELDS}
