"""The rule compiler, without a database: what Cypher and parameters it produces, and
that every violation comes back with a structured path."""

from __future__ import annotations

import pytest

from services.ontology import get_ontology
from services.ontology.violations import ViolationError
from services.query.compiler import compile_rule_query
from services.query.models import RuleQuery

ONTOLOGY = get_ontology()


def compiled(body: dict[str, object]):  # type: ignore[no-untyped-def]
    return compile_rule_query(RuleQuery.model_validate(body), ONTOLOGY)


def test_a_path_compiles_to_one_parameterised_statement() -> None:
    query = compiled(
        {
            "start": {"label": "Component", "where": [{"property": "name", "op": "starts_with", "value": "wrist"}]},
            "hops": [{"types": ["HAS_PROPERTY"], "direction": "out", "node": {"label": "Task"}}],
            "limit": 7,
        }
    )
    assert query.cypher.splitlines()[0] == "MATCH (n0:IkgNode:`Component`)-[r1:`HAS_PROPERTY`]->(n1:IkgNode:`Task`)"
    assert "n0.`name` STARTS WITH $p0" in query.cypher
    assert query.cypher.endswith("LIMIT $p1")
    assert query.parameters == {"p0": "wrist", "p1": 7}
    assert "wrist" not in query.cypher


@pytest.mark.parametrize(
    ("op", "value", "clause"),
    [
        ("=", 5.0, "n0.`payload_kg` = $p0"),
        ("!=", 5, "n0.`payload_kg` <> $p0"),
        (">=", 5, "n0.`payload_kg` >= $p0"),
        ("in", [3.0, 5.0], "n0.`payload_kg` IN $p0"),
    ],
)
def test_operators_on_a_float_property(op: str, value: object, clause: str) -> None:
    query = compiled({"start": {"label": "Resource", "where": [{"property": "payload_kg", "op": op, "value": value}]}})
    assert clause in query.cypher


def test_contains_on_a_list_property_tests_membership() -> None:
    query = compiled(
        {"start": {"label": "Resource", "where": [{"property": "aliases", "op": "contains", "value": "UR-5"}]}}
    )
    assert "$p0 IN n0.`aliases`" in query.cypher


def test_directions_and_untyped_hops() -> None:
    query = compiled({"start": {"id": "a"}, "hops": [{"direction": "in"}, {"direction": "both"}]})
    assert query.cypher.splitlines()[0] == "MATCH (n0:IkgNode)<-[r1]-(n1:IkgNode)-[r2]-(n2:IkgNode)"
    assert query.parameters["p0"] == "a"


def test_every_violation_has_a_structured_path() -> None:
    with pytest.raises(ViolationError) as error:
        compiled(
            {
                "start": {
                    "label": "Resource",
                    "where": [
                        {"property": "colour", "value": "red"},
                        {"property": "dof", "op": "contains", "value": 1},
                        {"property": "dof", "value": 2**63},
                    ],
                },
                "hops": [{"types": ["NOPE", "HAS_COMPONENT"], "node": {"label": "Robot"}}],
            }
        )
    got = [(v.loc, v.type) for v in error.value.violations]
    assert got == [
        (("start", "where", 0, "property"), "unknown_property"),
        (("start", "where", 1, "op"), "bad_operator"),
        (("start", "where", 2, "value"), "less_than_equal"),
        (("hops", 0, "types", 0), "unknown_type"),
        (("hops", 0, "node", "label"), "unknown_label"),
    ]
    assert error.value.violations[0].path == "start.where[0].property"
    assert error.value.title == "Invalid rule query"
