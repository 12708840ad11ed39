"""GraphClient against the real Neo4j: every read and write carries a timeout (504),
transient errors after the bounded retries are 503, uniqueness races are 409, and only
an unreachable Neo4j is 'unavailable'."""

from __future__ import annotations

import asyncio
import contextlib
import os
import signal
import time
from collections.abc import Iterator
from pathlib import Path

import neo4j
import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient
from neo4j import AsyncManagedTransaction
from neo4j.exceptions import ConstraintError

from services.api.app import create_app
from services.core.settings import Settings
from services.graph.client import _CLIENT_GRACE_S, GraphBusy, GraphClient, GraphTimeout
from services.graph.queries import CYPHER_DIR, QueryFileError, QueryLibrary, declared
from services.nodes.service import GET_NODE

# Runs far longer than any timeout used here, matches nothing, and reads no data.
SLOW = "UNWIND range(1, 400000000) AS x WITH x WHERE x < 0 RETURN count(x) AS n"


def run(coro):  # type: ignore[no-untyped-def]
    return asyncio.run(coro)


@pytest.fixture
def fast_timeouts(neo4j_settings: Settings) -> Settings:
    return neo4j_settings.model_copy(
        update={"neo4j_read_timeout_s": 0.5, "neo4j_write_timeout_s": 0.5, "neo4j_retry_time_s": 0.0}
    )


def running_transactions(driver: neo4j.Driver) -> list[str]:
    records, _, _ = driver.execute_query("SHOW TRANSACTIONS YIELD currentQuery RETURN currentQuery")
    return [r["currentQuery"] for r in records if "SHOW TRANSACTIONS" not in r["currentQuery"]]


def test_read_and_write_past_timeout_raise_graph_timeout(fast_timeouts: Settings, sync_driver: neo4j.Driver) -> None:
    async def scenario() -> None:
        client = GraphClient(fast_timeouts)
        try:
            with pytest.raises(GraphTimeout):
                await client.read_cypher(SLOW)

            async def slow_write(tx: AsyncManagedTransaction) -> None:
                await (await tx.run(SLOW)).consume()

            with pytest.raises(GraphTimeout):
                await client.write(slow_write)
        finally:
            await client.close()

    run(scenario())
    assert running_transactions(sync_driver) == []


def test_deadlock_after_retries_is_busy(fast_timeouts: Settings, clean_graph: neo4j.Driver) -> None:
    """Two real transactions lock two nodes in opposite orders: Neo4j detects the deadlock
    (a TransientError); with the retries exhausted the client reports it as busy."""
    clean_graph.execute_query("CREATE (:IkgNode:Task {id: 'a', name: 'a'}), (:IkgNode:Task {id: 'b', name: 'b'})")
    settings = fast_timeouts.model_copy(update={"neo4j_write_timeout_s": 10.0})

    async def scenario() -> list[BaseException | None]:
        client = GraphClient(settings)
        barrier = asyncio.Barrier(2)

        def locker(first: str, second: str):  # type: ignore[no-untyped-def]
            async def work(tx: AsyncManagedTransaction) -> None:
                await (await tx.run("MATCH (n:IkgNode {id: $id}) SET n.touched = 1", id=first)).consume()
                await barrier.wait()
                await (await tx.run("MATCH (n:IkgNode {id: $id}) SET n.touched = 2", id=second)).consume()

            return work

        try:
            results = await asyncio.gather(
                client.write(locker("a", "b")), client.write(locker("b", "a")), return_exceptions=True
            )
            return [r if isinstance(r, BaseException) else None for r in results]
        finally:
            await client.close()

    outcomes = run(scenario())
    assert any(isinstance(o, GraphBusy) for o in outcomes), outcomes
    assert all(o is None or isinstance(o, GraphBusy) for o in outcomes), outcomes


@pytest.fixture
def app_with_probe_routes(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    """The real app plus two routes that provoke real Neo4j errors, to see how they are answered."""
    app: FastAPI = create_app(neo4j_settings)

    async def duplicate() -> None:
        client: GraphClient = app.state.graph

        async def work(tx: AsyncManagedTransaction) -> None:
            await (await tx.run("CREATE (:IkgNode:Task {id: 'dup', name: 'x'})")).consume()

        await client.write(work)

    async def slow() -> None:
        client: GraphClient = app.state.graph
        client.settings = client.settings.model_copy(update={"neo4j_read_timeout_s": 0.5})
        await client.read_cypher(SLOW)

    app.add_api_route("/probe/duplicate", duplicate, methods=["POST"])
    app.add_api_route("/probe/slow", slow, methods=["GET"])
    with TestClient(app) as client:
        yield client


def test_constraint_error_is_409_and_timeout_is_504(app_with_probe_routes: TestClient) -> None:
    assert app_with_probe_routes.post("/probe/duplicate").status_code == 200
    conflict = app_with_probe_routes.post("/probe/duplicate")
    assert conflict.status_code == 409
    assert conflict.headers["content-type"].startswith("application/problem+json")
    assert "ConstraintError" not in conflict.text
    timeout = app_with_probe_routes.get("/probe/slow")
    assert timeout.status_code == 504
    assert timeout.json()["title"] == "Query timed out"


def test_a_missing_cypher_file_stops_the_start(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root = tmp_path / "cypher"
    for path in CYPHER_DIR.rglob("*.cypher"):
        target = root / path.relative_to(CYPHER_DIR)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(path.read_text())
    (root / "nodes" / "get_node.cypher").unlink()
    (root / "nodes" / "bad.cypher").write_text("MATCH (n:{{nope}}) RETURN n")
    library = QueryLibrary(root)
    with pytest.raises(QueryFileError) as error:
        library.check()
    message = str(error.value)
    assert "nodes/get_node.cypher does not exist" in message and "unknown placeholders ['nope']" in message
    assert "nodes/get_node" in declared()
    import services.api.app as app_module

    monkeypatch.setattr(app_module, "get_queries", lambda: library)
    with pytest.raises(QueryFileError, match="get_node.cypher"):
        create_app(Settings(env="test"))


def test_real_constraint_error_reaches_the_writer_retry(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    """ConstraintError is not swallowed as 'unavailable' by the client: callers can retry it."""
    clean_graph.execute_query("CREATE (:IkgNode:Task {id: 'dup', name: 'x'})")

    async def scenario() -> None:
        client = GraphClient(neo4j_settings)

        async def work(tx: AsyncManagedTransaction) -> None:
            await (await tx.run("CREATE (:IkgNode:Task {id: 'dup', name: 'x'})")).consume()

        try:
            with pytest.raises(ConstraintError):
                await client.write(work)
        finally:
            await client.close()

    run(scenario())


def test_point_read_returns_the_row_and_retries_a_dropped_connection(
    neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """``read_point`` is an auto-commit statement, so the driver does not retry it: the client
    does. Cutting the pooled TCP connections under the driver (as a network drop would) must
    cost the caller nothing."""
    clean_graph.execute_query("CREATE (:IkgNode:Task {id: 't1', name: 'drill'})")

    async def scenario() -> tuple[list[dict[str, object]], list[dict[str, object]]]:
        client = GraphClient(neo4j_settings)
        try:
            first = await client.read_point(GET_NODE, id="t1")
            for connections in client.driver._pool.connections.values():
                for connection in connections:
                    connection.socket._writer.transport.abort()
            return first, await client.read_point(GET_NODE, id="t1")
        finally:
            await client.close()

    first, after_drop = run(scenario())
    assert first == after_drop == [{"id": "t1", "label": "Task", "properties": {"id": "t1", "name": "drill"}}]


def _all_threads_stopped(pid: int, within_s: float = 5.0) -> bool:
    """SIGSTOP reaches every thread of a busy JVM only as each is next scheduled: wait for
    all of them (state T in /proc) before relying on the process being silent."""
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        states = set()
        for stat in Path(f"/proc/{pid}/task").glob("*/stat"):
            with contextlib.suppress(OSError):
                states.add(stat.read_text().rsplit(")", 1)[1].split()[0])
        if states and states <= {"T", "t"}:
            return True
        time.sleep(0.05)
    return False


def test_a_neo4j_that_stops_answering_is_a_timeout(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> None:
    """The driver's sockets carry no read timeout (the launcher's keep-alive setting), so the
    client bounds every call itself: with Neo4j frozen (SIGSTOP) a read ends as a 504-kind
    GraphTimeout shortly after its timeout plus the grace, instead of hanging."""
    from services.neo4j_local import launcher

    settings = neo4j_settings.model_copy(update={"neo4j_read_timeout_s": 0.5, "neo4j_retry_time_s": 0.0})
    pid = launcher.status(settings).pid
    assert pid is not None, "the test Neo4j is started by the launcher"

    async def scenario() -> float:
        client = GraphClient(settings)
        try:
            await client.read_point(GET_NODE, id="warm-the-pool")
            os.kill(pid, signal.SIGSTOP)
            try:
                assert _all_threads_stopped(pid), "the test Neo4j did not stop"
                started = time.monotonic()
                with pytest.raises(GraphTimeout):
                    await client.read_point(GET_NODE, id="t1")
                return time.monotonic() - started
            finally:
                os.kill(pid, signal.SIGCONT)
        finally:
            await client.close()

    waited = run(scenario())
    assert 0.5 <= waited <= 0.5 + _CLIENT_GRACE_S + 2.0
