"""Every statement in cypher/ compiles on the real Neo4j (EXPLAIN), and placeholders
only take allow-listed values."""

from __future__ import annotations

import re
import uuid
from pathlib import Path

import neo4j
import pytest
import yaml

from services.core.settings import Settings
from services.graph.queries import QueryLibrary, get_queries
from services.graph.schema_setup import schema_statements
from services.ontology.model import DEFAULT_ONTOLOGY_PATH, load_ontology
from tests.conftest import wipe

QUERIES = get_queries()
# Sample values for placeholders, all from the allow-lists.
SAMPLE = {
    "label": "Task",
    "rel_type": "HAS_SUBTASK",
    "rel_types": ["HAS_SUBTASK", "HAS_COMPONENT"],
    "depth": 3,
    "direction": "both",
}
PLACEHOLDER_ARGS = {
    "label": ("label",),
    "name": ("label",),
    "rel_type": ("rel_type",),
    "rel_types": ("rel_types",),
    "depth": ("depth",),
    "left": ("direction",),
    "right": ("direction",),
}


def rendered(name: str) -> str:
    needed = {arg for p in QUERIES.placeholders(name) for arg in PLACEHOLDER_ARGS[p]}
    return QUERIES.render(name, **{k: SAMPLE[k] for k in needed})  # type: ignore[arg-type]


@pytest.mark.parametrize("name", [n for n in QUERIES.names() if not n.startswith("ddl/")])
def test_explain_every_statement(name: str, sync_driver: neo4j.Driver, neo4j_settings: Settings) -> None:
    with sync_driver.session(database=neo4j_settings.neo4j_database) as session:
        summary = session.run("EXPLAIN " + rendered(name)).consume()
    assert summary.plan is not None


def test_ddl_is_idempotent_and_complete(sync_driver: neo4j.Driver, neo4j_settings: Settings) -> None:
    with sync_driver.session(database=neo4j_settings.neo4j_database) as session:
        for _ in range(2):
            for statement, params in schema_statements(QUERIES):
                session.run(statement, params).consume()
        constraints = {r["name"] for r in session.run("SHOW CONSTRAINTS YIELD name")}
        indexes = {r["name"]: r["type"] for r in session.run("SHOW INDEXES YIELD name, type")}
    for label in QUERIES.ontology.labels:
        snake = "".join("_" + c.lower() if c.isupper() else c for c in label).lstrip("_")
        assert f"ikg_{snake}_unique_id" in constraints
        assert f"ikg_{snake}_name" in indexes
    assert "ikg_node_unique_id" in constraints
    assert indexes["ikg_name_description"] == "FULLTEXT"


UNKNOWN_TOKEN = {"01N50": "label", "01N51": "relationship type", "01N52": "property key"}
TOKEN = re.compile(r"`([^`]+)` does not exist")
EMBEDDING_KEYS = {"embedding", "embedding_version", "embedding_degree", "text_embedding"}
"""Written by services.embedding on every node it embeds, outside the ontology's properties
(not client-settable): they exist from the first training on."""


def unknown_tokens(summary: neo4j.ResultSummary) -> set[str]:
    """Labels, types and property keys the plan warns do not exist."""
    found = [s.status_description for s in summary.gql_status_objects if s.gql_status in UNKNOWN_TOKEN]
    return set(TOKEN.findall(" ".join(found)))


def test_ddl_declares_the_tokens_of_the_ontology(
    sync_driver: neo4j.Driver, neo4j_settings: Settings, tmp_path: Path
) -> None:
    """A property and a relationship type nothing has ever used are unknown to a query
    before the DDL and known after it (fresh names: the store keeps every token it saw)."""
    fresh = f"p_{uuid.uuid4().hex[:12]}"
    data = yaml.safe_load(DEFAULT_ONTOLOGY_PATH.read_text(encoding="utf-8"))
    data["labels"]["Policy"]["properties"][fresh] = {"type": "string"}
    data["relationships"][fresh.upper()] = {"from": ["Policy"], "to": ["Policy"]}
    path = tmp_path / "ontology.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    queries = QueryLibrary(ontology=load_ontology(path))
    probe = f"EXPLAIN MATCH (p:Policy)-[:{fresh.upper()}]->(:Policy) WHERE p.{fresh} IS NULL RETURN p"
    with sync_driver.session(database=neo4j_settings.neo4j_database) as session:
        before = unknown_tokens(session.run(probe).consume())
        for statement, params in schema_statements(queries):
            session.run(statement, params).consume()
        after = unknown_tokens(session.run(probe).consume())
    assert before == {fresh, fresh.upper()}
    assert after == set()


def test_every_statement_names_only_declared_tokens(sync_driver: neo4j.Driver, neo4j_settings: Settings) -> None:
    """After the DDL, no statement plans with a "does not exist" warning on an empty graph:
    every label, type and property key a query names is declared by the ontology."""
    wipe(sync_driver, neo4j_settings.neo4j_database)
    unknown: dict[str, list[str]] = {}
    with sync_driver.session(database=neo4j_settings.neo4j_database) as session:
        for statement, params in schema_statements(QUERIES):
            session.run(statement, params).consume()
        for name in (n for n in QUERIES.names() if not n.startswith("ddl/")):
            summary = session.run("EXPLAIN " + rendered(name)).consume()
            tokens = unknown_tokens(summary) - EMBEDDING_KEYS
            if tokens:
                unknown[name] = sorted(tokens)
    assert unknown == {}


@pytest.mark.parametrize(
    "kwargs",
    [
        {"label": "Task) DETACH DELETE n //"},
        {"label": "IkgNode"},
        {"rel_types": ["HAS_SUBTASK|KNOWS"]},
        {"depth": 4},
        {"depth": "1..9"},
        {"direction": "-->"},
    ],
)
def test_placeholders_refuse_anything_off_the_allow_list(kwargs: dict[str, object]) -> None:
    with pytest.raises(ValueError):
        QUERIES.render("nodes/neighbor_level" if "label" not in kwargs else "ingest/merge_nodes", **kwargs)  # type: ignore[arg-type]


def test_get_refuses_templates_and_bad_names() -> None:
    with pytest.raises(ValueError):
        QUERIES.get("ingest/merge_nodes")
    with pytest.raises(KeyError):
        QUERIES.get("../pyproject")
