"""Putting jobs on the Celery queue, and finding which jobs Redis still holds.

The task id is ``<job id>.<random>``: one job may be enqueued more than once (the
reconciler re-enqueues what Redis lost), and the claim in Neo4j makes the extra
deliveries no-ops.
"""

from __future__ import annotations

import json
import uuid
from typing import Any

import redis
from celery import Celery

TASK_ID_SEPARATOR = "."


class QueueUnavailable(RuntimeError):
    """Redis could not take the task; the job stays queued in Neo4j for the reconciler."""


def task_id_for(job_id: str) -> str:
    return f"{job_id}{TASK_ID_SEPARATOR}{uuid.uuid4().hex[:12]}"


def job_id_of(task_id: str) -> str:
    return task_id.rsplit(TASK_ID_SEPARATOR, 1)[0]


def enqueue(celery: Celery, job_id: str, *, task: str, queue: str) -> str:
    """Publish the job's task; return the Celery task id."""
    task_id = task_id_for(job_id)
    try:
        celery.send_task(task, args=[{"job_id": job_id}], task_id=task_id, queue=queue, retry=True)
    except Exception as exc:  # kombu raises OperationalError / redis errors / OSError
        raise QueueUnavailable(f"could not enqueue {job_id}: {exc}") from exc
    return task_id


def _task_ids_in(raw: bytes | str) -> str | None:
    try:
        message: Any = json.loads(raw)
    except ValueError:
        return None
    if isinstance(message, list) and message:  # the `unacked` hash stores [message, exchange, key]
        message = message[0]
    if not isinstance(message, dict):
        return None
    headers = message.get("headers") or {}
    task_id = headers.get("id") if isinstance(headers, dict) else None
    return task_id if isinstance(task_id, str) else None


def job_ids_in_redis(client: redis.Redis, queue: str) -> set[str]:
    """Jobs with a message waiting in ``queue`` or delivered but not yet acknowledged."""
    found: set[str] = set()
    keys = [queue, *(k for k in client.scan_iter(match=f"{queue}\x06\x16*"))]
    for key in keys:
        for raw in client.lrange(key, 0, -1):
            task_id = _task_ids_in(raw)
            if task_id:
                found.add(job_id_of(task_id))
    for raw in client.hvals("unacked"):
        task_id = _task_ids_in(raw)
        if task_id:
            found.add(job_id_of(task_id))
    return found
