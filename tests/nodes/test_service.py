"""The node service: the cursor codec and the Lucene helper (pure), and neighbourhoods
bounded in work as well as rows (a 25k-edge hub at depth 3, against the real Neo4j)."""

from __future__ import annotations

import base64
import json

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.nodes.service import MAX_SKIP, BadCursor, decode_cursor, encode_cursor, lucene_query


def test_cursor_round_trips() -> None:
    for payload in ({"after": "task:1"}, {"q": "(wrist~1 OR wrist*)", "skip": 40}, {}):
        assert decode_cursor(encode_cursor(payload)) == payload  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "payload",
    [
        {"skip": -1},
        {"skip": "x"},
        {"skip": True},
        {"skip": MAX_SKIP + 1},
        {"after": 3},
        {"q": None},
        {"other": 1},
        [1, 2],
        "text",
    ],
)
def test_cursor_refuses_what_it_did_not_issue(payload: object) -> None:
    cursor = base64.urlsafe_b64encode(json.dumps(payload).encode()).decode()
    with pytest.raises(BadCursor):
        decode_cursor(cursor)


@pytest.mark.parametrize("cursor", ["not base64!", "e30", base64.urlsafe_b64encode(b"\xff\xfe").decode()])
def test_cursor_refuses_garbage(cursor: str) -> None:
    with pytest.raises(BadCursor):
        decode_cursor(cursor)


def test_lucene_query_keeps_only_words() -> None:
    assert lucene_query("wrist") == "(wrist~1 OR wrist*)"
    assert lucene_query("UR 5 arm") == "ur 5 (arm~1 OR arm*)"
    assert lucene_query('name:* OR "') == "(name~1 OR name*) or"
    assert lucene_query(":*~()") is None
    assert len(lucene_query(" ".join(f"w{i}xx" for i in range(40))).split(" OR ")) == 17  # type: ignore[union-attr]


def test_a_25k_edge_hub_answer_is_bounded_at_depth_3(api: TestClient, clean_graph: neo4j.Driver) -> None:
    leaves = 25_000
    hub = {"id": "task:hub", "label": "Task", "properties": {"name": "hub"}}
    for start in range(0, leaves, 12_500):
        nodes = [
            {"id": f"task:{i}", "label": "Task", "properties": {"name": f"t{i}"}} for i in range(start, start + 12_500)
        ]
        edges = [{"source": "task:hub", "target": n["id"], "type": "HAS_SUBTASK"} for n in nodes]
        response = api.post("/v1/ingest", json={"nodes": [hub, *nodes], "edges": edges})
        assert response.status_code == 200, response.text
    params = {"depth": 3, "direction": "both", "limit": 1000, "edge_limit": 500}
    # Speed belongs in a benchmark, not in a timed test (a shared machine makes it noisy):
    # here the answer is bounded in rows and edges whatever the hub's degree.
    response = api.get("/v1/nodes/task:hub/neighbors", params=params)
    assert response.status_code == 200, response.text
    body = response.json()
    assert len(body["neighbors"]) == 1000 and all(n["distance"] == 1 for n in body["neighbors"])
    assert len(body["edges"]) == 500 and body["edges_truncated"] is True
    # From a leaf, depth 3 reaches the hub (1) and every other leaf (2).
    leaf = api.get("/v1/nodes/task:7/neighbors", params=params).json()
    assert leaf["neighbors"][0]["id"] == "task:hub" and len(leaf["neighbors"]) == 1000
