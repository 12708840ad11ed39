"""Fixtures of the security tests: the API over the real Neo4j with a private artifact store."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from tests.conftest import WRITE_KEY


@pytest.fixture
def store_settings(neo4j_settings: Settings, tmp_path: Path) -> Settings:
    """The test settings with an artifact store of this test's own."""
    return neo4j_settings.model_copy(update={"artifact_dir": tmp_path / "artifacts", "runs_dir": tmp_path / "runs"})


@pytest.fixture
def store_api(store_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    """The API over an empty graph and :func:`store_settings`, with a write key."""
    from services.api.app import create_app

    with TestClient(create_app(store_settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client
