"""Liveness and readiness."""

from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse

from services.api.deps import ClientDep
from services.api.json_body import JsonSchemaRoute

router = APIRouter(tags=["health"], route_class=JsonSchemaRoute)


@router.get(
    "/healthz",
    summary="The process is alive",
    responses={200: {"content": {"application/json": {"example": {"status": "ok"}}}}},
)
async def healthz() -> dict[str, str]:
    return {"status": "ok"}


@router.get(
    "/readyz",
    summary="Neo4j answers",
    responses={
        200: {"content": {"application/json": {"example": {"status": "ready", "neo4j": "ok"}}}},
        503: {"description": "Neo4j is unreachable", "content": {"application/problem+json": {}}},
    },
)
async def readyz(client: ClientDep) -> JSONResponse:
    # GraphUnavailable is the central 503 with Retry-After (services/api/problems.py).
    await client.ping()
    await client.ensure_schema()
    return JSONResponse({"status": "ready", "neo4j": "ok"})
