"""POST /v1/query: rule search compiled to parameterised Cypher, run on the real Neo4j."""

from __future__ import annotations

import neo4j
from fastapi.testclient import TestClient

from tests.api.test_nodes import CHAIN
from tests.conftest import count_graph

SPECS = {
    "nodes": [
        {
            "id": "r:ur5",
            "label": "Resource",
            "properties": {"name": "UR5", "payload_kg": 5.0, "reach_mm": 850.0, "dof": 6, "aliases": ["UR-5"]},
        },
        {
            "id": "r:ur3",
            "label": "Resource",
            "properties": {"name": "UR3", "payload_kg": 3.0, "reach_mm": 500.0, "dof": 6},
        },
        {
            "id": "r:ur10",
            "label": "Resource",
            "properties": {"name": "UR10", "payload_kg": 10.0, "reach_mm": 1300.0, "dof": 6},
        },
    ]
}


def test_task_search_rule_path(api: TestClient) -> None:
    api.post("/v1/ingest", json=CHAIN)
    body = {
        "start": {"label": "Component", "where": [{"property": "name", "op": "starts_with", "value": "wrist"}]},
        "hops": [{"types": ["HAS_PROPERTY"], "direction": "out", "node": {"label": "Task"}}],
        "explain": True,
    }
    result = api.post("/v1/query", json=body).json()
    assert [[n["id"] for n in m["nodes"]] for m in result["matches"]] == [["component:wrist_1", "task:rotate"]]
    assert "$p0" in result["cypher"] and "wrist" not in result["cypher"]
    two_hops = {
        "start": {"id": "resource:ur5"},
        "hops": [
            {"types": ["HAS_COMPONENT"], "node": {"label": "Component"}},
            {
                "types": ["HAS_COMPONENT"],
                "node": {"label": "Component", "where": [{"property": "name", "op": "=", "value": "elbow"}]},
            },
        ],
    }
    result = api.post("/v1/query", json=two_hops).json()
    assert [[n["id"] for n in m["nodes"]] for m in result["matches"]] == [
        ["resource:ur5", "component:shoulder", "component:elbow"]
    ]


def test_feature_conditions_every_operator(api: TestClient) -> None:
    api.post("/v1/ingest", json=SPECS)

    def ids(*conditions: dict[str, object]) -> list[str]:
        body = {"start": {"label": "Resource", "where": list(conditions)}}
        response = api.post("/v1/query", json=body)
        assert response.status_code == 200, response.text
        return sorted(n["id"] for m in response.json()["matches"] for n in m["nodes"])

    assert ids({"property": "payload_kg", "op": ">=", "value": 5}) == ["r:ur10", "r:ur5"]
    assert ids({"property": "payload_kg", "op": ">", "value": 5.0}) == ["r:ur10"]
    assert ids({"property": "reach_mm", "op": "<", "value": 850}) == ["r:ur3"]
    assert ids({"property": "reach_mm", "op": "<=", "value": 850}) == ["r:ur3", "r:ur5"]
    assert ids({"property": "name", "op": "!=", "value": "UR5"}) == ["r:ur10", "r:ur3"]
    assert ids({"property": "name", "op": "in", "value": ["UR3", "UR10"]}) == ["r:ur10", "r:ur3"]
    assert ids({"property": "name", "op": "contains", "value": "R1"}) == ["r:ur10"]
    assert ids({"property": "aliases", "op": "contains", "value": "UR-5"}) == ["r:ur5"]
    assert ids(
        {"property": "dof", "op": "=", "value": 6}, {"property": "name", "op": "starts_with", "value": "UR1"}
    ) == ["r:ur10"]


def test_invalid_rules_list_every_violation(api: TestClient) -> None:
    body = {
        "start": {
            "label": "Resource",
            "where": [
                {"property": "payload", "op": "=", "value": 1},
                {"property": "payload_kg", "op": "starts_with", "value": "5"},
                {"property": "dof", "op": "=", "value": "6"},
                {"property": "aliases", "op": "<", "value": "a"},
            ],
        },
        "hops": [
            {"types": ["HAS_FUNCTION"], "node": {"label": "TaskFunction"}},
            {"types": ["NOPE"], "node": {"label": "Nope"}},
        ],
    }
    response = api.post("/v1/query", json=body)
    assert response.status_code == 422
    assert [(v["path"], v["type"]) for v in response.json()["violations"]] == [
        ("start.where[0].property", "unknown_property"),
        ("start.where[1].op", "bad_operator"),
        ("start.where[2].value", "int_type"),
        ("start.where[3].op", "bad_operator"),
        ("hops[0].types", "impossible_path"),
        ("hops[1].types[0]", "unknown_type"),
        ("hops[1].node.label", "unknown_label"),
    ]
    assert api.post("/v1/query", json={"start": {}, "hops": [{}] * 5}).status_code == 422


def test_injection_attempts_are_rejected_or_inert(api: TestClient, clean_graph: neo4j.Driver) -> None:
    api.post("/v1/ingest", json=SPECS)
    attacks = [
        {"start": {"label": "Resource) DETACH DELETE n //"}},
        {"start": {"label": "Resource", "where": [{"property": "name` = 1 DETACH DELETE n //", "value": 1}]}},
        {"start": {"label": "Resource", "where": [{"property": "name", "op": "= 1 OR 1", "value": 1}]}},
        {"start": {"label": "Resource"}, "hops": [{"types": ["HAS_COMPONENT]->() DETACH DELETE n //"]}]},
        {"start": {"label": "Resource"}, "hops": [{"direction": "out]-() DELETE n //"}]},
        {"start": {"label": "Resource"}, "limit": "1; MATCH (n) DETACH DELETE n"},
    ]
    for attack in attacks:
        assert api.post("/v1/query", json=attack).status_code == 422, attack
    inert = {"start": {"label": "Resource", "where": [{"property": "name", "value": "x' OR 1=1 DETACH DELETE n //"}]}}
    response = api.post("/v1/query", json=inert)
    assert response.status_code == 200 and response.json()["count"] == 0
    by_id = {"start": {"id": "r:ur5' OR true //"}}
    assert api.post("/v1/query", json=by_id).status_code == 422  # ids follow the node-id pattern
    assert count_graph(clean_graph) == (3, 0)
