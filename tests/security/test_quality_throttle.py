"""Finding: ``GET /v1/quality`` loaded up to 500k nodes per call, with no throttle.

Now the graph's size is read from the count store first and a graph over
``IKG_QUALITY_MAX_ITEMS`` is refused (413) before anything is read; a second check while
``IKG_QUALITY_CONCURRENCY`` are running is refused (429, Retry-After); the checks run in a
CPU worker under ``IKG_QUALITY_TIMEOUT_S`` (504 past it).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator

import httpx
import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from tests.conftest import WRITE_KEY


def _nodes(driver: neo4j.Driver, count: int, stem: str = "robot arm") -> None:
    driver.execute_query(
        "UNWIND range(1, $n) AS i CREATE (:IkgNode:Resource {id: 'resource:r' + i, name: $stem + ' ' + (i % 97)})",
        n=count,
        stem=stem,
    )


@pytest.fixture
def limited_api(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    from services.api.app import create_app

    settings = neo4j_settings.model_copy(update={"quality_max_items": 100, "quality_timeout_s": 0.0001})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


def test_a_graph_over_the_limit_is_refused_before_it_is_read(
    limited_api: TestClient, clean_graph: neo4j.Driver
) -> None:
    _nodes(clean_graph, 101)
    response = limited_api.get("/v1/quality")
    assert response.status_code == 413, response.text
    assert "101 nodes" in response.json()["detail"] and "IKG_QUALITY_MAX_ITEMS" in response.json()["detail"]


def test_checks_past_their_time_bound_are_a_504(limited_api: TestClient, clean_graph: neo4j.Driver) -> None:
    _nodes(clean_graph, 100)  # 100 near-duplicate names: more than 0.1 ms of checks on any machine
    response = limited_api.get("/v1/quality")
    assert response.status_code == 504, response.text
    assert "checks took longer than 0.0001 s" in response.json()["detail"]


def test_a_second_check_while_one_runs_is_a_429_with_retry_after(
    api: TestClient, clean_graph: neo4j.Driver, neo4j_settings: Settings
) -> None:
    _nodes(clean_graph, 4_000)  # a check of several seconds
    gate = api.app.state.quality_gate  # type: ignore[attr-defined]
    first: dict[str, httpx.Response] = {}
    thread = threading.Thread(target=lambda: first.setdefault("r", api.get("/v1/quality")))
    thread.start()
    deadline = time.monotonic() + 120
    while gate.free > 0 and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.01)
    assert gate.free == 0, "the first check never started"
    second = api.get("/v1/quality")
    thread.join(timeout=600)
    assert second.status_code == 429, second.text
    assert second.headers["retry-after"] == str(neo4j_settings.retry_after_s)
    assert first["r"].status_code == 200, first["r"].text
