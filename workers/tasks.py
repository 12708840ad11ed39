"""Thin Celery tasks: validate the payload, call a service function, report progress.

Progress goes into the Job node in Neo4j (the heartbeat in ``services.jobs.runner``),
which is what the API reads; Celery's own result only records the outcome.
"""

from __future__ import annotations

import json
import logging
import os
import threading
from typing import Any

from celery import Task
from celery.signals import worker_init, worker_process_init, worker_ready, worker_shutdown
from pydantic import BaseModel, ConfigDict, Field

from services.embedding.refresh_schedule import run_scheduled_refresh
from services.graph.sync_client import process_graph
from services.ingest.models import NODE_ID_PATTERN
from services.jobs.celery_app import (
    COMPLEMENT_TASK,
    DEFAULT_QUEUE,
    EMBEDDING_REFRESH_TASK,
    PING_TASK,
    RECONCILE_TASK,
    RUN_JOB_TASK,
    settings_of,
)
from services.jobs.outcome import AttemptOutcome
from services.jobs.reconciler import reconcile_once
from services.jobs.runner import run_job
from services.policies.complement import run_complement
from workers.app import app

log = logging.getLogger(__name__)


class JobPayload(BaseModel):
    """What a job message carries: only the id; everything else is read from Neo4j."""

    model_config = ConfigDict(extra="forbid")
    job_id: str = Field(pattern=NODE_ID_PATTERN, max_length=200)


class ComplementPayload(BaseModel):
    model_config = ConfigDict(extra="forbid")
    job_id: str = Field(pattern=NODE_ID_PATTERN, max_length=200)
    configuration_id: str = Field(pattern=NODE_ID_PATTERN, max_length=200)
    new_node_ids: list[str] = Field(max_length=100)


def _queue_complement(outcome: AttemptOutcome) -> None:
    payload = {k: outcome.to_dict()[k] for k in ("job_id", "configuration_id", "new_node_ids")}
    app.send_task(COMPLEMENT_TASK, args=[payload], queue=DEFAULT_QUEUE)


@app.task(name=RUN_JOB_TASK, bind=True, acks_late=True, reject_on_worker_lost=True)
def run_job_task(self: Task, payload: dict[str, Any]) -> dict[str, Any]:
    job = JobPayload.model_validate(payload)
    settings = settings_of(app)
    return run_job(job.job_id, settings=settings, graph=process_graph(settings), on_policy=_queue_complement).to_dict()


@app.task(name=COMPLEMENT_TASK, acks_late=True)
def complement_task(payload: dict[str, Any]) -> dict[str, Any]:
    """Eq. 13 after a write-back: embed the new nodes, fuse similar configurations."""
    body = ComplementPayload.model_validate(payload)
    settings = settings_of(app)
    report = run_complement(settings, configuration_id=body.configuration_id, new_node_ids=body.new_node_ids)
    process_graph(settings).write_named(
        "jobs/set_job_props", id=body.job_id, props={"complement_json": json.dumps(report)}
    )
    return report


@app.task(name=EMBEDDING_REFRESH_TASK, acks_late=True)
def embedding_refresh_task() -> dict[str, Any]:
    """Re-embed what ingests made stale (debounced; queued by the API after a write)."""
    return run_scheduled_refresh(settings_of(app))


@app.task(name=RECONCILE_TASK)
def reconcile_task() -> dict[str, list[str]]:
    return reconcile_once(app).to_dict()


@app.task(name=PING_TASK)
def ping_task() -> str:
    """A bare round trip through Redis and a worker (the queue benchmark's baseline)."""
    return "pong"


@worker_init.connect
def _preload_training(**_: Any) -> None:
    """Import torch, SB3 and MuJoCo once in the main process, so pool children (forked
    from it) start a training job at once instead of importing for seconds."""
    import services.marl.train  # noqa: F401


@worker_process_init.connect
def _limit_threads(**_: Any) -> None:
    """Each pool process trains with ``worker_torch_threads`` so N workers share the cores."""
    import torch

    threads = settings_of(app).worker_torch_threads
    os.environ["OMP_NUM_THREADS"] = str(threads)
    torch.set_num_threads(threads)


_stop_reconciler = threading.Event()


def _reconcile_forever() -> None:
    every = settings_of(app).reconcile_every_s
    while True:
        try:
            reconcile_once(app)
        except Exception:  # Neo4j or Redis down: try again next round
            log.warning("reconciler round failed", exc_info=True)
        if _stop_reconciler.wait(every):
            return


@worker_ready.connect
def _start_reconciler(**_: Any) -> None:
    threading.Thread(target=_reconcile_forever, name="ikg-reconciler", daemon=True).start()


@worker_shutdown.connect
def _stop(**_: Any) -> None:
    _stop_reconciler.set()
