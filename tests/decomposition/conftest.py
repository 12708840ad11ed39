"""The IKG a user has after ``make run`` (``ikg seed``: every file of schema/seed/ and the
committed policies; an embedding model; analytics refreshed) and the API over it.

Seeding takes about a second, so one graph serves a whole test module; tests that write
to it restore what they change."""

from __future__ import annotations

import asyncio
from collections.abc import Iterator

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.decomposition import analytics
from services.decomposition.semantic_index import ensure_embeddings
from services.graph.client import GraphClient
from services.seed.default import seed_default
from tests.conftest import WRITE_KEY, wipe


@pytest.fixture(scope="module")
def dec_settings(neo4j_settings: Settings) -> Settings:
    """The test settings, with the term lexicon rebuilt on every request (no stale cache)."""
    return neo4j_settings.model_copy(update={"decomposition_cache_ttl_s": 0.0})


async def _train_and_refresh(settings: Settings) -> None:
    client = GraphClient(settings)
    try:
        await ensure_embeddings(client, settings)
        await analytics.refresh(client, damping=settings.decomposition_damping)
    finally:
        await client.close()


@pytest.fixture(scope="module")
def seeded(dec_settings: Settings, sync_driver: neo4j.Driver) -> Settings:
    wipe(sync_driver, dec_settings.neo4j_database)
    seed_default(dec_settings)
    asyncio.run(_train_and_refresh(dec_settings))
    return dec_settings


@pytest.fixture(scope="module")
def dec_api(seeded: Settings) -> Iterator[TestClient]:
    from services.api.app import create_app

    with TestClient(create_app(seeded), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client
