"""``POST /v1/ingest/text``: manufacturing text in, typed nodes and edges with provenance out."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, BackgroundTasks, HTTPException, Response

from services.api.deps import ClientDep, RefreshDep, WriteScope
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.api.routes.ingest import _ERRORS
from services.extraction.errors import ModelNotInstalled
from services.extraction.models import TextIngestRequest, TextIngestResponse
from services.extraction.service import TooManyDocuments, ingest_text
from services.ontology.violations import VType

router = APIRouter(prefix="/v1/ingest", tags=["ingest"], dependencies=[WriteScope], route_class=JsonSchemaRoute)

_TEXT_ERRORS: dict[int | str, dict[str, Any]] = {
    **_ERRORS,
    413: {
        "description": "More documents than `IKG_EXTRACTION_MAX_DOCUMENTS`, or more nodes+edges than the ingest limit"
    },
    422: {
        **_ERRORS[422],
        **beyond_schema(
            "Empty, duplicate or over-long documents, or (with `IKG_EXTRACTION_CONFLICT_POLICY=refuse`) a "
            "value that contradicts the graph; each with its path; nothing was written",
            VType.DUPLICATE,
            "conflict",
        ),
    },
    429: {"description": "Every extraction worker is busy; see Retry-After"},
    503: {"description": "Neo4j is unavailable, or the configured spaCy pipeline is not installed"},
    504: {
        "description": "A document's extraction ran past `IKG_EXTRACTION_DOCUMENT_TIMEOUT_S` (the problem "
        "names it); nothing was written"
    },
}


@router.post(
    "/text",
    response_model=TextIngestResponse,
    responses=_TEXT_ERRORS,  # type: ignore[arg-type]
    summary="Extract knowledge from text and ingest it",
)
async def ingest_text_route(
    request: TextIngestRequest, client: ClientDep, refresher: RefreshDep, background: BackgroundTasks
) -> Response:
    """Named entities from the domain term corpus (ontology vocabulary, graph names, curated
    manufacturing terms), relations typed by the ontology, attributes normalised to SI,
    entity resolution against the graph, and provenance (document, span, extractor,
    confidence) on every node and edge. `dry_run: true` returns the batch without writing;
    otherwise it goes through the same validated, transactional ingest as `POST /v1/ingest`."""
    try:
        answer = await ingest_text(client, request)
    except TooManyDocuments as exc:
        raise HTTPException(413, str(exc)) from exc
    except ModelNotInstalled as exc:
        raise HTTPException(503, str(exc)) from exc
    background.add_task(refresher.after_ingest, answer.result)
    return Response(answer.body, media_type="application/json")
