"""``POST /v1/decompose`` and ``POST /v1/configure``: the paper's Algorithm 1."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Depends, Request
from fastapi.responses import JSONResponse

from services.api.deps import ClientDep, ReadScope, SettingsDep
from services.api.problems import problem
from services.decomposition.models import (
    PAPER_EXAMPLE,
    PARAPHRASE_EXAMPLE,
    UNKNOWN_EXAMPLE,
    ConfigureResult,
    DecomposeResult,
    TaskRequest,
)
from services.decomposition.semantic import SemanticIndex
from services.decomposition.semantic_index import semantic_index
from services.decomposition.service import NothingToSimulate, configure, decompose

router = APIRouter(prefix="/v1", tags=["decomposition"], dependencies=[ReadScope])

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


async def get_index(request: Request, client: ClientDep) -> SemanticIndex:
    return semantic_index(request.app, client)


IndexDep = Annotated[SemanticIndex, Depends(get_index)]
_ERRORS: dict[int | str, dict[str, Any]] = {
    401: {"description": "No or unknown API key"},
    503: {"description": "Neo4j is unavailable; see Retry-After"},
}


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
    response_model=ConfigureResult,
    summary="Algorithm 1, lines 26-41: configuration set, marl_spec and policy reuse",
    responses={
        **_ERRORS,
        422: {
            "description": "Malformed task, or no resource the IKG knows and can simulate (the violations say which)",
            "content": {"application/problem+json": {}},
        },
    },
)
async def configure_route(
    task: TaskBody, client: ClientDep, settings: SettingsDep, index: IndexDep
) -> ConfigureResult | JSONResponse:
    """Decompose, then Find_configuration per sub-task, Conflict (Eq. 4) and Fusion (PageRank
    Eq. 5, Louvain Eq. 6). Returns the integrated configuration set, the `marl_spec` the
    trainer accepts (`ikg marl train --spec`), which of its fields are defaults, and either a
    stored Policy to reuse or `training_needed: true`."""
    try:
        return await configure(client, task, settings, index)
    except NothingToSimulate as exc:
        return problem(
            422,
            "Nothing to simulate",
            "The task names no resource that the IKG knows and the simulator can model.",
            violations=[v.as_dict() for v in exc.violations],
        )
