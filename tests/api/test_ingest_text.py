"""POST /v1/ingest/text over the real Neo4j: extraction, resolution, provenance, limits."""

from __future__ import annotations

from typing import Any

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from tests.conftest import WRITE_KEY, count_graph

UR5 = {
    "id": "resource:ur5",
    "label": "Resource",
    "properties": {"name": "UR5", "aliases": ["Universal Robots UR5", "UR5 CB3"], "payload_kg": 5.0},
}
TEXT = (
    "The UR-5 has a reach of 850 mm and a gripper. "
    "The gripper picks the battery module and places it on the pallet. "
    "Unscrewing the cover screws requires a temperature below 40 °C."
)


def post(api: TestClient, docs: list[dict[str, Any]], dry_run: bool = False) -> Any:
    return api.post("/v1/ingest/text", json={"documents": docs, "dry_run": dry_run})


def test_dry_run_writes_nothing_and_shows_the_batch(api: TestClient, clean_graph: neo4j.Driver) -> None:
    assert api.post("/v1/ingest", json={"nodes": [UR5]}).status_code == 200
    response = post(api, [{"id": "doc-1", "text": TEXT, "source": "manual.pdf"}], dry_run=True)
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["result"] is None and body["dry_run"] is True
    assert count_graph(clean_graph) == (1, 0)
    nodes = {n["id"]: n for n in body["batch"]["nodes"]}
    # "UR-5" resolved to the existing node: its reach is added, its name kept.
    assert nodes["resource:ur5"]["properties"]["name"] == "UR5"
    assert nodes["resource:ur5"]["properties"]["reach_mm"] == 850.0
    env = next(n for n in nodes.values() if n["label"] == "EnvironmentFactor")
    assert env["properties"]["value_max"] == pytest.approx(313.15) and env["properties"]["unit"] == "kelvin"
    edges = {(e["source"], e["type"], e["target"]) for e in body["batch"]["edges"]}
    assert ("component:gripper", "HAS_PROPERTY", "task:pick") in edges
    assert ("task:pick", "OPERATES_ON", "object:battery_module") in edges
    assert ("task:unscrew", "REQUIREMENT", env["id"]) in edges


def test_ingest_writes_provenance_and_is_idempotent(api: TestClient, clean_graph: neo4j.Driver) -> None:
    api.post("/v1/ingest", json={"nodes": [UR5]})
    first = post(api, [{"id": "doc-1", "text": TEXT}])
    assert first.status_code == 200, first.text
    assert first.json()["result"]["nodes"]["created"] >= 5
    again = post(api, [{"id": "doc-1", "text": TEXT}]).json()["result"]
    assert again["nodes"]["created"] == 0 and again["nodes"]["updated"] == 0
    assert again["edges"]["created"] == 0
    records, _, _ = clean_graph.execute_query(
        "MATCH (a:IkgNode {id: 'component:gripper'})-[r:HAS_PROPERTY]->(b:IkgNode {id: 'task:pick'}) "
        "RETURN a.provenance_spans AS spans, a.extractor AS extractor, a.confidence AS conf, "
        "r.provenance_document AS doc, r.provenance_span AS span, r.extractor AS rx, r.confidence AS rc"
    )
    row = records[0]
    start, end = (int(x) for x in row["spans"][0].split("#")[1].split("-"))
    assert TEXT[start:end] == "gripper"
    assert row["extractor"] and 0 < row["conf"] <= 1 and row["doc"] == "doc-1" and row["rx"] and 0 < row["rc"] <= 1
    s, e = (int(x) for x in row["span"].split("-"))
    assert "The gripper picks" in TEXT[s:e]
    ur5 = api.get("/v1/nodes/resource:ur5").json()["properties"]
    assert ur5["reach_mm"] == 850.0 and "UR-5" in ur5["aliases"] and ur5["provenance_documents"] == ["doc-1"]


def test_bad_documents_are_422_with_paths_and_write_nothing(api: TestClient, clean_graph: neo4j.Driver) -> None:
    docs = [
        {"id": "a", "text": "The UR5 picks the cell."},
        {"id": "b", "text": "   \n"},
        {"id": "a", "text": "The gripper."},
        {"id": "c", "text": ""},
    ]
    response = post(api, docs)
    assert response.status_code == 422
    paths = [(v["path"], v["type"]) for v in response.json()["violations"]]
    assert paths == [("documents[1].text", "empty"), ("documents[2].id", "duplicate"), ("documents[3].text", "empty")]
    assert count_graph(clean_graph) == (0, 0)
    assert post(api, []).status_code == 422


def test_limits_are_checked_before_any_work(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    from services.api.app import create_app

    settings = neo4j_settings.model_copy(update={"extraction_max_documents": 2, "extraction_max_document_chars": 50})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        many = [{"id": f"d{i}", "text": "The UR5."} for i in range(3)]
        assert post(client, many).status_code == 413
        long = post(client, [{"id": "d", "text": "The UR5 picks the module. " * 5}])
        assert long.status_code == 422 and long.json()["violations"][0]["path"] == "documents[0].text"
    assert count_graph(clean_graph) == (0, 0)


def test_conflicting_value_is_flagged_or_refused(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    from services.api.app import create_app

    text = [{"id": "spec", "text": "The UR5 has a payload of 3 kg."}]
    for policy in ("refuse", "flag"):
        settings = neo4j_settings.model_copy(update={"extraction_conflict_policy": policy})
        with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
            client.post("/v1/ingest", json={"nodes": [UR5]})
            response = post(client, text)
            if policy == "refuse":
                assert response.status_code == 422
                assert response.json()["violations"][0]["type"] == "conflict"
                assert count_graph(clean_graph) == (1, 0)
            else:
                assert response.status_code == 200, response.text
                assert response.json()["conflicts"][0]["action"] == "flagged"
                quality = client.get("/v1/quality").json()
                kinds = {i["kind"] for i in quality["issues"]}
                assert "conflicting_values" in kinds and "duplicate_candidate" in kinds
    assert api_payload(clean_graph) == 5.0


def api_payload(driver: neo4j.Driver) -> float:
    records, _, _ = driver.execute_query("MATCH (n:IkgNode {id: 'resource:ur5'}) RETURN n.payload_kg AS p")
    return float(records[0]["p"])


def test_open_vocabulary_is_off_by_default_and_proposals_are_listed(api: TestClient, clean_graph: neo4j.Driver) -> None:
    """With the default settings only the term list extracts: no open-vocabulary mention,
    and the (empty) list of term proposals is part of the answer."""
    text = "The welding jig clamps the bracket. An operator stays within 0.85 m of the torch."
    response = post(api, [{"id": "doc-ov", "text": text}], dry_run=True)
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["term_proposals"] == []
    assert all(m["extractor"] != "open-vocab/1" for ex in body["extractions"] for m in ex["mentions"])
    assert count_graph(clean_graph) == (0, 0)


def test_open_vocabulary_adds_unlisted_terms_to_the_dry_run(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """IKG_EXTRACTION_OPEN_VOCABULARY=true: a "within X" distance becomes a Constraint
    with max_distance_m, and the dry run still writes nothing."""
    from services.api.app import create_app

    settings = neo4j_settings.model_copy(update={"extraction_open_vocabulary": True})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        text = "The light curtain stops the robots when an operator comes within 0.85 m of the torch."
        response = post(client, [{"id": "doc-ov", "text": text}], dry_run=True)
    assert response.status_code == 200, response.text
    nodes = response.json()["batch"]["nodes"]
    within = [n for n in nodes if n["label"] == "Constraint" and n["properties"]["extractor"] == "spacy-rules/1"]
    assert [n["properties"].get("max_distance_m") for n in within] == [0.85]
    assert count_graph(clean_graph) == (0, 0)
