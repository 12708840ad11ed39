"""``POST /v1/ingest`` and ``POST /v1/ingest/csv``."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, UploadFile

from services.api.deps import ClientDep, WriteScope
from services.extraction.spec_sheet import spec_sheet_batch
from services.ingest import writer
from services.ingest.csv_reader import CsvRejected, parse_csv, to_csv_paths
from services.ingest.models import IngestBatch, IngestResult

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
async def ingest_json(batch: IngestBatch, client: ClientDep) -> IngestResult:
    """Validate against the ontology and write in one transaction (batched `UNWIND … MERGE`).
    Idempotent: re-posting the same batch reports everything as unchanged."""
    return await writer.ingest(client, batch)


@router.post("/csv", response_model=IngestResult, responses=_ERRORS, summary="Ingest nodes and edges from CSV files")  # type: ignore[arg-type]
async def ingest_csv(
    client: ClientDep,
    nodes: Annotated[UploadFile | None, File(description="nodes.csv: id,label,<property>...")] = None,
    edges: Annotated[UploadFile | None, File(description="edges.csv: source,target,type,<property>...")] = None,
    spec_sheet: Annotated[UploadFile | None, File(description="A spec-sheet table, one row per entity")] = None,
    mapping: Annotated[UploadFile | None, File(description="YAML mapping of spec_sheet columns to properties")] = None,
) -> IngestResult:
    """Same semantics as `POST /v1/ingest`. Lists are `;`-separated; violations name row and column."""
    nodes_text = (await nodes.read()).decode("utf-8-sig") if nodes else None
    edges_text = (await edges.read()).decode("utf-8-sig") if edges else None
    try:
        batch = parse_csv(nodes_text, edges_text, client.queries.ontology)
        if spec_sheet is not None:  # units in headers/cells normalised with pint (services/extraction/spec_sheet.py)
            mapping_text = (await mapping.read()).decode("utf-8-sig") if mapping else None
            sheet = await spec_sheet_batch(client, (await spec_sheet.read()).decode("utf-8-sig"), mapping_text)
            batch = IngestBatch(nodes=[*batch.nodes, *sheet.nodes], edges=batch.edges)
        return await writer.ingest(client, batch)
    except CsvRejected as exc:
        raise writer.IngestRejected(exc.violations) from exc
    except writer.IngestRejected as exc:
        raise writer.IngestRejected(to_csv_paths(exc.violations)) from exc
