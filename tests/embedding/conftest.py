"""Fixtures of the embedding tests: the seed IKG in the real Neo4j with a trained model."""

from __future__ import annotations

import asyncio
from collections.abc import Coroutine
from dataclasses import dataclass
from typing import Any, TypeVar

import neo4j
import pytest
import torch

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.embedding import EmbeddingConfig, ModelInfo, train_model
from services.graph.client import GraphClient
from services.seed.loader import seed_files
from tests.conftest import wipe

T = TypeVar("T")
FAST = EmbeddingConfig(seed=0)
"""The default budget: about a second on the seed graphs, and enough to separate them."""


def run(coroutine: Coroutine[Any, Any, T]) -> T:
    return asyncio.run(coroutine)


async def with_client(settings: Settings, work: Any) -> Any:
    client = GraphClient(settings)
    try:
        return await work(client)
    finally:
        await client.close()


@dataclass(frozen=True)
class Trained:
    settings: Settings
    model: ModelInfo


def seed_and_train(driver: neo4j.Driver, settings: Settings, config: EmbeddingConfig = FAST) -> ModelInfo:
    wipe(driver, settings.neo4j_database)
    run(seed_files(default_seed_files(), settings=settings))
    return run(with_client(settings, lambda c: train_model(c, settings, config=config)))  # type: ignore[no-any-return]


@pytest.fixture(scope="module")
def trained_seed(
    sync_driver: neo4j.Driver, neo4j_settings: Settings, tmp_path_factory: pytest.TempPathFactory
) -> Trained:
    """The seed graphs with one trained model (read-only for the tests that use it)."""
    torch.set_num_threads(1)
    settings = neo4j_settings.model_copy(update={"var_dir": tmp_path_factory.mktemp("embedding_var")})
    return Trained(settings, seed_and_train(sync_driver, settings))
