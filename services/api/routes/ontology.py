"""``GET /v1/ontology``: the allow-list clients build batches and rule queries from."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from services.api.deps import OntologyDep, ReadScope
from services.api.json_body import JsonSchemaRoute

router = APIRouter(prefix="/v1/ontology", tags=["ontology"], dependencies=[ReadScope], route_class=JsonSchemaRoute)


@router.get("", summary="Labels, relationship types, endpoint labels and typed properties")
async def get_ontology(ontology: OntologyDep) -> dict[str, Any]:
    """`owned: true` marks what the service manages itself: no ingest may set it."""

    def props(specs: dict[str, Any]) -> dict[str, Any]:
        return {
            name: {"type": s.type, "required": s.required, "enum": list(s.enum) if s.enum else None, "owned": s.owned}
            for name, s in specs.items()
        }

    return {
        "version": ontology.version,
        "labels": {
            n: {"description": s.description, "owned": s.owned, "properties": props(s.properties)}
            for n, s in ontology.labels.items()
        },
        "relationships": {
            n: {
                "description": s.description,
                "from": sorted(s.from_labels),
                "to": sorted(s.to_labels),
                "owned": s.owned,
                "properties": props(s.properties),
            }
            for n, s in ontology.relationships.items()
        },
    }
