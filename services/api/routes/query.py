"""``POST /v1/query``: rule-based search (Task_search_rule of Algorithm 1)."""

from __future__ import annotations

from fastapi import APIRouter

from services.api.deps import ClientDep, OntologyDep, ReadScope
from services.query.models import RuleQuery, RuleQueryResult
from services.query.service import run_rule_query

router = APIRouter(prefix="/v1/query", tags=["query"], dependencies=[ReadScope])


@router.post(
    "",
    response_model=RuleQueryResult,
    summary="Rule-based search: structural + feature conditions",
    responses={
        401: {"description": "No or unknown API key"},
        422: {"description": "Unknown label/type/property, wrong operator or value type; every violation listed"},
        503: {"description": "Neo4j is unavailable; see Retry-After"},
    },
)
async def rule_query(query: RuleQuery, client: ClientDep, ontology: OntologyDep) -> RuleQueryResult:
    """A path of allow-listed labels and relationship types (up to 4 hops) with typed
    property comparisons (`= != < <= > >= in contains starts_with`), compiled to one
    parameterised Cypher statement. Set `explain` to see it."""
    return await run_rule_query(client, query, ontology)
