"""Public schema of a stored policy."""

from __future__ import annotations

import json
from typing import Any

from pydantic import BaseModel, Field


class PolicyMetricsOut(BaseModel):
    success_rate: float | None = Field(description="Deterministic evaluation success rate.")
    collision_rate: float | None = None
    eval_episodes: int | None = None
    train_success_rate: float | None = None
    trained_steps: int | None = None
    wall_time_s: float | None = None
    seed: int | None = None


class PolicyEvaluationOut(BaseModel):
    """The deterministic evaluation behind reuse: ``EvalConfig`` episodes and seed on the
    configuration the policy answers."""

    target_distribution: str | None
    n_arms: int | None
    episodes: int
    seed: int | None
    success_rate: float
    collision_rate: float

    @classmethod
    def from_props(cls, p: dict[str, Any]) -> PolicyEvaluationOut | None:
        if p.get("success_rate") is None or p.get("collision_rate") is None or p.get("eval_episodes") is None:
            return None
        return cls(
            target_distribution=p.get("eval_target_distribution"),
            n_arms=p.get("eval_n_arms"),
            episodes=p["eval_episodes"],
            seed=p.get("eval_seed"),
            success_rate=p["success_rate"],
            collision_rate=p["collision_rate"],
        )


class PolicyOut(BaseModel):
    id: str
    name: str | None = None
    algorithm: str | None = None
    n_agents: int | None = None
    action_mode: str | None = None
    config_hash: str | None = None
    sha256: str | None = Field(default=None, description="sha256 of the SB3 zip, checked before every load.")
    metrics: PolicyMetricsOut
    evaluation: PolicyEvaluationOut | None = Field(
        description="What reuse is judged on (null: no evaluation recorded, never reused)."
    )
    task_id: str | None = Field(default=None, description="The Task it was trained for.")
    versions: dict[str, str] = Field(default_factory=dict)
    job_id: str | None = None
    configurations: list[str] = Field(default_factory=list, description="Configurations it was trained with.")
    solved_for: list[str] = Field(default_factory=list, description="Tasks, configurations and resources it solves.")
    fused_into: str | None = Field(default=None, description="Eq. 13: the better policy this one was fused into.")
    artifact_available: bool = Field(description="The artifact is in this service's store (downloadable, loadable).")
    episode_available: bool = Field(default=False, description="A rendered evaluation episode is at `/episode`.")
    onnx_available: bool = Field(default=False, description="The actor exported as ONNX is at `/onnx`.")
    curve: list[dict[str, Any]] = Field(default_factory=list, description="Learning-curve points.")
    created_at: str | None = None

    @classmethod
    def from_row(
        cls,
        row: dict[str, Any],
        *,
        artifact_available: bool,
        episode_available: bool = False,
        onnx_available: bool = False,
    ) -> PolicyOut:
        p = row["policy"]
        try:
            versions = json.loads(p.get("versions_json") or "{}")
        except ValueError:
            versions = {}
        try:
            curve = json.loads(p.get("curve_json") or "[]")
        except ValueError:
            curve = []
        return cls(
            id=p["id"],
            name=p.get("name"),
            algorithm=p.get("algorithm"),
            n_agents=p.get("n_agents"),
            action_mode=p.get("action_mode"),
            config_hash=p.get("config_hash"),
            sha256=p.get("sha256"),
            metrics=PolicyMetricsOut(**{k: p.get(k) for k in PolicyMetricsOut.model_fields}),
            evaluation=PolicyEvaluationOut.from_props(p),
            task_id=p.get("task_id"),
            versions={str(k): str(v) for k, v in versions.items()} if isinstance(versions, dict) else {},
            job_id=p.get("job_id"),
            configurations=row.get("configurations") or [],
            solved_for=row.get("solved_for") or [],
            fused_into=p.get("fused_into"),
            artifact_available=artifact_available,
            episode_available=episode_available,
            onnx_available=onnx_available,
            curve=curve if isinstance(curve, list) else [],
            created_at=p.get("created_at"),
        )
