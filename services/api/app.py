"""Application factory."""

from __future__ import annotations

import asyncio
import gc
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from celery import Celery
from fastapi import FastAPI
from fastapi_offline import FastAPIOffline

from services.api.guard import RequestGuard
from services.api.openapi import complete_openapi
from services.api.problems import install_problem_handlers
from services.api.routes import (
    auth,
    decomposition,
    embeddings,
    extraction,
    health,
    ingest,
    jobs,
    nodes,
    ontology,
    policies,
    quality,
    query,
    semantic,
)
from services.console.router import mount_console
from services.core.settings import Settings, get_settings
from services.decomposition.semantic_index import semantic_index
from services.decomposition.terms import lexicon_cache
from services.embedding.refresh_schedule import RefreshScheduler
from services.graph.client import GraphClient, GraphUnavailable
from services.graph.queries import get_queries
from services.jobs.celery_app import make_celery
from services.offload.pool import ProcessPool, install, installed
from services.ontology import get_ontology
from services.ontology.docs import render_markdown
from services.ontology.validation import warm_validators
from services.policies.store import ArtifactStore
from services.quality.service import QualityGate

log = logging.getLogger(__name__)

DESCRIPTION = """
An industrial knowledge graph (IKG) over Neo4j for self-configuring multi-robot
manufacturing tasks (IKG + parameter-shared SAC, after "Towards Self-X Cognitive
Manufacturing Network").

Authenticate with an `X-API-Key` header; keys come from `IKG_API_KEYS` with `read`
or `write` scope. Errors are `application/problem+json`; a 422 lists every
violation with its JSON path. The ontology (labels, relationship types, typed
properties) is listed under the *ontology* tag below and served at `/v1/ontology`.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()
    queries = get_queries()
    # Every statement the code declared must load: a missing file stops the start here.
    queries.check()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        client = GraphClient(settings, queries)
        app.state.graph = client
        app.state.semantic_index = semantic_index(client)
        try:
            await client.ensure_schema()
        except GraphUnavailable:
            # Start anyway: /readyz reports it and the schema is applied on first use.
            log.warning("Neo4j is not reachable at start-up; will retry on first request")
        settle_heap()
        # The fork server of the CPU workers starts in the background; workers on first use.
        install(pool)
        loop = asyncio.get_running_loop()
        loop.run_in_executor(None, pool.warm_up)
        loop.run_in_executor(None, warm_validators, queries.ontology)
        yield
        if installed() is pool:
            install(None)
        pool.close()
        lexicon_cache(client).close()
        await client.close()
        app.state.embedding_refresh.close()

    # Swagger UI and ReDoc from files installed with fastapi-offline, not a CDN: the docs
    # work on an air-gapped network.
    app: FastAPI = FastAPIOffline(
        title="IKG-MARL service",
        version="0.1.0",
        description=DESCRIPTION,
        lifespan=lifespan,
        openapi_tags=[
            {"name": "ingest", "description": "Validated, transactional, idempotent writes."},
            {"name": "nodes", "description": "Look-ups, fuzzy search and neighbourhoods."},
            {"name": "query", "description": "Rule-based search (Task_search_rule)."},
            {
                "name": "embeddings",
                "description": "GCN + TransE graph embeddings (Eq. 1-3): semantic search and model status.",
            },
            {
                "name": "decomposition",
                "description": "Task decomposition and configuration searching (Algorithm 1, section 3.1.2).",
            },
            {"name": "ontology", "description": render_markdown(get_ontology()).split("\n", 1)[1]},
            {"name": "jobs", "description": "Training jobs on the Celery worker pool (queued -> running -> final)."},
            {"name": "policies", "description": "Trained policies, their artifacts and learning curves."},
            {"name": "quality", "description": "Quality check: uniqueness, validity, consistency, dangling, orphan."},
            {"name": "health", "description": "Liveness and readiness."},
            {"name": "auth", "description": "The scope of the presented API key."},
        ],
    )
    app.state.settings = settings
    pool = app.state.cpu = cpu_pool(settings)
    app.state.quality_gate = QualityGate(settings.quality_concurrency, settings.retry_after_s)
    app.state.celery = _make_celery(settings)
    app.state.embedding_refresh = RefreshScheduler(settings, app.state.celery)
    app.state.artifacts = ArtifactStore.from_settings(settings)

    def openapi() -> dict[str, Any]:
        return complete_openapi(app, queries.ontology, settings)

    app.openapi = openapi  # type: ignore[method-assign]
    app.state.ontology = queries.ontology
    install_problem_handlers(app, retry_after_s=settings.retry_after_s)
    # Auth and the body limit, before any body is read (see services/api/guard.py).
    app.add_middleware(RequestGuard)
    app.include_router(health.router)
    app.include_router(ingest.router)
    app.include_router(nodes.router)
    app.include_router(query.router)
    app.include_router(semantic.router)
    app.include_router(embeddings.router)
    app.include_router(decomposition.router)
    app.include_router(ontology.router)
    app.include_router(jobs.router)
    app.include_router(policies.router)
    app.include_router(extraction.router)
    app.include_router(quality.router)
    app.include_router(auth.router)
    mount_console(app)
    return app


GC_THRESHOLDS = (10_000, 50, 100)
"""Collector thresholds while serving (CPython's defaults are 700, 10, 10)."""


def settle_heap() -> None:
    """Take what start-up loaded out of the garbage collector's sight, and collect less often.

    The app holds about 150k long-lived objects once imported (FastAPI, pydantic, the driver,
    MuJoCo for the policy specs). A full collection walks them all, about 50 ms here, and
    under load such pauses set the tail: freezing them and raising the thresholds took the
    p99 of ``GET /v1/nodes/{id}`` at 8 connections from 62 to 15 ms (one A/B run under
    the load of ``bench/bench_read_throughput.py``). Request garbage is still collected,
    just in larger, cheaper batches."""
    gc.collect()
    gc.freeze()
    gc.set_threshold(*GC_THRESHOLDS)


def cpu_pool(settings: Settings) -> ProcessPool:
    """The worker processes for extraction, spec sheets, quality checks and inference."""
    return ProcessPool(
        workers=settings.cpu_workers,
        queue=settings.cpu_queue,
        queue_wait_s=settings.cpu_queue_wait_s,
        max_tasks=settings.cpu_worker_max_tasks,
        retry_after_s=settings.retry_after_s,
        preload=("services.offload.warm",),
    )


def _make_celery(settings: Settings) -> Celery:
    """The API only publishes; the app connects to Redis on first use, not at start-up."""
    return make_celery(settings, results=False)
