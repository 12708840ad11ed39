"""Limits before work: auth before the body, the body limit while streaming, bounds on
every string and list a client sends, CSV rows streamed up to the row limit."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.core.limits import MAX_LIST_ITEMS, MAX_QUERY_LIST_ITEMS, MAX_STRING_CHARS
from services.core.settings import Settings
from tests.api.conftest import GIB, LiveServer, rss_kib
from tests.conftest import READ_KEY, WRITE_KEY, count_graph


@pytest.fixture
def small_body_api(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    settings = neo4j_settings.model_copy(update={"max_body_bytes": 4096, "ingest_max_items": 100})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


def test_declared_length_over_the_limit_is_413(small_body_api: TestClient) -> None:
    nodes = [{"id": f"t{i}", "label": "Task", "properties": {"name": "x" * 50}} for i in range(60)]
    response = small_body_api.post("/v1/ingest", json={"nodes": nodes})
    assert response.status_code == 413
    assert response.headers["content-type"].startswith("application/problem+json")
    assert "IKG_MAX_BODY_BYTES" in response.json()["detail"]


def test_chunked_json_and_multipart_over_the_limit_are_413(small_body_api: TestClient) -> None:
    def chunks() -> Iterator[bytes]:
        yield b'{"nodes": ['
        for i in range(200):
            yield b'{"id": "t%d", "label": "Task", "properties": {"name": "n"}},' % i
        yield b'{"id": "last", "label": "Task", "properties": {"name": "n"}}]}'

    chunked = small_body_api.post("/v1/ingest", content=chunks(), headers={"content-type": "application/json"})
    assert chunked.status_code == 413
    csv = b"id,label,name\n" + b"".join(b"t%d,Task,n\n" % i for i in range(1000))
    multipart = small_body_api.post("/v1/ingest/csv", files={"nodes": ("nodes.csv", csv, "text/csv")})
    assert multipart.status_code == 413


def test_csv_rows_beyond_the_row_limit_are_413(small_body_api: TestClient, clean_graph: neo4j.Driver) -> None:
    csv = b"id,label,name\n" + b"".join(b"t%d,Task,n\n" % i for i in range(101))
    assert len(csv) < 4096
    response = small_body_api.post("/v1/ingest/csv", files={"nodes": ("nodes.csv", csv, "text/csv")})
    assert response.status_code == 413, response.text
    assert "limit is 100" in response.json()["detail"]
    assert count_graph(clean_graph) == (0, 0)


def test_strings_and_lists_are_bounded(api: TestClient, clean_graph: neo4j.Driver) -> None:
    long_name = {"nodes": [{"id": "t", "label": "Task", "properties": {"name": "x" * (MAX_STRING_CHARS + 1)}}]}
    response = api.post("/v1/ingest", json=long_name)
    assert response.status_code == 422
    assert [(v["path"], v["type"]) for v in response.json()["violations"]] == [
        ("nodes[0].properties.name", "string_too_long")
    ]
    many = {
        "nodes": [{"id": "a", "label": "Task", "properties": {"name": "a", "aliases": ["x"] * (MAX_LIST_ITEMS + 1)}}]
    }
    assert api.post("/v1/ingest", json=many).json()["violations"][0]["type"] == "too_long"
    label = {"nodes": [{"id": "a", "label": "L" * 1000, "properties": {"name": "a"}}]}
    assert api.post("/v1/ingest", json=label).json()["violations"][0]["path"] == "body.nodes[0].label"
    values = list(range(MAX_QUERY_LIST_ITEMS + 1))
    query = {"start": {"label": "Resource", "where": [{"property": "dof", "op": "in", "value": values}]}}
    assert api.post("/v1/query", json=query).status_code == 422
    nested = {"start": {"label": "Resource", "where": [{"property": "dof", "value": {"$gt": 1}}]}}
    assert api.post("/v1/query", json=nested).status_code == 422
    assert count_graph(clean_graph) == (0, 0)


def test_every_scope_is_checked_before_the_body(small_body_api: TestClient) -> None:
    """A read key on a write route gets 403 even with an oversized body: auth comes first."""
    body = b"x" * 100_000
    headers = {"content-type": "application/json"}
    assert small_body_api.post("/v1/ingest", content=body, headers={**headers, "X-API-Key": ""}).status_code == 401
    assert (
        small_body_api.post("/v1/ingest", content=body, headers={**headers, "X-API-Key": READ_KEY}).status_code == 403
    )
    assert small_body_api.post("/v1/ingest", content=body, headers=headers).status_code == 413


# ---------------------------------------------------------------- a real server, a real 1 GB upload


def test_a_1gb_upload_without_a_key_is_refused_at_once(live_server: LiveServer) -> None:
    port, pid = live_server.port, live_server.pid
    before = rss_kib(pid)
    sent = 0
    with socket.create_connection(("127.0.0.1", port)) as sock:
        sock.sendall(
            b"POST /v1/ingest HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n" % GIB
        )
        started = time.monotonic()

        def push() -> None:
            nonlocal sent
            chunk = b" " * (1 << 20)
            try:
                while sent < GIB:
                    sock.sendall(chunk)
                    sent += len(chunk)
            except OSError:
                pass  # the server answered and closed: exactly what should happen

        pusher = threading.Thread(target=push, daemon=True)
        pusher.start()
        sock.settimeout(5)
        head = sock.recv(4096)
        elapsed = time.monotonic() - started
    pusher.join(timeout=10)
    assert head.startswith(b"HTTP/1.1 401"), head[:200]
    assert elapsed < 1.0, elapsed
    assert sent < GIB // 2, f"the server kept reading: {sent} bytes"
    assert rss_kib(pid) - before < 50 * 1024, "server memory grew"
