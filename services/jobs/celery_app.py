"""The Celery application on Redis (broker and result backend): queues, task names and
the app factory, shared by the API (which only publishes) and the workers.

Queues:

* ``training``: long jobs. Prefetch 1 (a worker holds only the job it trains),
  ``acks_late`` + ``reject_on_worker_lost`` (a task whose worker dies is delivered
  again, never lost), soft and hard time limits, a visibility timeout after which Redis
  re-delivers an unacknowledged task.
* ``default``: short work (reconciliation, embedding refresh, graph analytics).

Neo4j holds the truth about a job; Celery only carries it, so every task is idempotent.
The tasks themselves live in ``workers/tasks.py``; the app names that module in
``include``, so a worker imports it when it starts and a publisher never does.
"""

from __future__ import annotations

from celery import Celery
from kombu.entity import Queue

from services.core.settings import Settings

TRAINING_QUEUE = "training"
DEFAULT_QUEUE = "default"
RUN_JOB_TASK = "ikg.jobs.run"
RECONCILE_TASK = "ikg.jobs.reconcile"
PING_TASK = "ikg.ping"
COMPLEMENT_TASK = "ikg.policies.complement"
EMBEDDING_REFRESH_TASK = "ikg.embedding.refresh"
TASK_MODULES = ("workers.tasks",)
"""What a worker imports at start-up to register the tasks (Celery's ``include``)."""
WORKER_APP = "workers.app"
"""The worker's app by name (``celery -A workers.app``), which ``ikg worker`` runs."""


def make_celery(settings: Settings, *, results: bool = True) -> Celery:
    """The app; ``results=False`` for a publisher that never reads task results (the API):
    with the Redis result backend every send would otherwise subscribe to a result channel."""
    backend = settings.redis_url if results else None
    app = Celery("ikg", broker=settings.redis_url, backend=backend, include=list(TASK_MODULES), set_as_current=False)
    app.conf.update(
        task_queues=(Queue(TRAINING_QUEUE), Queue(DEFAULT_QUEUE)),
        task_default_queue=DEFAULT_QUEUE,
        task_routes={
            RUN_JOB_TASK: {"queue": TRAINING_QUEUE},
            RECONCILE_TASK: {"queue": DEFAULT_QUEUE},
            PING_TASK: {"queue": DEFAULT_QUEUE},
            COMPLEMENT_TASK: {"queue": DEFAULT_QUEUE},
            EMBEDDING_REFRESH_TASK: {"queue": DEFAULT_QUEUE},
        },
        task_serializer="json",
        result_serializer="json",
        accept_content=["json"],
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        worker_concurrency=settings.worker_concurrency,
        task_soft_time_limit=settings.training_soft_time_limit_s,
        task_time_limit=settings.training_time_limit_s,
        task_track_started=True,
        result_expires=24 * 3600,
        broker_transport_options={"visibility_timeout": settings.broker_visibility_timeout_s},
        broker_connection_retry_on_startup=True,
        broker_connection_timeout=3.0,
        # The API publishes and returns; if Redis is down the job stays queued in Neo4j
        # and the reconciler enqueues it later, so a publish must fail fast, not hang.
        task_publish_retry_policy={"max_retries": 1, "interval_start": 0.2, "interval_step": 0.2},
        worker_hijack_root_logger=False,
        worker_send_task_events=True,
        task_send_sent_event=True,
    )
    app.conf.ikg_settings = settings
    return app


def settings_of(app: Celery) -> Settings:
    settings: Settings = app.conf.ikg_settings
    return settings
