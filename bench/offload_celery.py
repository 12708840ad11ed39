"""The Celery side of ``bench_worst_case_latency.py``: the same CPU work as the service's
process pool (``plan_text``), as a task on the ``default`` queue, so the two ways of
taking work off the event loop are measured on identical work.

Started by the benchmark as ``celery -A offload_celery worker -Q default``."""

from __future__ import annotations

from services.core.settings import get_settings
from services.extraction.models import TextDocument
from services.extraction.service import plan_text
from services.jobs.celery_app import DEFAULT_QUEUE, make_celery

TASK = "bench.offload.plan_text"
app = make_celery(get_settings())
app.conf.task_routes = {TASK: {"queue": DEFAULT_QUEUE}}


@app.task(name=TASK)
def plan_text_task(text: str) -> int:
    """The dry-run answer of one document; returns its size (the answer crosses Redis as JSON)."""
    planned = plan_text([TextDocument(id="doc", text=text)], [], get_settings(), True)
    return len(planned.body)
