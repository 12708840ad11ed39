"""``POST /v1/decompose`` and ``POST /v1/configure``: the paper's Algorithm 1."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Depends

from services.api.deps import (
    AuthProblem,
    CeleryDep,
    ClientDep,
    IndexDep,
    ReadScope,
    SettingsDep,
    StoreDep,
    require_read,
)
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.core.settings import Scope
from services.decomposition.models import (
    PAPER_EXAMPLE,
    PARAPHRASE_EXAMPLE,
    UNKNOWN_EXAMPLE,
    DecomposeResult,
    TaskRequest,
)
from services.decomposition.service import NothingToSimulate, decompose
from services.jobs.configure import ConfigureAnswer, ConfigureRequest, configure_with_reuse
from services.ontology.violations import VType

router = APIRouter(prefix="/v1", tags=["decomposition"], dependencies=[ReadScope], route_class=JsonSchemaRoute)

EXAMPLES: dict[str, Any] = {
    "paper": {"summary": "The paper's worked example (section 4)", "value": PAPER_EXAMPLE},
    "paraphrase": {"summary": "A paraphrase with another count", "value": PARAPHRASE_EXAMPLE},
    "objects": {
        "summary": "Objects and per-request thresholds",
        "value": {
            "name": "Pick and place workpieces",
            "description": "two UR5 robots pick workpieces and place them on a tray",
            "resources": [{"name": "UR5", "count": 2}],
            "objects": ["workpiece", "gear wheel"],
            "thresholds": {"lambda_maxprob": 0.6, "rho": 0.4, "damping": 0.85},
        },
    },
    "unknown": {"summary": "No resource the graph knows", "value": UNKNOWN_EXAMPLE},
}
TaskBody = Annotated[TaskRequest, Body(openapi_examples=EXAMPLES)]
CONFIGURE_EXAMPLES: dict[str, Any] = {
    **EXAMPLES,
    "train": {
        "summary": "Reuse a stored policy, or queue training with a small budget",
        "value": {**PAPER_EXAMPLE, "train": True, "budget": {"timesteps": 20_000}},
    },
}
ConfigureBody = Annotated[ConfigureRequest, Body(openapi_examples=CONFIGURE_EXAMPLES)]


_ERRORS: dict[int | str, dict[str, Any]] = {
    429: {"description": "Every worker for inductive embeddings is busy; see Retry-After"},
    504: {"description": "An inductive embedding ran past `IKG_EMBEDDING_INFERENCE_TIMEOUT_S`"},
}
"""Where a semantic step embeds a text in the CPU pool (services/embedding)."""


@router.post(
    "/decompose",
    response_model=DecomposeResult,
    summary="Algorithm 1, lines 1-25: components and sub-tasks",
    responses={**_ERRORS, 422: {"description": "Out-of-bounds or malformed task; every violation listed"}},
)
async def decompose_route(task: TaskBody, client: ClientDep, settings: SettingsDep, index: IndexDep) -> DecomposeResult:
    """Divide_component, then per component Task_search_rule, Task_search_semantic (Eq. 2)
    and Find_maxprob_task (Eq. 3, kept if >= lambda). Each sub-task carries its method, score
    and the graph path that explains it; components nothing was found for are listed under
    `unresolved`, and resources the graph does not know under `unresolved_resources`."""
    return await decompose(client, task, settings, index)


@router.post(
    "/configure",
    response_model=ConfigureAnswer,
    summary="Algorithm 1, lines 26-41: configuration set, marl_spec, and policy reuse or a training job",
    responses={
        **_ERRORS,
        403: {"description": "`train` or `force_train` needs a write key"},
        422: {
            **beyond_schema(
                "Malformed task, or no resource the IKG knows and can simulate (the violations say which); with "
                "`train`, the job's rules beyond the schema as for `POST /v1/jobs` (`cross_field`, `out_of_range`)",
                *NothingToSimulate.RULES,
                VType.CROSS_FIELD,
                VType.OUT_OF_RANGE,
            ),
            "content": {"application/problem+json": {}},
        },
    },
)
async def configure_route(
    task: ConfigureBody,
    client: ClientDep,
    settings: SettingsDep,
    index: IndexDep,
    celery: CeleryDep,
    store: StoreDep,
    scope: Annotated[Scope, Depends(require_read)],
) -> ConfigureAnswer:
    """Decompose, then Find_configuration per sub-task, Conflict (Eq. 4) and Fusion (PageRank
    Eq. 5, Louvain Eq. 6). Returns the integrated configuration set, the `marl_spec` the
    trainer accepts (`ikg marl train --spec`), which of its fields are defaults, and either
    `reused: true` with the `policy_id` of a stored policy that solves an equivalent
    configuration, or `reused: false`: with `train: true` the `job_id` of the training job
    queued for it (`GET /v1/jobs/{id}`), else `training_needed: true`."""
    if (task.train or task.force_train) and scope != "write":
        raise AuthProblem(403, "this API key has read scope; queueing training needs write")
    # NothingToSimulate is a 422 with its violations (services/api/problems.py).
    return await configure_with_reuse(client, body=task, settings=settings, index=index, celery=celery, store=store)
