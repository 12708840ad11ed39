"""``POST /v1/ingest`` and ``POST /v1/ingest/csv``."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, BackgroundTasks, File, UploadFile
from starlette.concurrency import run_in_threadpool

from services.api.deps import ClientDep, OntologyDep, RefreshDep, SettingsDep, WriteScope
from services.extraction.spec_sheet import spec_sheet_batch
from services.ingest import writer
from services.ingest.csv_reader import parse_csv, to_csv_locations
from services.ingest.models import IngestBatch, IngestResult
from services.ontology.violations import BATCH_REJECTED, Violation, ViolationError, VType

router = APIRouter(prefix="/v1/ingest", tags=["ingest"], dependencies=[WriteScope])

_ERRORS = {
    401: {"description": "No or unknown API key"},
    403: {"description": "The key has read scope only"},
    413: {"description": "More nodes+edges than `IKG_INGEST_MAX_ITEMS`"},
    422: {
        "description": "Every violation, with its JSON path; nothing was written",
        "content": {
            "application/problem+json": {
                "example": {
                    "type": "about:blank",
                    "title": "Batch violates the ontology",
                    "status": 422,
                    "detail": "2 violation(s); nothing was written",
                    "violations": [
                        {
                            "path": "nodes[0].properties.payload_kg",
                            "message": "Input should be a valid number",
                            "type": "float_type",
                        },
                        {
                            "path": "edges[0].target",
                            "message": "dangling reference: no node 'x' in the batch or the graph",
                            "type": "dangling_reference",
                        },
                    ],
                }
            }
        },
    },
    503: {"description": "Neo4j is unavailable; see Retry-After"},
}


@router.post("", response_model=IngestResult, responses=_ERRORS, summary="Ingest a batch of nodes and edges")  # type: ignore[arg-type]
async def ingest_json(
    batch: IngestBatch, client: ClientDep, ontology: OntologyDep, refresher: RefreshDep, background: BackgroundTasks
) -> IngestResult:
    """Validate against the ontology and write in one transaction (batched `UNWIND … MERGE`).
    Idempotent: re-posting the same batch reports everything as unchanged. A write that
    changed the graph queues a debounced refresh of the embeddings it made stale."""
    result = await writer.ingest(client, batch, ontology=ontology)
    background.add_task(refresher.after_ingest, result)
    return result


_CSV_ERRORS: dict[int | str, dict[str, Any]] = {
    **_ERRORS,  # type: ignore[dict-item]
    429: {"description": "Every worker for spec sheets is busy; see Retry-After"},
    504: {"description": "The spec sheet's parsing ran past `IKG_EXTRACTION_DOCUMENT_TIMEOUT_S`; nothing was written"},
}


@router.post(
    "/csv", response_model=IngestResult, responses=_CSV_ERRORS, summary="Ingest nodes and edges from CSV files"
)
async def ingest_csv(
    client: ClientDep,
    ontology: OntologyDep,
    settings: SettingsDep,
    refresher: RefreshDep,
    background: BackgroundTasks,
    nodes: Annotated[UploadFile | None, File(description="nodes.csv: id,label,<property>...")] = None,
    edges: Annotated[UploadFile | None, File(description="edges.csv: source,target,type,<property>...")] = None,
    spec_sheet: Annotated[UploadFile | None, File(description="A spec-sheet table, one row per entity")] = None,
    mapping: Annotated[UploadFile | None, File(description="YAML mapping of spec_sheet columns to properties")] = None,
) -> IngestResult:
    """Same semantics as `POST /v1/ingest`. Files are UTF-8; lists are `;`-separated;
    violations name row and column. Rows are read as a stream up to `IKG_INGEST_MAX_ITEMS`."""
    batch = await run_in_threadpool(
        parse_csv,
        nodes.file if nodes else None,
        edges.file if edges else None,
        ontology,
        max_rows=settings.ingest_max_items,
    )
    try:
        if spec_sheet is not None:  # units in headers/cells normalised with pint (services/extraction/spec_sheet.py)
            sheet_text = _utf8(await spec_sheet.read(), "spec_sheet")
            mapping_text = _utf8(await mapping.read(), "mapping") if mapping else None
            sheet = await spec_sheet_batch(client, sheet_text, mapping_text)
            batch = IngestBatch(nodes=[*batch.nodes, *sheet.nodes], edges=batch.edges)
        result = await writer.ingest(client, batch, ontology=ontology)
    except ViolationError as exc:
        raise to_csv_locations(exc) from exc
    background.add_task(refresher.after_ingest, result)
    return result


def _utf8(raw: bytes, file: str) -> str:
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ViolationError(
            [Violation((file,), f"not UTF-8: bad byte at offset {exc.start}", VType.NOT_UTF8)], title=BATCH_REJECTED
        ) from exc
