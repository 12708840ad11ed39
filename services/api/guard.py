"""Limits before work: an ASGI middleware that runs before any body is read.

1. The route's declared scope (see :func:`services.api.deps.declared_scope`) is checked
   against ``X-API-Key``: a request without a valid key is answered 401/403 at once, and
   its body is never read, so a 1 GB upload without a key costs nothing.
2. A ``Content-Length`` above ``IKG_MAX_BODY_BYTES`` is answered 413 at once; a body
   without one (chunked) is counted while it streams in and cut off with 413 at the limit.
   This holds for JSON and multipart alike, because both read through ``receive``.
"""

from __future__ import annotations

from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from services.api.deps import API_KEY_HEADER, AuthProblem, RouteEntry, authorize, route_table
from services.api.problems import problem
from services.core.settings import Scope as Scope_
from services.core.settings import Settings


class BodyTooLarge(HTTPException):
    def __init__(self, limit: int) -> None:
        super().__init__(413, f"the request body is larger than {limit} bytes (IKG_MAX_BODY_BYTES)")


class RequestGuard:
    def __init__(self, app: ASGIApp) -> None:
        self.app = app
        self._table: list[RouteEntry] | None = None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        settings: Settings = scope["app"].state.settings
        needed = self._needed_scope(scope)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        if needed is not None:
            try:
                authorize(headers.get(API_KEY_HEADER.lower()), needed, settings)
            except AuthProblem as exc:
                response = problem(
                    exc.status_code,
                    "Unauthorized" if exc.status_code == 401 else "Forbidden",
                    str(exc.detail),
                    headers=dict(exc.headers) if exc.headers else None,
                )
                await response(scope, receive, send)
                return
        limit = settings.max_body_bytes
        declared = headers.get("content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > limit):
            status, title = (413, "Payload too large") if declared.isdigit() else (400, "Bad request")
            detail = str(BodyTooLarge(limit).detail) if status == 413 else "invalid Content-Length"
            await problem(status, title, detail, headers={"Connection": "close"})(scope, receive, send)
            return
        await self.app(scope, _counting(receive, limit), send)

    def _needed_scope(self, scope: Scope) -> Scope_ | None:
        # Built on the first request, once every router (ours and others') is included.
        if self._table is None:
            self._table = route_table(scope["app"])
        for entry in self._table:
            if entry.matches(scope["method"], scope["path"]):
                return entry.scope
        return None


def _counting(receive: Receive, limit: int) -> Receive:
    seen = 0

    async def wrapped() -> Message:
        nonlocal seen
        message = await receive()
        if message["type"] == "http.request":
            seen += len(message.get("body", b""))
            if seen > limit:
                raise BodyTooLarge(limit)
        return message

    return wrapped
