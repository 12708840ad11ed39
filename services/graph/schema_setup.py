"""Constraints, indexes and tokens derived from the ontology, applied idempotently at start-up."""

from __future__ import annotations

from typing import Any

from services.graph.queries import QueryLibrary, named
from services.ontology.model import BASE_LABEL, Ontology

CONSTRAINT_BASE_ID = named("ddl/constraint_unique_base_id")
CONSTRAINT_ID = named("ddl/constraint_unique_id")
INDEX_NAME = named("ddl/index_name")
FULLTEXT = named("ddl/fulltext_name_description")
DECLARE_TOKENS = named("ddl/declare_tokens")
AWAIT_INDEXES = named("ddl/await_indexes")


def ontology_tokens(ontology: Ontology) -> dict[str, list[str]]:
    """Every label, relationship type and property key the ontology declares (sorted)."""
    keys = {"id"} | {p for spec in ontology.labels.values() for p in spec.properties}
    keys |= {p for spec in ontology.relationships.values() for p in spec.properties}
    return {
        "labels": sorted({BASE_LABEL, *ontology.labels}),
        "relationship_types": sorted(ontology.relationships),
        "property_keys": sorted(keys),
    }


def schema_statements(queries: QueryLibrary) -> list[tuple[str, dict[str, Any]]]:
    """Every DDL statement with its parameters, in order: constraints, indexes, the
    ontology's tokens, then a wait for the indexes to be online."""
    statements: list[tuple[str, dict[str, Any]]] = [(queries.get(CONSTRAINT_BASE_ID), {})]
    for label in sorted(queries.ontology.labels):
        statements.append((queries.render(CONSTRAINT_ID, label=label), {}))
        statements.append((queries.render(INDEX_NAME, label=label), {}))
    statements.append((queries.get(FULLTEXT), {}))
    statements.append((queries.get(DECLARE_TOKENS), ontology_tokens(queries.ontology)))
    statements.append((queries.get(AWAIT_INDEXES), {}))
    return statements
