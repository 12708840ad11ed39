"""Errors as problem+json (RFC 9457). A client never sees a stack trace.

Every 422 has one shape: ``type``, ``title``, ``status``, ``detail`` and ``violations``,
a list of ``{path, message, type}``. Only an unreachable Neo4j (or one that stays busy
after retries) gives 503, and only a query past its timeout gives 504.
"""

from __future__ import annotations

import logging
from collections.abc import Awaitable, Callable
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from neo4j.exceptions import ConstraintError
from starlette.exceptions import HTTPException as StarletteHTTPException

from services.api.deps import route_table
from services.decomposition.service import NothingToSimulate
from services.embedding.errors import ModelUnusable, NoEmbeddingModel
from services.graph.client import GraphBusy, GraphTimeout, GraphUnavailable
from services.ingest.csv_reader import TooManyRows
from services.ingest.writer import BatchTooLarge
from services.jobs.service import BadJobCursor, JobFinished, JobIdTaken, JobNotFound, QueueFull
from services.nodes.service import BadCursor, NodeNotFound
from services.offload.pool import PoolBusy, WorkFailed, WorkTimeout
from services.ontology.violations import Violation, ViolationError, bad_cursor
from services.policies.service import ArtifactUnavailable, PolicyNotFound
from services.policies.store import ArtifactCorrupt, ArtifactMissing

log = logging.getLogger(__name__)
PROBLEM_JSON = "application/problem+json"
TRAIN_HINT = "No embedding model exists yet. Train one with `ikg embed train` (or the embedding refresh job)."


def problem(
    status: int,
    title: str,
    detail: str | None = None,
    *,
    violations: list[dict[str, str]] | None = None,
    headers: dict[str, str] | None = None,
    type_: str = "about:blank",
) -> JSONResponse:
    body: dict[str, Any] = {"type": type_, "title": title, "status": status}
    if detail:
        body["detail"] = detail
    if violations is not None:
        body["violations"] = violations
    return JSONResponse(body, status_code=status, headers=headers, media_type=PROBLEM_JSON)


def violation_problem(exc: ViolationError) -> JSONResponse:
    return problem(422, exc.title, exc.detail, violations=[v.as_dict() for v in exc.violations])


def request_violations(exc: RequestValidationError) -> list[Violation]:
    """FastAPI's request errors, located as ``body.nodes[0].id``, ``query.limit``, ..."""
    out = []
    for error in exc.errors():
        loc = tuple(p if isinstance(p, int) else str(p) for p in error["loc"])
        if not loc or loc[0] not in ("body", "query", "path", "header", "cookie"):
            loc = ("body", *loc)
        out.append(Violation(loc, str(error["msg"]), str(error["type"])))
    return out


def install_problem_handlers(app: FastAPI, *, retry_after_s: int) -> None:
    retry = {"Retry-After": str(retry_after_s)}

    @app.exception_handler(RequestValidationError)
    async def _invalid_request(_: Request, exc: RequestValidationError) -> JSONResponse:
        return violation_problem(ViolationError(request_violations(exc)))

    @app.exception_handler(ViolationError)
    async def _violations(_: Request, exc: ViolationError) -> JSONResponse:
        return violation_problem(exc)

    @app.exception_handler(BadCursor)
    @app.exception_handler(BadJobCursor)
    async def _bad_cursor(_: Request, exc: Exception) -> JSONResponse:
        return violation_problem(ViolationError([bad_cursor(("query", "cursor"), str(exc))]))

    @app.exception_handler(NothingToSimulate)
    async def _nothing_to_simulate(_: Request, exc: NothingToSimulate) -> JSONResponse:
        detail = "The task names no resource that the IKG knows and the simulator can model."
        return problem(422, "Nothing to simulate", detail, violations=[v.as_dict() for v in exc.violations])

    @app.exception_handler(NoEmbeddingModel)
    async def _no_embedding_model(_: Request, exc: NoEmbeddingModel) -> JSONResponse:
        return problem(409, "No embedding model", TRAIN_HINT, type_="/problems/no-embedding-model")

    @app.exception_handler(ModelUnusable)
    async def _embedding_model_unusable(_: Request, exc: ModelUnusable) -> JSONResponse:
        detail = f"{exc}. Retrain with `ikg embed train` (a model node the service did not write can be deleted)."
        return problem(409, "Embedding model unusable", detail, type_="/problems/embedding-model-unusable")

    @app.exception_handler(QueueFull)
    async def _queue_full(_: Request, exc: QueueFull) -> JSONResponse:
        return problem(429, "Too many queued jobs", str(exc), headers={"Retry-After": str(exc.retry_after_s)})

    @app.exception_handler(GraphUnavailable)
    async def _unavailable(_: Request, exc: GraphUnavailable) -> JSONResponse:
        return problem(
            503, "Knowledge graph unavailable", "Neo4j cannot be reached right now; retry later.", headers=retry
        )

    @app.exception_handler(GraphBusy)
    async def _busy(_: Request, exc: GraphBusy) -> JSONResponse:
        return problem(503, "Knowledge graph busy", str(exc), headers=retry)

    @app.exception_handler(GraphTimeout)
    async def _timeout(_: Request, exc: GraphTimeout) -> JSONResponse:
        return problem(504, "Query timed out", f"{exc}; narrow the query (labels, types, fewer hops)")

    @app.exception_handler(PoolBusy)
    async def _pool_busy(_: Request, exc: PoolBusy) -> JSONResponse:
        return problem(429, "Too many heavy requests", str(exc), headers={"Retry-After": str(exc.retry_after_s)})

    @app.exception_handler(WorkTimeout)
    async def _work_timeout(_: Request, exc: WorkTimeout) -> JSONResponse:
        return problem(504, "Work timed out", f"{exc}, its time bound; it was stopped and nothing was written")

    @app.exception_handler(WorkFailed)
    async def _work_failed(_: Request, exc: WorkFailed) -> JSONResponse:
        return problem(500, "Internal error", "The error was logged; no details are exposed.")

    for error, (status, title) in PLAIN_PROBLEMS.items():
        app.add_exception_handler(error, _plain_problem(status, title))

    @app.exception_handler(ConstraintError)
    async def _conflict(_: Request, exc: ConstraintError) -> JSONResponse:
        # Only after the writer's own retries: another request kept creating the same ids.
        return problem(409, "Conflicting concurrent write", "Another request wrote the same ids; retry the request.")

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        headers = dict(exc.headers) if exc.headers else {}
        if exc.status_code == 405:
            # Starlette names the methods of the one route it tried; a path may have several.
            headers["Allow"] = ", ".join(allowed_methods(request))
        return problem(exc.status_code, TITLES.get(exc.status_code, "Error"), str(exc.detail), headers=headers or None)

    @app.exception_handler(Exception)
    async def _unexpected(_: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error")
        return problem(500, "Internal error", "The error was logged; no details are exposed.")


PLAIN_PROBLEMS: dict[type[Exception], tuple[int, str]] = {
    JobNotFound: (404, "Job not found"),
    JobFinished: (409, "Job already finished"),
    JobIdTaken: (409, "Id taken"),
    BatchTooLarge: (413, "Batch too large"),
    TooManyRows: (413, "Batch too large"),
    NodeNotFound: (404, "Node not found"),
    PolicyNotFound: (404, "Policy not found"),
    ArtifactUnavailable: (404, "Artifact not in the store"),
    ArtifactMissing: (404, "Artifact not in the store"),
    ArtifactCorrupt: (404, "Artifact failed its sha256 check"),
}
"""Errors whose message is the whole detail: exception type -> (status, title)."""


def _plain_problem(status: int, title: str) -> Callable[[Request, Exception], Awaitable[JSONResponse]]:
    async def handle(_: Request, exc: Exception) -> JSONResponse:
        return problem(status, title, str(exc))

    return handle


def allowed_methods(request: Request) -> list[str]:
    """Every method some route of the app answers on this request's path."""
    path = request.url.path
    found = {m for entry in route_table(request.app) if entry.regex.match(path) for m in entry.methods}
    return sorted(found)


TITLES = {
    400: "Bad request",
    401: "Unauthorized",
    403: "Forbidden",
    404: "Not found",
    405: "Method not allowed",
    409: "Conflict",
    413: "Payload too large",
    415: "Unsupported media type",
    429: "Too many requests",
}
