"""``GET /v1/quality``: the quality check of the stored knowledge (section 3.1.1)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from services.api.deps import ClientDep, ReadScope
from services.quality.checks import Check, QualityReport
from services.quality.service import quality_report

router = APIRouter(prefix="/v1/quality", tags=["quality"], dependencies=[ReadScope])


@router.get(
    "",
    response_model=QualityReport,
    summary="Uniqueness, validity, consistency, dangling and orphan checks",
    responses={
        401: {"description": "No or unknown API key"},
        422: {"description": "An unknown check name or a bad limit, with its path"},
        503: {"description": "Neo4j is unavailable"},
    },
)
async def get_quality(
    client: ClientDep,
    check: Annotated[list[Check] | None, Query(description="Only list issues of these checks.")] = None,
    limit: Annotated[int, Query(ge=1, le=100_000, description="Most issues listed.")] = 1_000,
) -> QualityReport:
    """Machine-readable issues (check, kind, severity, nodes, details) plus a readable `text`
    summary. Duplicate candidates below the merge threshold are the merge proposals left by
    text ingestion. `summary` always counts every issue; `check` and `limit` only narrow the
    list."""
    report = await quality_report(client)
    issues = [i for i in report.issues if check is None or i.check in check]
    return report.model_copy(update={"issues": issues[:limit]})
