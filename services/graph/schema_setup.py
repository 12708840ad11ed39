"""Constraints and indexes derived from the ontology, applied idempotently at start-up."""

from __future__ import annotations

from services.graph.queries import QueryLibrary, named

CONSTRAINT_BASE_ID = named("ddl/constraint_unique_base_id")
CONSTRAINT_ID = named("ddl/constraint_unique_id")
INDEX_NAME = named("ddl/index_name")
FULLTEXT = named("ddl/fulltext_name_description")
AWAIT_INDEXES = named("ddl/await_indexes")


def schema_statements(queries: QueryLibrary) -> list[str]:
    """Every DDL statement, in order: constraints, indexes, then a wait for them to be online."""
    statements = [queries.get(CONSTRAINT_BASE_ID)]
    for label in sorted(queries.ontology.labels):
        statements.append(queries.render(CONSTRAINT_ID, label=label))
        statements.append(queries.render(INDEX_NAME, label=label))
    statements.append(queries.get(FULLTEXT))
    statements.append(queries.get(AWAIT_INDEXES))
    return statements
