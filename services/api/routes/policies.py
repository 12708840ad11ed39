"""``GET /v1/policies/{id}``, ``/artifact`` (the SB3 zip) and ``/curve.png`` (the learning curve)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, Path, Request, Response
from fastapi.responses import JSONResponse

from services.api.deps import ClientDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.api.problems import problem
from services.ingest.models import NODE_ID_PATTERN
from services.policies import service
from services.policies.models import PolicyOut
from services.policies.store import ArtifactCorrupt, ArtifactMissing, ArtifactStore

router = APIRouter(prefix="/v1/policies", tags=["policies"], dependencies=[ReadScope], route_class=JsonSchemaRoute)
PolicyId = Annotated[str, Path(pattern=NODE_ID_PATTERN, examples=["policy:ur5x4"])]
_ERRORS: dict[int | str, dict[str, str]] = {
    401: {"description": "No or unknown API key"},
    404: {"description": "No such policy, or its file is not in the artifact store"},
    503: {"description": "Neo4j is unavailable; see Retry-After"},
}


async def get_store(request: Request) -> ArtifactStore:
    store: ArtifactStore = request.app.state.artifacts
    return store


StoreDep = Annotated[ArtifactStore, Depends(get_store)]


@router.get("/{policy_id}", response_model=PolicyOut, responses=_ERRORS, summary="A stored policy and its metrics")
async def get_policy(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> PolicyOut | JSONResponse:
    try:
        return await service.get(client, store, policy_id=policy_id)
    except service.PolicyNotFound as exc:
        return problem(404, "Policy not found", str(exc))


async def _file(policy_id: str, client: ClientDep, store: StoreDep, *, curve: bool) -> Response:
    getter = service.curve_png if curve else service.artifact_bytes
    try:
        digest, data = await getter(client, store, policy_id=policy_id)
    except service.PolicyNotFound as exc:
        return problem(404, "Policy not found", str(exc))
    except (service.ArtifactUnavailable, ArtifactMissing) as exc:
        return problem(404, "Artifact not in the store", str(exc))
    except ArtifactCorrupt as exc:
        return problem(404, "Artifact failed its sha256 check", str(exc))
    media = "image/png" if curve else "application/zip"
    name = policy_id.replace(":", "_") + (".png" if curve else ".zip")
    disposition = "inline" if curve else "attachment"
    headers = {"Content-Disposition": f'{disposition}; filename="{name}"', "X-Content-SHA256": digest}
    return Response(content=data, media_type=media, headers=headers)


@router.get(
    "/{policy_id}/artifact",
    responses={**_ERRORS, 200: {"content": {"application/zip": {}}, "description": "The SB3 zip"}},
    response_class=Response,
    summary="Download the policy artifact (sha256-verified)",
)
async def get_artifact(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    return await _file(policy_id, client, store, curve=False)


@router.get(
    "/{policy_id}/curve.png",
    responses={**_ERRORS, 200: {"content": {"image/png": {}}, "description": "Learning curve"}},
    response_class=Response,
    summary="The learning curve as a PNG",
)
async def get_curve(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    return await _file(policy_id, client, store, curve=True)
