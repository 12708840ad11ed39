"""POST /v1/ingest against the real Neo4j: counts, idempotency, every bad-input case."""

from __future__ import annotations

import copy
from typing import Any

import neo4j
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.core.settings import Settings
from tests.conftest import READ_KEY, count_graph

BATCH: dict[str, Any] = {
    "nodes": [
        {"id": "resource:ur5", "label": "Resource", "properties": {"name": "UR5", "dof": 6, "payload_kg": 5.0}},
        {"id": "component:wrist_1", "label": "Component", "properties": {"name": "wrist 1", "joint_index": 3}},
        {"id": "task:rotate", "label": "Task", "properties": {"name": "rotate", "level": "subtask"}},
    ],
    "edges": [
        {
            "source": "resource:ur5",
            "target": "component:wrist_1",
            "type": "HAS_COMPONENT",
            "properties": {"weight": 1.0},
        },
        {"source": "component:wrist_1", "target": "task:rotate", "type": "HAS_PROPERTY"},
    ],
}


def counts(created: int = 0, updated: int = 0, unchanged: int = 0) -> dict[str, int]:
    return {"created": created, "updated": updated, "unchanged": unchanged}


def test_ingest_creates_then_is_idempotent(api: TestClient, clean_graph: neo4j.Driver) -> None:
    first = api.post("/v1/ingest", json=BATCH)
    assert first.status_code == 200, first.text
    assert first.json() == {"nodes": counts(created=3), "edges": counts(created=2)}
    again = api.post("/v1/ingest", json=BATCH)
    assert again.json() == {"nodes": counts(unchanged=3), "edges": counts(unchanged=2)}
    assert count_graph(clean_graph) == (3, 2)


def test_ingest_reports_updates(api: TestClient) -> None:
    api.post("/v1/ingest", json=BATCH)
    changed = copy.deepcopy(BATCH)
    changed["nodes"][0]["properties"]["payload_kg"] = 3
    changed["edges"][0]["properties"]["weight"] = 2.0
    body = api.post("/v1/ingest", json=changed).json()
    assert body == {"nodes": counts(updated=1, unchanged=2), "edges": counts(updated=1, unchanged=1)}
    node = api.get("/v1/nodes/resource:ur5").json()
    # An integer given for a float property is stored as a float.
    assert node["properties"]["payload_kg"] == 3.0 and isinstance(node["properties"]["payload_kg"], float)


def test_every_violation_is_listed_and_nothing_written(api: TestClient, clean_graph: neo4j.Driver) -> None:
    bad = {
        "nodes": [
            {"id": "a", "label": "Robot", "properties": {"name": "x"}},  # unknown label
            {"id": "b", "label": "Resource", "properties": {"name": "UR5", "dof": "six", "colour": "blue"}},
            {"id": "c", "label": "Task", "properties": {"name": "t", "level": "epic"}},
            {"id": "d", "label": "Task", "properties": {"description": "no name"}},
            {"id": "ok", "label": "TaskFunction", "properties": {"name": "assembly"}},
        ],
        "edges": [
            {"source": "ok", "target": "c", "type": "LIKES"},  # unknown type
            {"source": "ok", "target": "c", "type": "HAS_FUNCTION"},  # TaskFunction -> Task not allowed
            {"source": "c", "target": "ghost", "type": "HAS_FUNCTION"},  # dangling
            {"source": "c", "target": "ok", "type": "HAS_FUNCTION", "properties": {"weight": "heavy"}},
        ],
    }
    response = api.post("/v1/ingest", json=bad)
    assert response.status_code == 422
    assert response.headers["content-type"].startswith("application/problem+json")
    paths = {v["path"]: v["type"] for v in response.json()["violations"]}
    assert paths == {
        "nodes[0].label": "unknown_label",
        "nodes[1].properties.dof": "int_type",
        "nodes[1].properties.colour": "unknown_property",
        "nodes[2].properties.level": "literal_error",
        "nodes[3].properties.name": "missing",
        "edges[0].type": "unknown_type",
        "edges[1].source": "endpoint_not_allowed",
        "edges[1].target": "endpoint_not_allowed",
        "edges[2].target": "dangling_reference",
        "edges[3].properties.weight": "float_type",
    }
    assert list(paths) == sorted(paths, key=lambda p: (p.startswith("edges"), int(p.split("[")[1].split("]")[0])))
    # With the batch-only problems fixed, only the graph-side one is left.
    fixed = copy.deepcopy(bad)
    fixed["nodes"] = [n for n in bad["nodes"] if n["id"] in ("c", "ok")]
    fixed["nodes"][0]["properties"]["level"] = "task"
    fixed["edges"] = [bad["edges"][2], {"source": "c", "target": "ok", "type": "HAS_FUNCTION"}]
    response = api.post("/v1/ingest", json=fixed)
    assert response.status_code == 422
    assert [(v["path"], v["type"]) for v in response.json()["violations"]] == [
        ("edges[0].target", "dangling_reference")
    ]
    assert count_graph(clean_graph) == (0, 0)


def test_a_configuration_outside_the_marl_spec_range_is_refused(api: TestClient, clean_graph: neo4j.Driver) -> None:
    """A stored Configuration must build a marl_spec: a weight no trainer takes is a 422 at
    ingest, with the range in the message, not a 500 in a later /v1/configure."""
    node = {"id": "config:x", "label": "Configuration", "properties": {"name": "x", "reward_individual_weight": 60}}
    response = api.post("/v1/ingest", json={"nodes": [node]})
    assert response.status_code == 422
    [violation] = response.json()["violations"]
    assert violation["path"] == "nodes[0].properties.reward_individual_weight"
    assert violation["type"] == "less_than_equal" and "50" in violation["message"]
    assert count_graph(clean_graph) == (0, 0)


def test_an_edge_violation_rolls_back_the_nodes_written_meanwhile(api: TestClient, clean_graph: neo4j.Driver) -> None:
    """Nodes are written while the edges are still being checked (the writer overlaps the two);
    a violation found in the edge pass must still leave nothing behind."""
    batch = copy.deepcopy(BATCH)
    batch["edges"][0]["properties"] = {"weight": "heavy"}
    response = api.post("/v1/ingest", json=batch)
    assert response.status_code == 422
    assert [(v["path"], v["type"]) for v in response.json()["violations"]] == [
        ("edges[0].properties.weight", "float_type")
    ]
    assert count_graph(clean_graph) == (0, 0)
    assert api.post("/v1/ingest", json=BATCH).status_code == 200


def test_references_to_existing_nodes_are_checked(api: TestClient, clean_graph: neo4j.Driver) -> None:
    api.post("/v1/ingest", json=BATCH)
    follow_up = {
        "nodes": [{"id": "function:assembly", "label": "TaskFunction", "properties": {"name": "assembly"}}],
        "edges": [
            {"source": "task:rotate", "target": "function:assembly", "type": "HAS_FUNCTION"},
            {"source": "resource:ur5", "target": "function:assembly", "type": "HAS_FUNCTION"},
        ],
    }
    response = api.post("/v1/ingest", json=follow_up)
    assert response.status_code == 422
    assert [(v["path"], v["type"]) for v in response.json()["violations"]] == [
        ("edges[1].source", "endpoint_not_allowed")
    ]
    assert count_graph(clean_graph) == (3, 2)  # the valid node and edge were not written either
    del follow_up["edges"][1]
    assert api.post("/v1/ingest", json=follow_up).json()["edges"] == counts(created=1)


def test_label_of_existing_node_cannot_change(api: TestClient, clean_graph: neo4j.Driver) -> None:
    api.post("/v1/ingest", json=BATCH)
    relabel = {"nodes": [{"id": "task:rotate", "label": "TaskFunction", "properties": {"name": "rotate"}}]}
    response = api.post("/v1/ingest", json=relabel)
    assert response.status_code == 422
    assert response.json()["violations"][0]["type"] == "label_conflict"
    assert api.get("/v1/nodes/task:rotate").json()["label"] == "Task"


def test_duplicates_and_shape_errors(api: TestClient) -> None:
    dup = {"nodes": [BATCH["nodes"][0], BATCH["nodes"][0]], "edges": [BATCH["edges"][0]] * 2}
    paths = [v["path"] for v in api.post("/v1/ingest", json=dup).json()["violations"]]
    # wrist_1 is neither in the batch nor in the graph: the graph-side check reports it too.
    assert paths == ["nodes[1].id", "edges[0].target", "edges[1]"]
    shape = api.post("/v1/ingest", json={"nodes": [{"id": "bad id!", "label": "Task"}], "extra": 1})
    assert shape.status_code == 422
    assert {v["path"] for v in shape.json()["violations"]} == {"body.nodes[0].id", "body.extra"}
    nulls = api.post(
        "/v1/ingest", json={"nodes": [{"id": "n", "label": "Task", "properties": {"name": "n", "kind": None}}]}
    )
    assert [v["type"] for v in nulls.json()["violations"]] == ["null_value"]


def test_batch_limit_gives_413(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    settings = neo4j_settings.model_copy(update={"ingest_max_items": 4})
    with TestClient(create_app(settings), headers={"X-API-Key": "test-write-key"}) as client:
        response = client.post("/v1/ingest", json=BATCH)
    assert response.status_code == 413
    assert "limit is 4" in response.json()["detail"]
    assert count_graph(clean_graph) == (0, 0)


def test_ingest_batches_across_many_unwind_chunks(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    settings = neo4j_settings.model_copy(update={"ingest_batch_size": 7})
    nodes = [{"id": f"t{i}", "label": "Task", "properties": {"name": f"task {i}"}} for i in range(50)]
    edges = [{"source": f"t{i}", "target": f"t{i + 1}", "type": "HAS_SUBTASK"} for i in range(49)]
    with TestClient(create_app(settings), headers={"X-API-Key": "test-write-key"}) as client:
        body = client.post("/v1/ingest", json={"nodes": nodes, "edges": edges}).json()
    assert body == {"nodes": counts(created=50), "edges": counts(created=49)}
    assert count_graph(clean_graph) == (50, 49)


def test_auth_scopes(api: TestClient) -> None:
    assert api.post("/v1/ingest", json=BATCH, headers={"X-API-Key": ""}).status_code == 401
    assert api.post("/v1/ingest", json=BATCH, headers={"X-API-Key": "nope"}).status_code == 401
    forbidden = api.post("/v1/ingest", json=BATCH, headers={"X-API-Key": READ_KEY})
    assert forbidden.status_code == 403
    assert forbidden.headers["content-type"].startswith("application/problem+json")
    assert api.get("/v1/nodes", headers={"X-API-Key": READ_KEY}).status_code == 200


def test_a_property_new_to_an_existing_edge_or_node_is_an_update(api: TestClient, clean_graph: neo4j.Driver) -> None:
    """An absent property compares as null in Cypher; it must count as a change, not as
    neither changed nor unchanged (which made the writer retry and then answer 500)."""
    api.post("/v1/ingest", json=BATCH)
    added = {
        "nodes": [{"id": "task:rotate", "label": "Task", "properties": {"name": "rotate", "kind": "rotate"}}],
        "edges": [
            {
                "source": "component:wrist_1",
                "target": "task:rotate",
                "type": "HAS_PROPERTY",
                "properties": {"confidence": 0.7},
            }
        ],
    }
    response = api.post("/v1/ingest", json=added)
    assert response.status_code == 200, response.text
    assert response.json() == {"nodes": counts(updated=1), "edges": counts(updated=1)}
    assert api.post("/v1/ingest", json=added).json() == {"nodes": counts(unchanged=1), "edges": counts(unchanged=1)}
