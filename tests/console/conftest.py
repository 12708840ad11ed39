"""The real stack the console is driven against, started once for the browser tests: the
test Neo4j seeded like ``make run`` (the paper's examples and the committed policy), a
Redis and an ``ikg worker`` of its own, and the API under uvicorn; plus one headless
Chromium with an empty profile. Nothing here fakes a service."""

from __future__ import annotations

import asyncio
import importlib.util
import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import httpx
import neo4j
import pytest
from playwright.sync_api import expect

from services.cli.graph_commands import default_seed_files
from services.core.settings import REPO_ROOT, Settings
from services.policies.seed import register_committed
from services.seed.loader import seed_files
from tests.api.conftest import LiveServer, free_port, serve
from tests.conftest import READ_KEY, WRITE_KEY, wipe
from tests.workers.conftest import FAST, RedisServer, WorkerProcess, launch_worker, settings_env

SCREENSHOTS_ENV = "IKG_CONSOLE_SCREENSHOTS"
"""Set to 1 to (re)write the committed screenshots in docs/console/ from this run."""
DOCS_SCREENSHOTS = REPO_ROOT / "docs" / "console"


def _browser_module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("console_browser", REPO_ROOT / "bench" / "console_browser.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


browser = _browser_module()
# Generous waits: the machine running the suite may be busy; a slow answer is not a failure.
expect.set_options(timeout=60_000)


@dataclass
class ConsoleStack:
    server: LiveServer
    settings: Settings
    worker: WorkerProcess

    @property
    def console(self) -> str:
        return f"{self.server.url}/console/"

    def api(self, key: str = WRITE_KEY) -> httpx.Client:
        return httpx.Client(base_url=self.server.url, headers={"X-API-Key": key}, timeout=120)


@pytest.fixture(scope="module")
def console_stack(
    neo4j_settings: Settings, sync_driver: neo4j.Driver, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[ConsoleStack]:
    root = tmp_path_factory.mktemp("console")
    redis = RedisServer(free_port(), root / "redis")
    redis.start()
    settings = neo4j_settings.model_copy(
        update={
            "redis_url": redis.url,
            "artifact_dir": root / "artifacts",
            "runs_dir": root / "runs",
            **FAST,
        }
    )
    wipe(sync_driver, settings.neo4j_database)
    asyncio.run(seed_files(default_seed_files(), settings=settings))
    register_committed(settings)
    worker = launch_worker(settings, "console", root)
    env = {k: v for k, v in settings_env(settings).items() if k.startswith("IKG_")}
    try:
        worker.wait_ready(timeout=600)  # it imports torch, SB3 and MuJoCo; the machine may be busy
        # A longer read timeout than the default: on a loaded machine a slow answer is still an answer.
        keys = f"{WRITE_KEY}:write,{READ_KEY}:read"
        with serve(settings, **env, IKG_API_KEYS=keys, IKG_NEO4J_READ_TIMEOUT_S="60") as server:
            yield ConsoleStack(server, settings, worker)
    finally:
        worker.stop()
        redis.stop()


@pytest.fixture(scope="module")
def chromium() -> Iterator[Any]:
    with browser.chromium() as context:
        yield context


@pytest.fixture
def shots(tmp_path: Path) -> Path:
    """Where this run's screenshots go: docs/console/ when asked for, else a temp dir."""
    if os.environ.get(SCREENSHOTS_ENV) == "1":
        DOCS_SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        return DOCS_SCREENSHOTS
    return tmp_path
