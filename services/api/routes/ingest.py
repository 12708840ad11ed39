"""``POST /v1/ingest`` and ``POST /v1/ingest/csv``."""

from __future__ import annotations

import io
from typing import IO, Annotated, Any

from fastapi import APIRouter, BackgroundTasks, File, UploadFile
from starlette.concurrency import run_in_threadpool

from services.api.deps import ClientDep, OntologyDep, RefreshDep, SettingsDep, WriteScope
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.extraction.spec_sheet import spec_sheet_batch
from services.ingest import writer
from services.ingest.csv_reader import parse_csv, to_csv_locations
from services.ingest.models import IngestBatch, IngestResult
from services.ontology.violations import BATCH_REJECTED, Violation, ViolationError, VType

router = APIRouter(prefix="/v1/ingest", tags=["ingest"], dependencies=[WriteScope], route_class=JsonSchemaRoute)

# A batch valid against the schema can still break these: an id twice in the batch, an
# edge to a node neither in the batch nor in the graph, an endpoint whose label (in the
# batch or the graph) the type does not allow, a label change, an edge to a node the
# service owns.
BATCH_RULES = (
    VType.DUPLICATE,
    VType.DANGLING_REFERENCE,
    VType.ENDPOINT_NOT_ALLOWED,
    VType.LABEL_CONFLICT,
    VType.SERVICE_OWNED,
)
_ERRORS: dict[int | str, dict[str, Any]] = {
    403: {"description": "The key has read scope only"},
    413: {"description": "More nodes+edges than `IKG_INGEST_MAX_ITEMS`"},
    422: {
        **beyond_schema("Every violation, with its JSON path; nothing was written", *BATCH_RULES),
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
}
_CSV_ERRORS: dict[int | str, dict[str, Any]] = {
    **_ERRORS,
    # The parts are files: no JSON Schema describes their content (UTF-8, the columns, the cells).
    422: {
        **_ERRORS[422],
        **beyond_schema("Every violation, located by file, row and column; nothing was written", "*"),
    },
    429: {"description": "Every worker for spec sheets is busy; see Retry-After"},
    504: {"description": "The spec sheet's parsing ran past its time bound; nothing was written"},
}


@router.post("", response_model=IngestResult, responses=_ERRORS, summary="Ingest a batch of nodes and edges")
async def ingest_json(
    batch: IngestBatch, client: ClientDep, ontology: OntologyDep, refresher: RefreshDep, background: BackgroundTasks
) -> IngestResult:
    """Validate against the ontology and write in one transaction (batched `UNWIND … MERGE`).
    Idempotent: re-posting the same batch reports everything as unchanged. A write that
    changed the graph queues a debounced refresh of the embeddings it made stale."""
    result = await writer.ingest(client, batch, ontology=ontology)
    background.add_task(refresher.after_ingest, result)
    return result


# A multipart part is a file (with a filename) or a plain field; the OpenAPI schema of a
# binary part allows both, so both are read the same way.
Part = UploadFile | str | None


@router.post(
    "/csv", response_model=IngestResult, responses=_CSV_ERRORS, summary="Ingest nodes and edges from CSV files"
)
async def ingest_csv(
    client: ClientDep,
    ontology: OntologyDep,
    settings: SettingsDep,
    refresher: RefreshDep,
    background: BackgroundTasks,
    nodes: Annotated[Part, File(description="nodes.csv: id,label,<property>...")] = None,
    edges: Annotated[Part, File(description="edges.csv: source,target,type,<property>...")] = None,
    spec_sheet: Annotated[Part, File(description="A spec-sheet table, one row per entity")] = None,
    mapping: Annotated[Part, File(description="YAML mapping of spec_sheet columns to properties")] = None,
) -> IngestResult:
    """Same semantics as `POST /v1/ingest`. Files are UTF-8; lists are `;`-separated;
    violations name row and column. Rows are read as a stream up to `IKG_INGEST_MAX_ITEMS`."""
    batch = await run_in_threadpool(
        parse_csv, _stream(nodes), _stream(edges), ontology, max_rows=settings.ingest_max_items
    )
    try:
        if spec_sheet is not None:  # units in headers/cells normalised with pint (services/extraction/spec_sheet.py)
            sheet_text = _utf8(await _read(spec_sheet), "spec_sheet")
            mapping_text = _utf8(await _read(mapping), "mapping") if mapping is not None else None
            sheet = await spec_sheet_batch(client, sheet_text, mapping_text)
            batch = IngestBatch(nodes=[*batch.nodes, *sheet.nodes], edges=batch.edges)
        result = await writer.ingest(client, batch, ontology=ontology)
    except ViolationError as exc:
        raise to_csv_locations(exc) from exc
    background.add_task(refresher.after_ingest, result)
    return result


def _stream(part: Part) -> IO[bytes] | None:
    if part is None:
        return None
    return io.BytesIO(part.encode("utf-8")) if isinstance(part, str) else part.file


async def _read(part: UploadFile | str) -> bytes:
    # A file part arrives as Starlette's UploadFile, which FastAPI's subclasses: test for text.
    return part.encode("utf-8") if isinstance(part, str) else await part.read()


def _utf8(raw: bytes, file: str) -> str:
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ViolationError(
            [Violation((file,), f"not UTF-8: bad byte at offset {exc.start}", VType.NOT_UTF8)], title=BATCH_REJECTED
        ) from exc
