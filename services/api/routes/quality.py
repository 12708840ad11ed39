"""``GET /v1/quality``: the quality check of the stored knowledge (section 3.1.1)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from services.api.deps import ClientDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.quality.checks import Check, QualityReport, narrowed
from services.quality.service import quality_report

router = APIRouter(prefix="/v1/quality", tags=["quality"], dependencies=[ReadScope], route_class=JsonSchemaRoute)


@router.get(
    "",
    response_model=QualityReport,
    summary="Uniqueness, validity, consistency, dangling and orphan checks",
    responses={
        422: {"description": "An unknown check name or a bad limit, with its path"},
    },
)
async def get_quality(
    client: ClientDep,
    check: Annotated[list[Check] | None, Query(description="Only these checks: issues, summary and text.")] = None,
    limit: Annotated[int, Query(ge=1, le=100_000, description="Most issues listed.")] = 1_000,
) -> QualityReport:
    """Machine-readable issues (check, kind, severity, nodes, details) plus a readable `text`
    summary. Duplicate candidates below the merge threshold are the merge proposals left by
    text ingestion. `check` narrows the issues, `summary` and `text` to those checks;
    `limit` caps the issues listed (`summary` still counts them all)."""
    report = await quality_report(client)
    if check:
        report = narrowed(report, check)
    return report.model_copy(update={"issues": report.issues[:limit]})
