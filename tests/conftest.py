"""Session fixtures: a real Neo4j (started once, locally, unless IKG_NEO4J_URI points
elsewhere) and the API in-process over it. Nothing here fakes a database. Whatever the
session starts is stopped when it ends, also on Ctrl-C or SIGTERM (tests/session_processes.py)."""

from __future__ import annotations

import os
import socket
import sys
from collections.abc import Iterator
from pathlib import Path

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import REPO_ROOT, Settings
from services.graph.queries import get_queries
from tests import session_processes

pytest_plugins = ["tests.workers.fixtures"]  # real Redis and Celery workers, shared by every directory

WRITE_KEY = "test-write-key"
READ_KEY = "test-read-key"
TEST_NEO4J_PORT = int(os.environ.get("IKG_TEST_NEO4J_PORT", "17687"))
# The test graphs are small: a 1 GiB heap holds them, and several checkouts' suites can
# share one machine's memory (the service's default, 4g, is for large ingests).
TEST_NEO4J_HEAP = os.environ.get("IKG_TEST_NEO4J_HEAP", "1g")
# The test Neo4j runs with authentication like any other; one password for the session,
# in the environment so every Settings() (and every subprocess) of the tests uses it.
os.environ.setdefault("IKG_NEO4J_PASSWORD", "ikg-test-only-password")


def pytest_configure(config: pytest.Config) -> None:
    config.stash[_SESSION] = (session_processes.tag_session(), os.getpid())
    session_processes.stop_on_signals()


def pytest_unconfigure(config: pytest.Config) -> None:
    tag, root = config.stash[_SESSION]
    stopped = session_processes.sweep(tag, root)
    if stopped:
        print(f"\nstopped {len(stopped)} process(es) the test session left running: {sorted(stopped)}", file=sys.stderr)


_SESSION = pytest.StashKey[tuple[str, int]]()


def _free(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) != 0


@pytest.fixture(scope="session")
def neo4j_settings() -> Iterator[Settings]:
    """Settings pointing at a real Neo4j for this test session."""
    keys = f"{WRITE_KEY}:write,{READ_KEY}:read"
    if os.environ.get("IKG_NEO4J_URI"):
        yield Settings(env="test", api_keys=keys)
        return
    from services.neo4j_local import launcher

    var_dir = Path(os.environ.get("IKG_TEST_VAR_DIR", REPO_ROOT / "var" / "test"))
    settings = Settings(
        env="test",
        api_keys=keys,
        var_dir=var_dir,
        neo4j_bolt_port=TEST_NEO4J_PORT,
        neo4j_heap=TEST_NEO4J_HEAP,
        neo4j_uri=f"bolt://127.0.0.1:{TEST_NEO4J_PORT}",
    )
    started_here = not launcher.status(settings).answering
    launcher.start(settings)
    yield settings
    if started_here:
        launcher.stop(settings)


@pytest.fixture(scope="session")
def sync_driver(neo4j_settings: Settings) -> Iterator[neo4j.Driver]:
    driver = neo4j.GraphDatabase.driver(neo4j_settings.neo4j_uri, auth=neo4j_settings.neo4j_auth())
    yield driver
    driver.close()


def wipe(driver: neo4j.Driver, database: str) -> None:
    with driver.session(database=database) as session:
        session.run(get_queries().get("maintenance/delete_all")).consume()


def count_graph(driver: neo4j.Driver, database: str = "neo4j") -> tuple[int, int]:
    records, _, _ = driver.execute_query(get_queries().get("maintenance/count_graph"), database_=database)
    return int(records[0]["nodes"]), int(records[0]["edges"])


@pytest.fixture
def clean_graph(sync_driver: neo4j.Driver, neo4j_settings: Settings) -> neo4j.Driver:
    """An empty IKG before the test."""
    wipe(sync_driver, neo4j_settings.neo4j_database)
    return sync_driver


@pytest.fixture
def api(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    """The API app over the real Neo4j, with a write key set by default."""
    from services.api.app import create_app

    with TestClient(create_app(neo4j_settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client
