"""The reconciler: Neo4j holds the truth about jobs, Redis only carries them.

Run periodically by every worker (and by ``ikg jobs reconcile``). Two repairs, both
idempotent, so any number of reconcilers may run at once:

* a ``running`` job whose heartbeat is older than ``job_stale_after_s`` lost its worker
  (SIGKILL, host down): it goes back to ``queued`` and is enqueued again; it ends
  ``cancelled`` if a cancel was requested, and ``failed`` after ``job_max_attempts``
  starts. It is never left running forever;
* a ``queued`` job that Redis no longer holds (a Redis restart without persistence, a
  publish that failed while Redis was down) is enqueued again.

Nothing is re-enqueued that may not run: a job past the limits (``services.jobs.bounds``)
or with an invalid id ends ``failed`` with the reason instead.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import redis
from celery import Celery

from services.core.settings import Settings
from services.graph.sync_client import SyncGraph, process_graph
from services.jobs.celery_app import RUN_JOB_TASK, TRAINING_QUEUE, settings_of
from services.jobs.queue import enqueue as enqueue_job

log = logging.getLogger(__name__)
Enqueue = Callable[[str], None]
CONFIRM_S = 1.0


@dataclass
class ReconcileReport:
    requeued_stale: list[str] = field(default_factory=list)
    failed_stale: list[str] = field(default_factory=list)
    cancelled_stale: list[str] = field(default_factory=list)
    """Lost while a cancel was pending: they end cancelled, never queued again."""
    reenqueued_lost: list[str] = field(default_factory=list)
    failed_refused: list[str] = field(default_factory=list)
    """Queued jobs that may not run (past the limits, invalid id): failed, not enqueued."""

    @property
    def changed(self) -> bool:
        return any(self.to_dict().values())

    def to_dict(self) -> dict[str, list[str]]:
        return asdict(self)


def reconcile_once(celery: Celery) -> ReconcileReport:
    """One round with the app's settings: what every worker runs each
    ``reconcile_every_s`` and ``ikg jobs reconcile`` runs once."""
    settings = settings_of(celery)
    return reconcile(
        graph=process_graph(settings),
        redis_client=redis.Redis.from_url(settings.redis_url, socket_timeout=5),
        enqueue=lambda job_id: (enqueue_job(celery, job_id, task=RUN_JOB_TASK, queue=TRAINING_QUEUE), None)[1],
        settings=settings,
        queue=TRAINING_QUEUE,
    )


def reconcile(
    *,
    graph: SyncGraph,
    redis_client: redis.Redis,
    enqueue: Enqueue,
    settings: Settings,
    queue: str,
    now: float | None = None,
) -> ReconcileReport:
    now = time.time() if now is None else now
    report = ReconcileReport()
    stale_before = now - settings.job_stale_after_s
    for row in graph.read_named("jobs/stale_running", stale_before=stale_before):
        done = graph.write_named(
            "jobs/requeue_stale",
            id=row["id"],
            stale_before=stale_before,
            max_attempts=settings.job_max_attempts,
            error=f"worker lost: no heartbeat for {settings.job_stale_after_s:.0f} s, "
            f"{settings.job_max_attempts} attempt(s) used",
            refusal=_refusal(graph, row["id"], settings),
            now=now,
        )
        if not done:
            continue
        if done[0]["status"] == "queued":
            enqueue(row["id"])
            report.requeued_stale.append(row["id"])
        elif done[0]["status"] == "cancelled":
            report.cancelled_stale.append(row["id"])
        else:
            report.failed_stale.append(row["id"])
    before = now - settings.job_requeue_after_s
    missing = _queued_not_in_redis(graph, redis_client, queue, before) - set(report.requeued_stale)
    if missing:
        # A message is briefly in neither the queue list nor the `unacked` hash while a
        # worker takes it (BRPOP, then HSET); look again before calling it lost.
        time.sleep(CONFIRM_S)
        missing &= _queued_not_in_redis(graph, redis_client, queue, before)
    for job_id in sorted(missing):
        refused = _refusal(graph, job_id, settings)
        if refused:
            graph.write_named("jobs/fail_queued", id=job_id, error=refused, now=now)
            report.failed_refused.append(job_id)
            continue
        enqueue(job_id)
        graph.write_named("jobs/mark_enqueued", id=job_id, now=now)
        report.reenqueued_lost.append(job_id)
    if report.changed:
        log.warning("reconciler: %s", report)
    return report


def _refusal(graph: SyncGraph, job_id: str, settings: Settings) -> str:
    from services.jobs.runner import refusal

    rows = graph.read_named("jobs/get_job", id=job_id)
    return refusal(job_id, rows[0]["job"], settings) if rows else ""


def _queued_not_in_redis(graph: SyncGraph, redis_client: redis.Redis, queue: str, before: float) -> set[str]:
    from services.jobs.queue import job_ids_in_redis

    queued = {row["id"] for row in graph.read_named("jobs/queued_jobs", before=before)}
    if not queued:
        return set()
    return queued - job_ids_in_redis(redis_client, queue)
