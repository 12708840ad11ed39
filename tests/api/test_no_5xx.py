"""Inputs that once answered 500: each is now a 4xx with the one documented 422 shape.

The rule under test: no request produces a 5xx except 503 (Neo4j unavailable or busy
after retries) and 504 (a query past its timeout)."""

from __future__ import annotations

import base64
import json
from typing import Any

import httpx
import neo4j
import pytest
from fastapi.testclient import TestClient

from tests.conftest import count_graph

RESOURCE = {"id": "resource:ur5", "label": "Resource", "properties": {"name": "UR5"}}


def assert_problem_422(response: httpx.Response, *paths: str) -> list[dict[str, Any]]:
    """The one 422 shape: problem+json with type, title, status, detail and violations."""
    assert response.status_code == 422, response.text
    assert response.headers["content-type"].startswith("application/problem+json")
    body = response.json()
    assert set(body) == {"type", "title", "status", "detail", "violations"}
    assert body["status"] == 422 and body["title"] != "Error"
    violations: list[dict[str, Any]] = body["violations"]
    assert violations and all(set(v) == {"path", "message", "type"} for v in violations)
    if paths:
        assert [v["path"] for v in violations] == list(paths)
    return violations


def cursor_of(payload: dict[str, Any]) -> str:
    return base64.urlsafe_b64encode(json.dumps(payload).encode()).decode()


@pytest.mark.parametrize("skip", [-1, "x", 10**30, 1.5, None])
def test_tampered_cursor_is_a_422(api: TestClient, skip: object) -> None:
    api.post("/v1/ingest", json={"nodes": [RESOURCE]})
    cursor = cursor_of({"q": "(wrist~1 OR wrist*)", "skip": skip})
    response = api.get("/v1/nodes", params={"q": "wrist", "cursor": cursor})
    assert_problem_422(response, "query.cursor")


def test_tampered_keyset_cursor_is_a_422(api: TestClient) -> None:
    for after in (5, ["a"], {"x": 1}):
        response = api.get("/v1/nodes", params={"cursor": cursor_of({"after": after})})
        assert_problem_422(response, "query.cursor")


def test_integer_beyond_int64_in_ingest_and_query(api: TestClient, clean_graph: neo4j.Driver) -> None:
    big = 99999999999999999999
    batch = {"nodes": [{**RESOURCE, "properties": {"name": "UR5", "dof": big}}]}
    assert_problem_422(api.post("/v1/ingest", json=batch), "nodes[0].properties.dof")
    assert count_graph(clean_graph) == (0, 0)
    query = {"start": {"label": "Resource", "where": [{"property": "dof", "op": ">", "value": big}]}}
    assert_problem_422(api.post("/v1/query", json=query), "start.where[0].value")
    listed = {"start": {"label": "Resource", "where": [{"property": "dof", "op": "in", "value": [1, -big]}]}}
    assert_problem_422(api.post("/v1/query", json=listed), "start.where[0].value[1]")


def upload(api: TestClient, nodes: bytes | None = None, edges: bytes | None = None) -> httpx.Response:
    files = {}
    if nodes is not None:
        files["nodes"] = ("nodes.csv", nodes, "text/csv")
    if edges is not None:
        files["edges"] = ("edges.csv", edges, "text/csv")
    return api.post("/v1/ingest/csv", files=files)


def test_csv_that_is_not_utf8_is_a_422(api: TestClient, clean_graph: neo4j.Driver) -> None:
    violations = assert_problem_422(upload(api, b"\xff\xfei\x00d\x00,\x00l\x00a\x00b\x00e\x00l\x00\n"), "nodes.csv")
    assert violations[0]["type"] == "not_utf8"
    late = b"id,label,name\n" + b"t1,Task,ok\n" * 10_000 + b"t2,Task,caf\xe9\n"
    assert_problem_422(upload(api, late), "nodes.csv")
    assert count_graph(clean_graph) == (0, 0)


def test_csv_cell_of_200k_characters_is_a_422(api: TestClient, clean_graph: neo4j.Driver) -> None:
    nodes = b"id,label,name,description\nt1,Task,ok," + b"x" * 200_000 + b"\n"
    violations = assert_problem_422(upload(api, nodes))
    assert violations[0]["path"].startswith("nodes.csv[")
    assert count_graph(clean_graph) == (0, 0)


@pytest.mark.parametrize("cell", ["nan", "NaN", "inf", "-Infinity"])
def test_non_finite_csv_number_is_a_422(api: TestClient, clean_graph: neo4j.Driver, cell: str) -> None:
    nodes = f"id,label,name,payload_kg\nresource:ur5,Resource,UR5,{cell}\n".encode()
    assert_problem_422(upload(api, nodes), "nodes.csv[1].payload_kg")
    lists = f"id,label,name,size_mm\ntpl,ObjectTemplate,box,1;{cell};3\n".encode()
    assert_problem_422(upload(api, lists), "nodes.csv[1].size_mm")
    assert count_graph(clean_graph) == (0, 0)


def test_non_finite_json_number_is_a_422(api: TestClient, clean_graph: neo4j.Driver) -> None:
    # NaN and Infinity are not JSON (Python's own parser would take them): a malformed body.
    body = b'{"nodes": [{"id": "r", "label": "Resource", "properties": {"name": "r", "payload_kg": NaN}}]}'
    response = api.post("/v1/ingest", content=body, headers={"content-type": "application/json"})
    assert [v["type"] for v in assert_problem_422(response)] == ["json_invalid"]
    query = b'{"start": {"label": "Resource", "where": [{"property": "payload_kg", "op": "<", "value": Infinity}]}}'
    response = api.post("/v1/query", content=query, headers={"content-type": "application/json"})
    assert [v["type"] for v in assert_problem_422(response)] == ["json_invalid"]
    assert count_graph(clean_graph) == (0, 0)


def test_label_and_type_errors_on_node_routes_have_violations(api: TestClient) -> None:
    api.post("/v1/ingest", json={"nodes": [RESOURCE]})
    violations = assert_problem_422(api.get("/v1/nodes", params={"label": "Robot"}), "query.label")
    assert violations[0]["type"] == "unknown_label"
    response = api.get("/v1/nodes/resource:ur5/neighbors", params={"types": "HAS_COMPONENT,LIKES,KNOWS"})
    violations = assert_problem_422(response, "query.types", "query.types")
    assert [v["type"] for v in violations] == ["unknown_type", "unknown_type"]


def test_every_422_has_the_same_shape(api: TestClient) -> None:
    assert_problem_422(api.get("/v1/nodes", params={"limit": 0}), "query.limit")
    assert_problem_422(api.post("/v1/ingest", json={"nodes": "x"}), "body.nodes")
    assert_problem_422(api.post("/v1/query", json={"start": {"label": "Nope"}}), "start.label")
    assert_problem_422(api.post("/v1/ingest", json={"nodes": [{**RESOURCE, "label": "Robot"}]}), "nodes[0].label")
    assert_problem_422(api.post("/v1/ingest/csv", files={"nodes": ("n.csv", b"id,name\n", "text/csv")}))
