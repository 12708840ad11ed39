"""The node service: the cursor codec and the Lucene helper (pure), and neighbourhoods
against the real Neo4j: exact breadth-first distances on a random graph, and an answer
bounded in rows and edges from a 25k-edge hub at depth 3."""

from __future__ import annotations

import base64
import json
import random
from collections import defaultdict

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
    assert [n["id"] for n in body["neighbors"]] == sorted(f"task:{i}" for i in range(leaves))[:1000]
    assert body["neighbors_truncated"] is True
    assert len(body["edges"]) == 500 and body["edges_truncated"] is True
    # From a leaf, depth 3 reaches the hub (1) and every other leaf (2).
    leaf = api.get("/v1/nodes/task:7/neighbors", params=params).json()
    assert leaf["neighbors"][0] == {**leaf["neighbors"][0], "id": "task:hub", "distance": 1}
    assert len(leaf["neighbors"]) == 1000 and leaf["neighbors_truncated"] is True
    assert {n["distance"] for n in leaf["neighbors"][1:]} == {2}
    assert "task:7" not in {n["id"] for n in leaf["neighbors"]}


def reference_bfs(
    edges: list[tuple[str, str, str]], start: str, types: set[str], direction: str
) -> list[tuple[str, int]]:
    """Every node within 3 hops with its distance, by a plain breadth-first search."""
    adjacent: dict[str, set[str]] = defaultdict(set)
    for source, kind, target in edges:
        if kind in types:
            if direction in ("out", "both"):
                adjacent[source].add(target)
            if direction in ("in", "both"):
                adjacent[target].add(source)
    distance = {start: 0}
    frontier = [start]
    for level in (1, 2, 3):
        frontier = sorted({m for f in frontier for m in adjacent[f] if m not in distance})
        distance.update((m, level) for m in frontier)
    return sorted(((n, d) for n, d in distance.items() if d), key=lambda nd: (nd[1], nd[0]))


def test_distances_are_exact_on_a_graph_with_cycles_and_parallel_paths(api: TestClient) -> None:
    rng = random.Random(17)
    ids = [f"task:r{i:02d}" for i in range(40)]
    kinds = ("HAS_SUBTASK", "PRECEDES", "SIMILAR_TO")
    edges = sorted({(rng.choice(ids), rng.choice(kinds), rng.choice(ids)) for _ in range(90)})
    edges = [(s, k, t) for s, k, t in edges if s != t] + [(ids[0], "PRECEDES", ids[0])]  # and a self-loop
    nodes = [{"id": i, "label": "Task", "properties": {"name": i}} for i in ids]
    body = {"nodes": nodes, "edges": [{"source": s, "target": t, "type": k} for s, k, t in edges]}
    assert api.post("/v1/ingest", json=body).status_code == 200
    checked = 0
    for start in ids[:6]:
        for direction in ("out", "in", "both"):
            for types in (kinds, ("HAS_SUBTASK", "PRECEDES")):
                expected = reference_bfs(edges, start, set(types), direction)
                for limit in (1000, max(len(expected) - 1, 1), 3):
                    params = {"depth": 3, "direction": direction, "types": ",".join(types), "limit": limit}
                    got = api.get(f"/v1/nodes/{start}/neighbors", params=params).json()
                    assert [(n["id"], n["distance"]) for n in got["neighbors"]] == expected[:limit]
                    assert got["neighbors_truncated"] is (len(expected) > limit)
                    checked += len(expected) > limit
    assert checked > 20  # the limit cut inside a level and at a level's end, not only never
