"""``GET /v1/quality``: the quality check of the stored knowledge (section 3.1.1)."""

from __future__ import annotations

from fastapi import APIRouter

from services.api.deps import ClientDep, ReadScope
from services.quality.checks import QualityReport
from services.quality.service import quality_report

router = APIRouter(prefix="/v1/quality", tags=["quality"], dependencies=[ReadScope])


@router.get(
    "",
    response_model=QualityReport,
    summary="Uniqueness, validity, consistency, dangling and orphan checks",
    responses={401: {"description": "No or unknown API key"}, 503: {"description": "Neo4j is unavailable"}},
)
async def get_quality(client: ClientDep) -> QualityReport:
    """Machine-readable issues (check, kind, severity, nodes, details) plus a readable `text`
    summary. Duplicate candidates below the merge threshold are the merge proposals left by
    text ingestion."""
    return await quality_report(client)
