"""Every route of the app declares a scope, and answers 401/403/success accordingly.

The test walks the app's own route table, so routes added later are covered too: a
route that declares neither ``ReadScope`` nor ``WriteScope`` (see services/api/deps.py)
fails here unless it is one of the few open ones."""

from __future__ import annotations

import re
from collections.abc import Iterator

import pytest
from fastapi import APIRouter
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.api.deps import RouteEntry, route_table
from services.core.settings import Settings
from tests.conftest import READ_KEY, WRITE_KEY

OPEN_API_ROUTES = {"/healthz", "/readyz"}
DOCS_ROUTES = {"/docs", "/docs/oauth2-redirect", "/redoc", "/openapi.json", "/static-offline-docs"}
CONSOLE_ROUTES = {"/console"}
"""The web console's static files: open, like the docs; every call it makes needs a key."""
_PARAM = re.compile(r"\{(\w+)(?::\w+)?\}")


def _table() -> list[RouteEntry]:
    return route_table(create_app(Settings(env="test")))


def _cases() -> list[tuple[str, str, str | None]]:
    return [
        (method, entry.path, entry.scope)
        for entry in _table()
        if entry.is_api and entry.path not in DOCS_ROUTES
        for method in sorted(entry.methods - {"HEAD"})
    ]


def test_only_health_and_docs_are_open() -> None:
    undeclared = []
    for entry in _table():
        if entry.path in DOCS_ROUTES | CONSOLE_ROUTES:
            assert entry.scope is None
        elif not entry.is_api:
            raise AssertionError(f"{entry.path} is neither an endpoint nor a docs page")
        elif entry.path in OPEN_API_ROUTES:
            assert entry.scope is None, f"{entry.path} should be open"
        elif entry.scope is None:
            undeclared.append(f"{sorted(entry.methods)} {entry.path}")
    assert not undeclared, f"routes without ReadScope/WriteScope: {undeclared}"


def test_the_walk_sees_every_route() -> None:
    cases = _cases()
    paths = {path for _, path, _ in cases}
    assert {"/v1/ingest", "/v1/ingest/csv", "/v1/nodes", "/v1/nodes/{node_id}", "/v1/query", "/healthz"} <= paths
    assert ("POST", "/v1/ingest", "write") in cases and ("GET", "/v1/nodes", "read") in cases


def test_a_route_without_a_scope_is_caught() -> None:
    app = create_app(Settings(env="test"))
    router = APIRouter(prefix="/v1/forgotten")
    router.add_api_route("", lambda: {"ok": True}, methods=["GET"])
    app.include_router(router)
    entry = next(e for e in route_table(app) if e.path == "/v1/forgotten")
    assert entry.is_api and entry.scope is None


@pytest.fixture(scope="module")
def client(neo4j_settings: Settings) -> Iterator[TestClient]:
    with TestClient(create_app(neo4j_settings)) as test_client:
        yield test_client


def _concrete(path: str) -> str:
    return _PARAM.sub("x1", path)


@pytest.mark.parametrize(("method", "path", "scope"), _cases(), ids=lambda v: str(v))
def test_route_answers_by_its_declared_scope(client: TestClient, method: str, path: str, scope: str | None) -> None:
    url = _concrete(path)

    def call(key: str | None) -> int:
        headers = {"X-API-Key": key} if key is not None else {}
        return client.request(method, url, headers=headers).status_code

    if scope is None:
        assert path in OPEN_API_ROUTES
        assert call(None) not in (401, 403)
        return
    assert call(None) == 401
    assert call("not-a-key") == 401
    read = call(READ_KEY)
    write = call(WRITE_KEY)
    if scope == "write":
        assert read == 403
    else:
        assert read not in (401, 403)
    assert write not in (401, 403)
    for status in (read, write):
        assert status < 500 or status in (503, 504), f"{method} {path} answered {status}"
