"""Finding: the hub neighbourhood (``GET /v1/nodes/{id}/neighbors``) used ``ANY SHORTEST``,
whose plan made a 25k-edge hub at depth 3 miss its second on one run and not the next.

The statement now expands level by level. Its work, counted in database hits by PROFILE
(independent of the machine's load), stays within a few hits per relationship it touches,
grows linearly with the hub, and its plan has no shortest-path operator; the answer is
the same on every run.
"""

from __future__ import annotations

import neo4j
from fastapi.testclient import TestClient

from tests.nodes.test_service import neighbourhood_work

HITS_PER_EDGE = 4


def _hub(driver: neo4j.Driver, leaves: int) -> None:
    driver.execute_query("MATCH (n) DETACH DELETE n")
    driver.execute_query("CREATE (:IkgNode:Task {id: 'task:hub', name: 'hub'})")
    driver.execute_query(
        "MATCH (h:IkgNode {id: 'task:hub'}) UNWIND range(0, $n - 1) AS i "
        "CREATE (h)-[:HAS_SUBTASK]->(:IkgNode:Task {id: 'task:' + i, name: 't' + i})",
        n=leaves,
    )


def test_hub_work_is_linear_in_the_edges_touched_and_the_answer_is_deterministic(
    api: TestClient, clean_graph: neo4j.Driver
) -> None:
    hits = {}
    for leaves in (5_000, 20_000):
        _hub(clean_graph, leaves)
        for start in ("task:hub", "task:7"):
            work, operators = neighbourhood_work(clean_graph, start)
            assert work <= HITS_PER_EDGE * leaves + 100, (leaves, start, work)
            assert not any("Shortest" in op for op in operators), operators
            hits[(leaves, start)] = work
    for start in ("task:hub", "task:7"):
        ratio = hits[(20_000, start)] / hits[(5_000, start)]
        assert 3.0 < ratio < 5.0, (start, ratio)  # 4x the hub, 4x the work
    params = {"depth": 3, "direction": "both", "limit": 1000, "edge_limit": 10}
    answers = [api.get("/v1/nodes/task:7/neighbors", params=params).json()["neighbors"] for _ in range(3)]
    assert answers[0] == answers[1] == answers[2]
    assert [n["id"] for n in answers[0][:3]] == ["task:hub", "task:0", "task:1"]
