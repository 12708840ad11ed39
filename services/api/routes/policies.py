"""``GET /v1/policies/{id}``, ``/artifact`` (the SB3 zip), ``/curve.png`` (the learning curve),
``/episode`` (a rendered evaluation episode) and ``/onnx`` (the actor as ONNX)."""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Annotated

from fastapi import APIRouter, Path, Response

from services.api.deps import ClientDep, ReadScope, StoreDep
from services.api.json_body import JsonSchemaRoute
from services.ingest.models import NODE_ID_PATTERN
from services.policies import service
from services.policies.models import PolicyOut

router = APIRouter(prefix="/v1/policies", tags=["policies"], dependencies=[ReadScope], route_class=JsonSchemaRoute)
PolicyId = Annotated[str, Path(pattern=NODE_ID_PATTERN, examples=["policy:ur5x4"])]
_ERRORS: dict[int | str, dict[str, str]] = {
    404: {"description": "No such policy, or its file is not in the artifact store"},
}


@router.get("/{policy_id}", response_model=PolicyOut, responses=_ERRORS, summary="A stored policy and its metrics")
async def get_policy(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> PolicyOut:
    return await service.get(client, store, policy_id=policy_id)


@dataclass(frozen=True)
class StoredFile:
    """One downloadable file of a policy: how it is fetched from the store and served."""

    getter: Callable[..., Awaitable[tuple[str, bytes]]]
    media_type: str
    suffix: str
    disposition: str


FILES = {
    "artifact": StoredFile(service.artifact_bytes, "application/zip", ".zip", "attachment"),
    "curve": StoredFile(service.curve_png, "image/png", ".png", "inline"),
    "episode": StoredFile(service.episode_gif, "image/gif", ".gif", "inline"),
    "onnx": StoredFile(service.onnx_bytes, "application/octet-stream", ".onnx", "attachment"),
}


async def _file(policy_id: str, client: ClientDep, store: StoreDep, *, kind: str) -> Response:
    file = FILES[kind]
    # PolicyNotFound, ArtifactUnavailable, ArtifactMissing, ArtifactCorrupt: 404s (problems.py).
    digest, data = await file.getter(client, store, policy_id=policy_id)
    name = policy_id.replace(":", "_") + file.suffix
    headers = {"Content-Disposition": f'{file.disposition}; filename="{name}"', "X-Content-SHA256": digest}
    return Response(content=data, media_type=file.media_type, headers=headers)


@router.get(
    "/{policy_id}/artifact",
    responses={**_ERRORS, 200: {"content": {"application/zip": {}}, "description": "The SB3 zip"}},
    response_class=Response,
    summary="Download the policy artifact (sha256-verified)",
)
async def get_artifact(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    return await _file(policy_id, client, store, kind="artifact")


@router.get(
    "/{policy_id}/curve.png",
    responses={**_ERRORS, 200: {"content": {"image/png": {}}, "description": "Learning curve"}},
    response_class=Response,
    summary="The learning curve as a PNG",
)
async def get_curve(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    return await _file(policy_id, client, store, kind="curve")


@router.get(
    "/{policy_id}/episode",
    responses={
        **_ERRORS,
        200: {"content": {"image/gif": {}}, "description": "The last episode of the final evaluation, rendered"},
    },
    response_class=Response,
    summary="A rendered evaluation episode (animated GIF, sha256-verified)",
)
async def get_episode(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    """Written by the worker at write-back (``ikg marl eval --render episode.gif`` does the
    same by hand); 404 for a policy stored without one (no GL backend on its worker)."""
    return await _file(policy_id, client, store, kind="episode")


@router.get(
    "/{policy_id}/onnx",
    responses={
        **_ERRORS,
        200: {"content": {"application/octet-stream": {}}, "description": "The deterministic actor as ONNX"},
    },
    response_class=Response,
    summary="Download the actor exported as ONNX (sha256-verified)",
)
async def get_onnx(policy_id: PolicyId, client: ClientDep, store: StoreDep) -> Response:
    """Input `observation` (batch x observation size), output `action` in [-1, 1]; the
    artifact's JSON says how to build the observation and what an action of 1 means."""
    return await _file(policy_id, client, store, kind="onnx")
