"""POST /v1/ingest/csv: same semantics as JSON ingest; errors name row and column."""

from __future__ import annotations

import neo4j
from fastapi.testclient import TestClient

from tests.conftest import count_graph

NODES = """id,label,name,dof,payload_kg,aliases,joint_index
resource:ur5,Resource,UR5,6,5,Universal Robots UR5;UR-5,
component:wrist_1,Component,wrist 1,,,,3
"""
EDGES = """source,target,type,weight
resource:ur5,component:wrist_1,HAS_COMPONENT,1.5
"""


def upload(api: TestClient, nodes: str | None, edges: str | None):  # type: ignore[no-untyped-def]
    files = {}
    if nodes is not None:
        files["nodes"] = ("nodes.csv", nodes.encode(), "text/csv")
    if edges is not None:
        files["edges"] = ("edges.csv", edges.encode(), "text/csv")
    return api.post("/v1/ingest/csv", files=files)


def test_csv_ingest_is_typed_and_idempotent(api: TestClient, clean_graph: neo4j.Driver) -> None:
    first = upload(api, NODES, EDGES)
    assert first.status_code == 200, first.text
    assert first.json()["nodes"]["created"] == 2 and first.json()["edges"]["created"] == 1
    assert upload(api, NODES, EDGES).json()["nodes"] == {"created": 0, "updated": 0, "unchanged": 2}
    ur5 = api.get("/v1/nodes/resource:ur5").json()["properties"]
    assert ur5["dof"] == 6 and ur5["payload_kg"] == 5.0 and ur5["aliases"] == ["Universal Robots UR5", "UR-5"]
    assert count_graph(clean_graph) == (2, 1)


def test_csv_errors_name_row_and_column(api: TestClient, clean_graph: neo4j.Driver) -> None:
    nodes = NODES.replace("UR5,6,5", "UR5,six,5").replace("wrist 1,,,,3", "wrist 1,,,,3.5")
    response = upload(api, nodes, EDGES)
    assert response.status_code == 422
    paths = [v["path"] for v in response.json()["violations"]]
    assert paths == ["nodes.csv[1].dof", "nodes.csv[2].joint_index"]
    assert count_graph(clean_graph) == (0, 0)


def test_csv_ontology_errors_are_mapped_to_rows(api: TestClient, clean_graph: neo4j.Driver) -> None:
    nodes = NODES + "x,Task,thing,,,,\n"  # Task has no dof... but the cell is empty; the label has no joint_index
    edges = EDGES + "x,ghost,HAS_SUBTASK,\n"
    response = upload(api, nodes, edges)
    assert response.status_code == 422
    violations = response.json()["violations"]
    assert [(v["path"], v["type"]) for v in violations] == [("edges.csv[2].target", "dangling_reference")]
    assert "row 2, column 'target'" in violations[0]["message"]
    missing = upload(api, "id,name\na,b\n", None)
    assert missing.json()["violations"][0]["path"] == "nodes.csv.header"
    assert count_graph(clean_graph) == (0, 0)


def test_spec_sheet_table_with_mapping(api: TestClient, clean_graph: neo4j.Driver) -> None:
    mapping = "label: Resource\ncolumns: {Model: name, 'Payload (lb)': payload_kg, 'Reach [m]': reach_mm}\n"
    sheet = "Model,Payload (lb),Reach [m]\nUR10,22.0462,1.3\n"
    files = {
        "spec_sheet": ("robots.csv", sheet.encode(), "text/csv"),
        "mapping": ("mapping.yaml", mapping.encode(), "application/yaml"),
    }
    response = api.post("/v1/ingest/csv", files=files)
    assert response.status_code == 200, response.text
    ur10 = api.get("/v1/nodes/resource:ur10").json()["properties"]
    assert abs(ur10["payload_kg"] - 10.0) < 1e-3 and ur10["reach_mm"] == 1300.0
    assert ur10["extractor"] == "spec-sheet/1" and ur10["provenance_spans"]
    bad = api.post("/v1/ingest/csv", files={"spec_sheet": files["spec_sheet"]})
    assert bad.status_code == 422 and bad.json()["violations"][0]["path"] == "mapping"
    assert count_graph(clean_graph) == (1, 0)
