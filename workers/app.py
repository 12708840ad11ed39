"""The worker's Celery app (``celery -A workers.app`` / ``ikg worker``), configured from
the environment. Queues, task names and the factory live in
:mod:`services.jobs.celery_app`; the app's ``include`` makes a worker import
``workers.tasks`` at start-up, so this module and the tasks do not import each other."""

from __future__ import annotations

from services.core.settings import get_settings
from services.jobs.celery_app import make_celery

app = make_celery(get_settings())
