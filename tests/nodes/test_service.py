"""The node service: the cursor codec and the Lucene helper (pure), and neighbourhoods
bounded in work as well as rows (a 25k-edge hub at depth 3, against the real Neo4j)."""

from __future__ import annotations

import base64
import json

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.graph.queries import get_queries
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


HUB_LEAVES = 25_000


def hub_graph(api: TestClient, leaves: int = HUB_LEAVES) -> None:
    """``task:hub`` with ``leaves`` HAS_SUBTASK leaves, ingested through the API."""
    hub = {"id": "task:hub", "label": "Task", "properties": {"name": "hub"}}
    for start in range(0, leaves, 12_500):
        nodes = [
            {"id": f"task:{i}", "label": "Task", "properties": {"name": f"t{i}"}}
            for i in range(start, min(leaves, start + 12_500))
        ]
        edges = [{"source": "task:hub", "target": n["id"], "type": "HAS_SUBTASK"} for n in nodes]
        response = api.post("/v1/ingest", json={"nodes": [hub, *nodes], "edges": edges})
        assert response.status_code == 200, response.text


def neighbourhood_work(
    driver: neo4j.Driver, node_id: str, *, depth: int = 3, limit: int = 1000
) -> tuple[int, set[str]]:
    """Database hits and plan operators of the service's neighbourhood statement (PROFILE)."""
    statement = get_queries().render("nodes/neighbors", rel_types=[], depth=depth, direction="both")
    _, summary, _ = driver.execute_query("PROFILE " + statement, id=node_id, limit=limit)
    hits, operators, stack = 0, set(), [summary.profile]
    while stack:
        plan = stack.pop()
        hits += int(plan.get("dbHits", 0))
        operators.add(str(plan["operatorType"]).split("@")[0])
        stack.extend(plan.get("children", []))
    return hits, operators


def test_a_25k_edge_hub_at_depth_3_costs_work_linear_in_the_edges_it_touches(
    api: TestClient, clean_graph: neo4j.Driver
) -> None:
    """Level by level: from the hub, level 1 already holds the 1000 nearest (25k edges
    touched, no level 2); from a leaf, level 2 does (25k + 1 edges). Work is counted in
    database hits, which do not depend on the machine's load; the wall time is in
    bench/bench_worst_case_latency.py. ANY SHORTEST needed 178k hits from the hub."""
    hub_graph(api)
    params = {"depth": 3, "direction": "both", "limit": 1000, "edge_limit": 500}
    body = api.get("/v1/nodes/task:hub/neighbors", params=params).json()
    assert len(body["neighbors"]) == 1000 and all(n["distance"] == 1 for n in body["neighbors"])
    assert [n["id"] for n in body["neighbors"][:3]] == ["task:0", "task:1", "task:10"]  # ties by id
    assert len(body["edges"]) == 500 and body["edges_truncated"] is True
    # From a leaf, depth 3 reaches the hub (1) and every other leaf (2).
    leaf = api.get("/v1/nodes/task:7/neighbors", params=params).json()
    assert leaf["neighbors"][0] == {**leaf["neighbors"][0], "id": "task:hub", "distance": 1}
    assert len(leaf["neighbors"]) == 1000 and {n["distance"] for n in leaf["neighbors"][1:]} == {2}
    for node_id in ("task:hub", "task:7"):
        hits, operators = neighbourhood_work(clean_graph, node_id)
        assert hits <= 4 * HUB_LEAVES, (node_id, hits)
        assert not any("Shortest" in op for op in operators), operators


def test_the_neighbourhood_is_exact_breadth_first_on_a_small_graph(api: TestClient) -> None:
    """a->b->c->d plus a->c: c is 1 hop from a, d is 2, whatever the order of the paths."""
    nodes = [{"id": f"task:{x}", "label": "Task", "properties": {"name": x}} for x in "abcd"]
    edges = [{"source": f"task:{s}", "target": f"task:{t}", "type": "PRECEDES"} for s, t in ("ab", "bc", "cd", "ac")]
    assert api.post("/v1/ingest", json={"nodes": nodes, "edges": edges}).status_code == 200
    out = api.get("/v1/nodes/task:a/neighbors", params={"depth": 3, "direction": "out"}).json()["neighbors"]
    assert [(n["id"], n["distance"]) for n in out] == [("task:b", 1), ("task:c", 1), ("task:d", 2)]
    into = api.get("/v1/nodes/task:d/neighbors", params={"depth": 3, "direction": "in"}).json()["neighbors"]
    assert [(n["id"], n["distance"]) for n in into] == [("task:c", 1), ("task:a", 2), ("task:b", 2)]
    one = api.get("/v1/nodes/task:b/neighbors", params={"depth": 1, "direction": "both"}).json()["neighbors"]
    assert [(n["id"], n["distance"]) for n in one] == [("task:a", 1), ("task:c", 1)]
    capped = api.get("/v1/nodes/task:a/neighbors", params={"depth": 3, "direction": "out", "limit": 2}).json()
    assert [n["id"] for n in capped["neighbors"]] == ["task:b", "task:c"]
