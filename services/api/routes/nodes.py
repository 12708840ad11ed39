"""``GET /v1/nodes``, ``GET /v1/nodes/{id}``, ``GET /v1/nodes/{id}/neighbors``."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Path, Query

from services.api.deps import ClientDep, OntologyDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.graph.queries import MAX_DEPTH
from services.ingest.models import NODE_ID_PATTERN
from services.nodes import service
from services.nodes.models import Neighborhood, NodeOut, NodePage
from services.ontology import Ontology
from services.ontology.violations import ViolationError, VType, unknown_label, unknown_type

router = APIRouter(prefix="/v1/nodes", tags=["nodes"], dependencies=[ReadScope], route_class=JsonSchemaRoute)
NodeId = Annotated[str, Path(pattern=NODE_ID_PATTERN, examples=["resource:ur5"])]
_ERRORS: dict[int | str, dict[str, Any]] = {
    404: {"description": "No such node"},
    422: {"description": "Invalid parameter"},
}
# A cursor is a token this service issued for this query; no schema can say which.
_PAGE_ERRORS = {
    **_ERRORS,
    422: beyond_schema("Invalid parameter, or a cursor this service did not issue", VType.BAD_CURSOR),
}


@router.get(
    "", response_model=NodePage, responses=_PAGE_ERRORS, summary="Search nodes (fuzzy, by name and description)"
)
async def list_nodes(
    client: ClientDep,
    ontology: OntologyDep,
    label: Annotated[str | None, Query(description="Only this ontology label.", examples=["Component"])] = None,
    q: Annotated[str | None, Query(max_length=200, description="Fuzzy full-text query.", examples=["wrist"])] = None,
    limit: Annotated[int, Query(ge=1, le=200)] = 20,
    cursor: Annotated[str | None, Query(max_length=500, description="`next_cursor` of the previous page.")] = None,
) -> NodePage:
    _check_label(ontology, label)
    return await service.search(client, label=label, q=q, limit=limit, cursor=cursor)


@router.get("/{node_id}", response_model=NodeOut, responses=_ERRORS, summary="One node by id")
async def get_node(node_id: NodeId, client: ClientDep) -> NodeOut:
    return await service.get(client, node_id=node_id)


@router.get(
    "/{node_id}/neighbors", response_model=Neighborhood, responses=_ERRORS, summary="Neighbourhood up to 3 hops"
)
async def get_neighbors(
    node_id: NodeId,
    client: ClientDep,
    ontology: OntologyDep,
    types: Annotated[
        str | None,
        Query(
            max_length=2000,
            description="Comma-separated relationship types; all if omitted.",
            examples=["HAS_COMPONENT,HAS_PROPERTY"],
        ),
    ] = None,
    direction: Annotated[service.Direction, Query()] = "both",
    depth: Annotated[int, Query(ge=1, le=MAX_DEPTH)] = 1,
    limit: Annotated[int, Query(ge=1, le=1000, description="Most neighbours returned.")] = 200,
    edge_limit: Annotated[int, Query(ge=1, le=5000, description="Most edges among them returned.")] = 1000,
) -> Neighborhood:
    wanted = split_types(types or "")
    unknown = [t for t in wanted if t not in ontology.relationships]
    if unknown:
        raise ViolationError(unknown_type(("query", "types"), t, ontology.relationships) for t in unknown)
    return await service.neighbors(
        client, node_id=node_id, types=wanted, direction=direction, depth=depth, limit=limit, edge_limit=edge_limit
    )


def _check_label(ontology: Ontology, label: str | None) -> None:
    if label is not None and label not in ontology.labels:
        raise ViolationError([unknown_label(("query", "label"), label, ontology.labels)])


def split_types(text: str) -> list[str]:
    """``"A, B"`` -> ``["A", "B"]``; ``""`` -> all types. Spaces around a name are allowed, an
    empty name is not: the pattern the OpenAPI document gives for ``types`` says the same."""
    return [part.strip(" ") for part in text.split(",")] if text else []
