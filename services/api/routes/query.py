"""``POST /v1/query``: rule-based search (Task_search_rule of Algorithm 1)."""

from __future__ import annotations

from fastapi import APIRouter

from services.api.deps import ClientDep, OntologyDep, ReadScope
from services.api.json_body import JsonSchemaRoute
from services.api.openapi import beyond_schema
from services.ontology.violations import VType
from services.query.compiler import VALUE_CHECKS
from services.query.models import RuleQuery, RuleQueryResult
from services.query.service import run_rule_query

# What a condition may name, with which operator and value, depends on the label (or the
# relationship types) it is on, and a path must be one some ontology edge can connect:
# a schema-valid query can still break these. The value is compared with the property's
# type, so its checks come back as pydantic's (int_type, literal_error, ...).
QUERY_RULES = (
    VType.UNKNOWN_PROPERTY,
    VType.BAD_OPERATOR,
    VType.IMPOSSIBLE_PATH,
    *VALUE_CHECKS,
)
router = APIRouter(prefix="/v1/query", tags=["query"], dependencies=[ReadScope], route_class=JsonSchemaRoute)


@router.post(
    "",
    response_model=RuleQueryResult,
    summary="Rule-based search: structural + feature conditions",
    responses={
        422: beyond_schema(
            "Unknown label/type/property, wrong operator or value type; every violation listed",
            *QUERY_RULES,
        ),
    },
)
async def rule_query(query: RuleQuery, client: ClientDep, ontology: OntologyDep) -> RuleQueryResult:
    """A path of allow-listed labels and relationship types (up to 4 hops) with typed
    property comparisons (`= != < <= > >= in contains starts_with`), compiled to one
    parameterised Cypher statement. Set `explain` to see it."""
    return await run_rule_query(client, query, ontology)
