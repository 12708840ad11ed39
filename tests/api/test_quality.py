"""GET /v1/quality over the real Neo4j: one test per kind of defect, and the seed is clean
of errors."""

from __future__ import annotations

import neo4j
from fastapi.testclient import TestClient

from tests.conftest import READ_KEY


def kinds(api: TestClient) -> dict[str, list[list[str]]]:
    response = api.get("/v1/quality", headers={"X-API-Key": READ_KEY})
    assert response.status_code == 200, response.text
    out: dict[str, list[list[str]]] = {}
    for issue in response.json()["issues"]:
        out.setdefault(issue["kind"], []).append(issue["nodes"])
    return out


def ingest(api: TestClient, nodes: list[dict], edges: list[dict] | None = None) -> None:  # type: ignore[type-arg]
    response = api.post("/v1/ingest", json={"nodes": nodes, "edges": edges or []})
    assert response.status_code == 200, response.text


def test_requires_a_key(api: TestClient) -> None:
    assert api.get("/v1/quality", headers={"X-API-Key": ""}).status_code == 401


def test_uniqueness_duplicate_candidates(api: TestClient) -> None:
    ingest(
        api,
        [
            {"id": "r:a", "label": "Resource", "properties": {"name": "UR5"}},
            {"id": "r:b", "label": "Resource", "properties": {"name": "UR-5 arm"}},
        ],
    )
    assert ["r:a", "r:b"] in kinds(api)["duplicate_candidate"]


def test_validity_violations_in_stored_data(api: TestClient, clean_graph: neo4j.Driver) -> None:
    # Written around the validated ingest on purpose: data that got in some other way.
    clean_graph.execute_query("CREATE (:IkgNode:Resource {id: 'r:bad', name: 'UR5', dof: 'six', colour: 'red'})")
    clean_graph.execute_query("CREATE (:IkgNode:Task:Resource {id: 't:two', name: 'two labels'})")
    found = kinds(api)
    assert found["property_violation"] == [["r:bad"], ["r:bad"]]
    assert found["bad_labels"] == [["t:two"]]


def test_consistency_conflicting_payloads_of_one_model(api: TestClient) -> None:
    ingest(
        api,
        [
            {
                "id": "r:1",
                "label": "Resource",
                "properties": {"name": "Cell robot 1", "model": "UR5", "payload_kg": 5.0},
            },
            {
                "id": "r:2",
                "label": "Resource",
                "properties": {"name": "Cell robot 2", "model": "UR5", "payload_kg": 3.0},
            },
        ],
    )
    assert kinds(api)["conflicting_values"] == [["r:1", "r:2"]]


def test_consistency_contradictory_constraints(api: TestClient) -> None:
    ingest(
        api,
        [
            {"id": "t:1", "label": "Task", "properties": {"name": "Unscrew"}},
            {"id": "t:2", "label": "Task", "properties": {"name": "Lift"}},
            {
                "id": "e:cold",
                "label": "EnvironmentFactor",
                "properties": {"name": "cold", "kind": "temperature", "value_max": 280.0},
            },
            {
                "id": "e:hot",
                "label": "EnvironmentFactor",
                "properties": {"name": "hot", "kind": "temperature", "value_min": 300.0},
            },
        ],
        [
            {"source": "t:1", "target": "e:cold", "type": "REQUIREMENT"},
            {"source": "t:1", "target": "e:hot", "type": "REQUIREMENT"},
            {"source": "t:1", "target": "t:2", "type": "PRECEDES"},
            {"source": "t:2", "target": "t:1", "type": "PRECEDES"},
        ],
    )
    found = kinds(api)
    assert found["contradictory_requirements"] == [["t:1", "e:cold", "e:hot"]]
    assert found["precedence_cycle"] == [["t:1", "t:2"]]


def test_dangling_and_orphan_nodes(api: TestClient, clean_graph: neo4j.Driver) -> None:
    ingest(api, [{"id": "t:alone", "label": "Task", "properties": {"name": "Alone"}}])
    clean_graph.execute_query("CREATE (:IkgNode:Task {id: 't:x', name: 'X'})-[:HAS_CASE]->(:Stray {id: 'stray'})")
    found = kinds(api)
    assert found["orphan_node"] == [["t:alone"]]
    assert found["dangling_relationship"] == [["t:x"]]
    clean_graph.execute_query("MATCH (s:Stray) DETACH DELETE s")


def test_seed_graph_has_no_errors(api: TestClient) -> None:
    from services.cli.graph_commands import default_seed_files
    from services.seed.loader import read_batch

    for path in default_seed_files():
        ingest(api, [n.model_dump() for n in read_batch(path).nodes], [e.model_dump() for e in read_batch(path).edges])
    response = api.get("/v1/quality").json()
    errors = [i for i in response["issues"] if i["severity"] == "error"]
    assert errors == [], errors
    assert response["text"].startswith("IKG quality:")


def test_issue_list_can_be_narrowed(api: TestClient) -> None:
    ingest(api, [{"id": f"t:{i}", "label": "Task", "properties": {"name": f"Alone {i}"}} for i in range(3)])
    body = api.get("/v1/quality", params={"check": "orphan", "limit": 2}).json()
    assert body["summary"] == {"orphan": 3} and len(body["issues"]) == 2
    assert [line.split()[0] for line in body["text"].splitlines()[1:]] == ["orphan"]
    both = api.get("/v1/quality", params=[("check", "orphan"), ("check", "validity")]).json()
    assert set(both["summary"]) == {"orphan", "validity"}
    assert {issue["check"] for issue in both["issues"]} <= {"orphan", "validity"}
    assert "uniqueness" not in both["text"]
    bad = api.get("/v1/quality", params={"check": "beauty"})
    assert bad.status_code == 422 and bad.json()["violations"][0]["path"].startswith("query.check")
