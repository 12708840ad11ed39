"""Embeddings kept current after ingests: a debounced refresh on the default Celery queue.

An ingest that changes the graph already marks what it touched as stale (the ingest
writer clears ``embedding_version`` of a node whose features changed; an added or
removed edge changes the degree stored with the embedding, see
``cypher/embedding/stale_nodes.cypher``). Searches stay correct meanwhile, since a node
without a current embedding is embedded on the fly (the inductive path), but only nodes
with a current embedding are in the vector index. So after an ingest the API asks for a
refresh, :func:`services.embedding.inductive.refresh`, which re-embeds the stale nodes and
their neighbours with the trained weights (no retraining).

Debounced: the first ingest of a burst sets a Redis key (``SET NX``) and publishes one
task with a countdown of ``IKG_EMBEDDING_REFRESH_DEBOUNCE_S``; ingests while the key is
set publish nothing. The task clears the key before it reads the graph, so an ingest
that lands during a refresh schedules the next one: every ingest is followed by a
refresh that starts after it. The key expires on its own, so a lost task (a worker down,
Redis flushed) only delays the refresh until the next ingest.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

import redis
from celery import Celery

from services.core.settings import Settings
from services.graph.client import GraphClient
from services.ingest.models import IngestResult
from services.jobs.celery_app import DEFAULT_QUEUE, EMBEDDING_REFRESH_TASK

log = logging.getLogger(__name__)

PENDING_KEY = "ikg:embedding:refresh:pending"
PENDING_GRACE_S = 600
"""The pending key outlives the countdown by this much, time for a busy worker to start the task."""


def changes_graph(result: IngestResult | None) -> bool:
    """Whether an ingest wrote anything (an all-unchanged or dry-run ingest needs no refresh)."""
    if result is None:
        return False
    return any(c.created or c.updated for c in (result.nodes, result.edges))


class RefreshScheduler:
    """What the API uses to ask for a refresh; one per app (it holds a Redis connection pool)."""

    def __init__(self, settings: Settings, celery: Celery) -> None:
        self.settings = settings
        self.celery = celery
        self._redis: redis.Redis | None = None

    def _client(self) -> redis.Redis:
        if self._redis is None:
            self._redis = redis.Redis.from_url(self.settings.redis_url, socket_timeout=2, socket_connect_timeout=2)
        return self._redis

    def close(self) -> None:
        if self._redis is not None:
            self._redis.close()
            self._redis = None

    def request(self) -> bool:
        """Publish one refresh unless one is pending; True when this call published it. Blocking."""
        debounce = self.settings.embedding_refresh_debounce_s
        client = self._client()
        if not client.set(PENDING_KEY, "1", nx=True, ex=int(debounce) + PENDING_GRACE_S):
            return False
        try:
            self.celery.send_task(EMBEDDING_REFRESH_TASK, queue=DEFAULT_QUEUE, countdown=debounce)
        except Exception:
            client.delete(PENDING_KEY)
            raise
        return True

    async def after_ingest(self, result: IngestResult | None) -> None:
        """Ask for a refresh when ``result`` changed the graph. Never fails the ingest: with
        Redis down it logs, and the next ingest (or ``ikg embed refresh``) catches up."""
        if not changes_graph(result):
            return
        try:
            await asyncio.to_thread(self.request)
        except Exception as exc:  # Redis or the broker unreachable: the write itself succeeded
            log.warning("could not queue the embedding refresh: %s", exc)


def run_scheduled_refresh(settings: Settings) -> dict[str, Any]:
    """The worker side: clear the pending key, then refresh. Blocking (one event loop)."""
    from services.embedding import ModelUnusable, NoEmbeddingModel, refresh

    redis.Redis.from_url(settings.redis_url, socket_timeout=5).delete(PENDING_KEY)

    async def go() -> dict[str, Any]:
        client = GraphClient(settings)
        try:
            result = await refresh(client, settings)
        except NoEmbeddingModel:
            return {"skipped": "no embedding model trained yet"}
        except ModelUnusable as exc:
            return {"skipped": f"the embedding model is unusable: {exc}"}
        finally:
            await client.close()
        return {"version": result.version, "stale_before": result.stale_before, "refreshed": result.refreshed}

    return asyncio.run(go())
