"""Job verbs for the API: ``create``, ``get``, ``list_jobs``, ``cancel`` (Neo4j holds the truth).

``create`` writes the Job node first and only then publishes to Redis. If Redis is
down the job is still recorded as queued and the reconciler enqueues it later, so an
accepted job is never lost.
"""

from __future__ import annotations

import asyncio
import base64
import binascii
import json
import logging
import time
import uuid
from datetime import UTC, datetime
from typing import Any

from celery import Celery

from services.core.settings import Settings
from services.graph.client import GraphClient
from services.graph.named import write_named
from services.jobs.bounds import budget_violations
from services.jobs.celery_app import RUN_JOB_TASK, TRAINING_QUEUE
from services.jobs.models import JobCreate, JobOut, JobPage
from services.jobs.queue import QueueUnavailable, enqueue
from services.ontology.violations import Violation, ViolationError

log = logging.getLogger(__name__)


class JobNotFound(LookupError):
    def __init__(self, job_id: str) -> None:
        super().__init__(f"no job with id {job_id!r}")
        self.job_id = job_id


class JobFinished(RuntimeError):
    """A cancel on a job that already succeeded or failed."""

    def __init__(self, job: JobOut) -> None:
        super().__init__(f"job {job.id} already {job.state}")
        self.job = job


class BadJobCursor(ValueError):
    pass


class QueueFull(RuntimeError):
    """``job_max_queued`` jobs are waiting already; the API answers 429 with Retry-After."""

    def __init__(self, max_queued: int, retry_after_s: int) -> None:
        super().__init__(f"{max_queued} jobs are queued already (IKG_JOB_MAX_QUEUED); retry later")
        self.retry_after_s = retry_after_s


class JobIdTaken(ValueError):
    """The id names a node that is not a job."""


def job_properties(body: JobCreate, job_id: str, now: float) -> dict[str, Any]:
    props: dict[str, Any] = {
        "name": f"{body.kind} job {job_id}",
        "kind": body.kind,
        "status": "queued",
        "spec_json": body.spec.model_dump_json(),
        "budget_json": body.budget.model_dump_json(exclude_none=True),
        "seed": body.seed,
        "config_hash": body.spec.config_hash(),
        "resource_ids": list(body.resource_ids),
        "created_ts": now,
        "enqueued_ts": now,
        "created_at": datetime.fromtimestamp(now, UTC).isoformat(),
        "progress": 0.0,
        "attempts": 0,
        "source": "api",
    }
    if body.marl_spec is not None:
        props["marl_spec_json"] = body.marl_spec.model_dump_json()
    if body.task_id:
        props["task_id"] = body.task_id
    if body.configuration_id:
        props["configuration_id"] = body.configuration_id
    return props


def check_bounds(body: JobCreate, settings: Settings) -> None:
    """Raise a 422 (:class:`ViolationError`) for every cap the job exceeds, before any work."""
    if body.kind != "training":
        return
    violations: list[Violation] = [v.under("body") for v in budget_violations(body.spec, body.budget, settings)]
    if violations:
        raise ViolationError(violations, title="Job exceeds the limits")


async def create(
    client: GraphClient,
    celery: Celery,
    *,
    body: JobCreate,
    settings: Settings,
) -> tuple[JobOut, bool]:
    """Check the limits, record the job, then enqueue it; ``(job, created)`` (False: that id existed).

    The job carries its configuration hash (the one ``/v1/configure`` gives the same
    marl_spec): the Policy the worker writes carries it, so the reuse lookup of
    Algorithm 1 finds it.
    Raises :class:`ViolationError` (caps exceeded), :class:`QueueFull` or :class:`JobIdTaken`."""
    check_bounds(body, settings)
    job_id = body.id or f"job:{uuid.uuid4().hex}"
    now = time.time()
    rows = await write_named(
        client,
        "jobs/create_job",
        id=job_id,
        props=job_properties(body, job_id, now),
        task_id=body.task_id or "",
        configuration_id=body.configuration_id or "",
        max_queued=settings.job_max_queued,
    )
    if not rows:
        raise QueueFull(settings.job_max_queued, settings.job_queue_retry_after_s)
    if not rows[0]["is_job"]:
        raise JobIdTaken(f"{job_id!r} is the id of a node that is not a job")
    created = bool(rows[0]["created"])
    if created:
        try:
            await asyncio.to_thread(enqueue, celery, job_id, task=RUN_JOB_TASK, queue=TRAINING_QUEUE)
        except QueueUnavailable:
            log.warning("Redis unavailable; job %s stays queued for the reconciler", job_id)
    return JobOut.from_props(rows[0]["job"]), created


async def get(client: GraphClient, *, job_id: str) -> JobOut:
    rows = await client.read_named("jobs/get_job", id=job_id)
    if not rows:
        raise JobNotFound(job_id)
    return JobOut.from_props(rows[0]["job"])


def _encode(job: JobOut) -> str:
    return base64.urlsafe_b64encode(json.dumps({"ts": job.created_ts, "id": job.id}).encode()).decode()


def _decode(cursor: str) -> tuple[float, str]:
    try:
        data = json.loads(base64.urlsafe_b64decode(cursor.encode()))
        return float(data["ts"]), str(data["id"])
    except (binascii.Error, ValueError, KeyError, TypeError, UnicodeDecodeError) as exc:
        raise BadJobCursor("cursor is not one this service issued") from exc


async def list_jobs(client: GraphClient, *, state: str | None, limit: int, cursor: str | None) -> JobPage:
    after_ts, after_id = _decode(cursor) if cursor else (None, None)
    rows = await client.read_named(
        "jobs/list_jobs", status=state, after_ts=after_ts, after_id=after_id, limit=limit + 1
    )
    items = [JobOut.from_props(r["job"]) for r in rows[:limit]]
    more = len(rows) > limit
    return JobPage(items=items, next_cursor=_encode(items[-1]) if more and items else None)


async def cancel(client: GraphClient, *, job_id: str) -> JobOut:
    """Queued: cancelled now. Running: the worker stops at its next heartbeat, keeping the checkpoint."""
    rows = await write_named(client, "jobs/request_cancel", id=job_id, now=time.time())
    if not rows:
        raise JobNotFound(job_id)
    job = JobOut.from_props(rows[0]["job"])
    if rows[0]["before"] in ("succeeded", "failed"):
        raise JobFinished(job)
    return job
