"""``GET /v1/quality``: the quality check of the stored knowledge (section 3.1.1)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, HTTPException, Query, Request, Response

from services.api.deps import ClientDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.quality.checks import Check, QualityReport
from services.quality.service import QualityGate, QualityTooLarge, quality_json

router = APIRouter(prefix="/v1/quality", tags=["quality"], dependencies=[ReadScope], route_class=JsonSchemaRoute)


@router.get(
    "",
    response_model=QualityReport,
    summary="Uniqueness, validity, consistency, dangling and orphan checks",
    responses={
        413: {"description": "The graph holds more nodes or relationships than `IKG_QUALITY_MAX_ITEMS`"},
        422: {"description": "An unknown check name or a bad limit, with its path"},
        429: {"description": "`IKG_QUALITY_CONCURRENCY` checks are already running; see Retry-After"},
        504: {"description": "The checks ran past `IKG_QUALITY_TIMEOUT_S`"},
    },
)
async def get_quality(
    request: Request,
    client: ClientDep,
    check: Annotated[list[Check] | None, Query(description="Only these checks: issues, summary and text.")] = None,
    limit: Annotated[int, Query(ge=1, le=100_000, description="Most issues listed.")] = 1_000,
) -> Response:
    """Machine-readable issues (check, kind, severity, nodes, details) plus a readable `text`
    summary. Duplicate candidates below the merge threshold are the merge proposals left by
    text ingestion. `check` narrows the issues, `summary` and `text` to those checks;
    `limit` caps the issues listed (`summary` still counts them all)."""
    gate: QualityGate = request.app.state.quality_gate
    async with gate.enter():
        try:
            body = await quality_json(client, checks=check, limit=limit)
        except QualityTooLarge as exc:
            raise HTTPException(413, str(exc)) from exc
    return Response(body, media_type="application/json")
