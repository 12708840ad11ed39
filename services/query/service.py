"""Runs a compiled rule query (Task_search_rule)."""

from __future__ import annotations

from services.graph.client import GraphClient
from services.nodes.models import NodeOut
from services.ontology import Ontology
from services.query.compiler import compile_rule_query
from services.query.models import Match, RuleQuery, RuleQueryResult


async def run_rule_query(client: GraphClient, query: RuleQuery, ontology: Ontology | None = None) -> RuleQueryResult:
    compiled = compile_rule_query(query, ontology or client.queries.ontology)
    rows = await client.read_heavy(compiled.cypher, **compiled.parameters)
    matches = [Match(nodes=[NodeOut(**node) for node in row["nodes"]]) for row in rows]
    return RuleQueryResult(
        matches=matches,
        count=len(matches),
        cypher=compiled.cypher if query.explain else None,
        parameters=compiled.parameters if query.explain else None,
    )
