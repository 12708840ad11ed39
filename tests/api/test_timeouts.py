"""Query timeouts against the real Neo4j through a real server: a rule query that would
run for minutes is stopped at the read timeout and answered 504, leaves no transaction
behind, and 50 of them at once do not hold up a node look-up past the timeout."""

from __future__ import annotations

import random
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import neo4j

from services.core.settings import Settings
from tests.api.conftest import serve
from tests.conftest import WRITE_KEY

TIMEOUT_S = 2.0
# Four untyped hops in both directions over a dense graph; every edge passes the first
# three hops' condition and none the last one's, which Neo4j can only check once a path
# is three hops long: millions of paths to explore, no match.
_ANY_EDGE = {"direction": "both", "where": [{"property": "weight", "op": "<", "value": 2}]}
_NO_EDGE = {"direction": "both", "where": [{"property": "weight", "op": ">", "value": 2}]}
EXPLOSIVE = {"start": {"label": "Task"}, "hops": [_ANY_EDGE, _ANY_EDGE, _ANY_EDGE, _NO_EDGE]}


def _dense_graph(driver: neo4j.Driver, nodes: int = 400, degree: int = 30) -> None:
    rng = random.Random(7)
    edges = [(i, rng.randrange(nodes)) for i in range(nodes) for _ in range(degree)]
    driver.execute_query(
        "UNWIND range(0, $n - 1) AS i CREATE (:IkgNode:Task {id: 'task:' + i, name: 'task ' + i})", n=nodes
    )
    driver.execute_query(
        "UNWIND $edges AS e MATCH (a:IkgNode {id: 'task:' + e[0]}), (b:IkgNode {id: 'task:' + e[1]}) "
        "CREATE (a)-[:HAS_SUBTASK {weight: 1.0}]->(b)",
        edges=edges,
    )


def _running(driver: neo4j.Driver) -> list[str]:
    records, _, _ = driver.execute_query("SHOW TRANSACTIONS YIELD currentQuery RETURN currentQuery")
    return [r["currentQuery"] for r in records if "SHOW TRANSACTIONS" not in r["currentQuery"]]


def test_runaway_rule_queries_get_504_and_do_not_block_lookups(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    _dense_graph(clean_graph)
    headers = {"X-API-Key": WRITE_KEY}
    with serve(neo4j_settings, IKG_NEO4J_READ_TIMEOUT_S=str(TIMEOUT_S)) as server:
        with httpx.Client(base_url=server.url, headers=headers, timeout=30) as client:
            # Warm up (a cold store on a busy machine can need longer than the timeout once).
            assert 200 in [client.get("/v1/nodes/task:1").status_code for _ in range(3)]
            started = time.monotonic()
            one = client.post("/v1/query", json=EXPLOSIVE)
            elapsed = time.monotonic() - started
            assert one.status_code == 504, one.text[:300]
            assert one.headers["content-type"].startswith("application/problem+json")
            assert elapsed < TIMEOUT_S + 2.0, elapsed
            time.sleep(0.5)
            assert _running(clean_graph) == []

            def rule_query(_: int) -> int:
                with httpx.Client(base_url=server.url, headers=headers, timeout=60) as own:
                    return own.post("/v1/query", json=EXPLOSIVE).status_code

            with ThreadPoolExecutor(50) as pool:
                burst = [pool.submit(rule_query, i) for i in range(50)]
                time.sleep(0.5)
                lookups = []
                for _ in range(5):
                    t0 = time.monotonic()
                    assert client.get("/v1/nodes/task:2").status_code == 200
                    lookups.append(time.monotonic() - t0)
                statuses = [f.result() for f in burst]
            assert set(statuses) == {504}, statuses
            assert max(lookups) < TIMEOUT_S, lookups
    time.sleep(0.5)
    assert _running(clean_graph) == []
