"""Public schemas of the job endpoints (create / public separation)."""

from __future__ import annotations

import json
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, model_validator

from services.core.dataclass_fields import cross_field_error
from services.decomposition.marl_spec import MarlSpec
from services.ingest.models import NODE_ID_PATTERN
from services.jobs.spec import Budget, TrainingSpec, env_fields

JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]
JobKind = Literal["training", "noop"]
JOB_ID_PATTERN = r"^job:[A-Za-z0-9_\-]{1,100}$"
MAX_RESOURCES = 64


class JobCreate(BaseModel):
    """A training job. ``kind: noop`` only exercises the queue (API -> Redis -> worker)."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "spec": {"env": {"n_arms": 4, "action_mode": "task"}},
                    "budget": {"timesteps": 500},
                    "task_id": "task:multi_robot_reaching",
                    "resource_ids": ["resource:ur5"],
                }
            ]
        },
    )

    id: StrictStr | None = Field(
        default=None, pattern=JOB_ID_PATTERN, description="Optional id; posting the same id again is a no-op."
    )
    kind: JobKind = "training"
    spec: TrainingSpec = Field(default_factory=TrainingSpec)
    budget: Budget = Field(default_factory=Budget)
    seed: StrictInt = Field(default=0, ge=0, le=2**32 - 1)
    task_id: StrictStr | None = Field(default=None, pattern=NODE_ID_PATTERN, description="Task the policy will solve.")
    configuration_id: StrictStr | None = Field(
        default=None, pattern=NODE_ID_PATTERN, description="Configuration (from /v1/configure) the job trains."
    )
    resource_ids: list[StrictStr] = Field(
        default_factory=list,
        max_length=MAX_RESOURCES,
        description="Resources (agents) the policy is linked to.",
    )
    marl_spec: MarlSpec | None = Field(
        default=None,
        description="A marl_spec exactly as /v1/configure returned it. It sets the environment (then "
        "`spec.env` stays empty), and, unless given here, the budget's timesteps, the seed and the resource; "
        "the job carries the same config_hash as that answer, so the next identical configure finds its policy.",
    )

    @model_validator(mode="after")
    def _from_marl_spec(self) -> JobCreate:
        spec = self.marl_spec
        if spec is None:
            return self
        if self.spec.env.model_fields_set:
            raise cross_field_error(ValueError("the environment is given twice: set spec.env or marl_spec, not both"))
        try:  # the marl_spec's fields have the environment's ranges: what fails is a rule between them
            self.spec = TrainingSpec.model_validate(
                {
                    "env": env_fields(spec),
                    "train": self.spec.train_overrides(),
                    "evaluation": self.spec.evaluation.model_dump(exclude_unset=True),
                }
            )
        except ValueError as exc:
            raise cross_field_error(exc) from exc
        if "budget" not in self.model_fields_set:
            self.budget = Budget(timesteps=spec.budget.total_timesteps)
        if "seed" not in self.model_fields_set:
            self.seed = spec.budget.seed
        if not self.resource_ids:
            self.resource_ids = [spec.resource]
        return self


class JobProgress(BaseModel):
    timesteps: int = 0
    total_timesteps: int | None = None
    resumed_from_timesteps: int = Field(
        default=0,
        description="Transitions of the checkpoint the latest attempt resumed from (0: it started from scratch).",
    )
    fraction: float = 0.0
    success_rate: float | None = None
    collision_rate: float | None = None
    eta_s: float | None = None
    curve_point: dict[str, Any] | None = Field(default=None, description="The latest learning-curve point.")


class JobPhases(BaseModel):
    """Seconds spent in each phase of the latest attempt."""

    queue_wait_s: float | None = None
    train_s: float | None = None
    eval_s: float | None = None
    writeback_s: float | None = None


class JobOut(BaseModel):
    id: str
    kind: JobKind
    state: JobState
    policy_id: str | None = Field(default=None, description="Set once the job has succeeded.")
    error: str | None = None
    progress: JobProgress
    phases: JobPhases
    attempts: int = 0
    cancel_requested: bool = False
    checkpoint_path: str | None = Field(default=None, description="Run directory of the latest attempt.")
    config_hash: str | None = None
    task_id: str | None = None
    configuration_id: str | None = None
    budget: Budget
    created_ts: float
    started_ts: float | None = None
    finished_ts: float | None = None
    heartbeat_ts: float | None = None
    worker: str | None = None
    complement: dict[str, Any] | None = Field(
        default=None, description="Eq. 13 after write-back: nodes embedded, configurations compared and fused."
    )

    @classmethod
    def from_props(cls, props: dict[str, Any]) -> JobOut:
        point = props.get("curve_point_json")
        complement = props.get("complement_json")
        return cls(
            id=props["id"],
            kind=props.get("kind", "training"),
            state=props["status"],
            policy_id=props.get("policy_id"),
            error=props.get("error"),
            progress=JobProgress(
                timesteps=int(props.get("timesteps") or 0),
                total_timesteps=props.get("total_timesteps"),
                resumed_from_timesteps=int(props.get("resumed_from_timesteps") or 0),
                fraction=float(props.get("progress") or 0.0),
                success_rate=props.get("success_rate"),
                collision_rate=props.get("collision_rate"),
                eta_s=props.get("eta_s"),
                curve_point=json.loads(point) if point else None,
            ),
            phases=JobPhases(**{k: props.get(k) for k in JobPhases.model_fields}),
            attempts=int(props.get("attempts") or 0),
            cancel_requested=bool(props.get("cancel_requested") or False),
            checkpoint_path=props.get("checkpoint_path"),
            config_hash=props.get("config_hash"),
            task_id=props.get("task_id"),
            configuration_id=props.get("configuration_id"),
            budget=Budget.model_validate_json(props.get("budget_json") or "{}"),
            created_ts=float(props.get("created_ts") or 0.0),
            started_ts=props.get("started_ts"),
            finished_ts=props.get("finished_ts"),
            heartbeat_ts=props.get("heartbeat_ts"),
            worker=props.get("worker"),
            complement=json.loads(complement) if complement else None,
        )


class JobPage(BaseModel):
    items: list[JobOut]
    next_cursor: str | None = Field(description="Pass as `cursor` for the next page; null on the last page.")
