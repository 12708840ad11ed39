"""``POST /v1/configure`` with training: the Self-X loop (section 3.3, Step 4).

Algorithm 1 finds the configuration and its ``marl_spec``; then exactly one of:

* a stored Policy was trained for the same configuration (equal ``config_hash``) and
  task, its evaluation meets ``min_success_rate`` and ``max_collision_rate``, and its
  artifact is in this service's store: the answer is ``reused: true`` with its
  ``policy_id``, no job (``services.decomposition.reuse``);
* otherwise, with ``train: true`` (or ``force_train: true``, which skips the reuse), a
  training job is queued for the spec (or the job already queued or running for the
  same configuration is returned): ``reused: false`` with its ``job_id``. The worker
  writes the Policy back, so the next equivalent request is answered by reuse.
"""

from __future__ import annotations

from functools import partial

from celery import Celery
from pydantic import Field, StrictBool, StrictFloat, ValidationError

from services.core.settings import Settings
from services.decomposition.models import ConfigureResult, TaskRequest, Thresholds
from services.decomposition.semantic import SemanticIndex
from services.decomposition.service import configure
from services.graph.client import GraphClient
from services.jobs import service as jobs
from services.jobs.bounds import stated_budget_violations
from services.jobs.models import JobCreate
from services.jobs.spec import Budget, TrainingOptions
from services.ontology.violations import Violation, ViolationError
from services.policies.service import artifact_available
from services.policies.store import ArtifactStore


class ConfigureRequest(TaskRequest):
    """A task, and what to do when no stored policy answers it."""

    train: StrictBool = Field(default=False, description="Queue a training job when no stored policy is reusable.")
    force_train: StrictBool = Field(default=False, description="Queue a training job even if a policy is reusable.")
    min_success_rate: StrictFloat | None = Field(
        default=None,
        ge=0.0,
        le=1.0,
        description="Least evaluated success rate of a reused policy; default IKG_DECOMPOSITION_REUSE_MIN_SUCCESS.",
    )
    max_collision_rate: StrictFloat | None = Field(
        default=None,
        ge=0.0,
        le=1.0,
        description="Most evaluated collision rate of a reused policy; default IKG_DECOMPOSITION_REUSE_MAX_COLLISION.",
    )
    budget: Budget | None = Field(
        default=None, description="Bounds on the training (timesteps, wall_clock_s); default the spec's budget."
    )
    training: TrainingOptions = Field(
        default_factory=TrainingOptions, description="Hyper-parameters and final evaluation of a queued training."
    )


class ConfigureAnswer(ConfigureResult):
    reused: bool = Field(description="True: `policy_id` is a stored policy that answers the request, no job.")
    policy_id: str | None = None
    job_id: str | None = Field(default=None, description="The training job queued (or already running) for it.")


_OWN_FIELDS = frozenset({"train", "force_train", "min_success_rate", "max_collision_rate", "budget", "training"})


def _task_request(body: ConfigureRequest) -> TaskRequest:
    data = body.model_dump(exclude=set(_OWN_FIELDS))
    overrides = {
        name: value
        for name, value in (
            ("reuse_min_success", body.min_success_rate),
            ("reuse_max_collision", body.max_collision_rate),
        )
        if value is not None
    }
    if overrides:
        thresholds = body.thresholds or Thresholds()
        data["thresholds"] = thresholds.model_copy(update=overrides).model_dump()
    return TaskRequest.model_validate(data)


async def configure_with_reuse(
    client: GraphClient,
    *,
    body: ConfigureRequest,
    settings: Settings,
    index: SemanticIndex,
    celery: Celery,
    store: ArtifactStore,
) -> ConfigureAnswer:
    if body.budget is not None and (capped := stated_budget_violations(body.budget, settings)):
        raise ViolationError([v.under("body") for v in capped])
    result = await configure(
        client,
        _task_request(body),
        settings,
        index,
        available=partial(artifact_available, store),
    )
    policy_id = None if result.reuse.policy is None else result.reuse.policy.id
    base = result.model_dump()
    if policy_id is not None and not body.force_train:
        base["training_needed"] = False
        return ConfigureAnswer(**base, reused=True, policy_id=policy_id)
    base["training_needed"] = True
    if not (body.train or body.force_train):
        return ConfigureAnswer(**base, reused=False)
    job_id = await _queue_training(client, celery, result, body, settings)
    return ConfigureAnswer(**base, reused=False, job_id=job_id)


async def _queue_training(
    client: GraphClient, celery: Celery, result: ConfigureResult, body: ConfigureRequest, settings: Settings
) -> str:
    """The job training ``result``'s spec: the one already active for its hash, or a new
    one within the same limits as ``POST /v1/jobs`` (422 past a cap, 429 when the queue is full)."""
    active = await client.read_named("jobs/active_for_hash", config_hash=result.config_hash)
    if active:
        return str(active[0]["id"])
    context = result.decomposition.context
    try:  # the request's own fields are valid; a rule between them and the graph's spec can still fail
        job = JobCreate.model_validate(
            {
                "marl_spec": result.marl_spec,
                "spec": body.training.model_dump(exclude_unset=True),
                **({"budget": body.budget} if body.budget is not None else {}),
                "task_id": context[0].node.id if context else None,
            }
        )
    except ValidationError as exc:
        found = [Violation(("body", *e["loc"]), str(e["msg"]), str(e["type"])) for e in exc.errors()]
        raise ViolationError([_in_request(v, body) for v in found], title="The training job is invalid") from exc
    try:
        created, _ = await jobs.create(client, celery, body=job, settings=settings)
    except ViolationError as exc:  # located in the job; here the request's fields carry it
        raise ViolationError([_in_request(v, body) for v in exc.violations], title=exc.title) from exc
    return created.id


def _in_request(violation: Violation, body: ConfigureRequest) -> Violation:
    """A violation of the job this request would queue, at the request field it comes from:
    ``training.train.*`` for hyper-parameters, ``budget`` for the budget (which, when the
    request has none, is the marl_spec's ``budget.total_timesteps``)."""
    loc = tuple(violation.loc)
    if loc[:3] == ("body", "spec", "train"):
        return Violation(("body", "training", "train", *loc[3:]), violation.message, violation.type)
    if loc[:2] == ("body", "budget") and body.budget is None:
        message = f"{violation.message}; the budget is the marl_spec's budget.total_timesteps, set budget.timesteps"
        return Violation(("body", "budget"), message, violation.type)
    return violation
