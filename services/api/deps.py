"""Dependencies shared by the routers: the graph client, the settings, the ontology, the
Celery publisher, the artifact store, the semantic index and the API-key scopes. Every
``*Dep`` alias lives here.

**Every route declares a scope**, on its router or on the route itself::

    router = APIRouter(prefix="/v1/things", tags=["things"], dependencies=[ReadScope])
    @router.post("", dependencies=[WriteScope])   # a write inside a read router

``WriteScope`` includes read. Routes without a scope are open; only ``/healthz``,
``/readyz`` and the docs may be (``tests/api/test_route_scopes.py`` walks the route table
and fails on any other). :func:`route_table` reads the declarations back; the
authentication middleware (services/api/guard.py) uses it to answer 401/403 before the
request body is read, and the OpenAPI document to list 401/403 per route.

They are ``async`` on purpose: FastAPI runs sync dependencies in a thread pool, which
costs a thread hand-off per dependency on every request (measured in bench_api_latency)."""

from __future__ import annotations

import re
import secrets
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Annotated, Any, TypeVar

from celery import Celery
from fastapi import Depends, FastAPI, HTTPException, Request, Security
from fastapi.routing import APIRoute, iter_route_contexts
from fastapi.security import APIKeyHeader

from services.core.settings import Scope, Settings
from services.decomposition.semantic import SemanticIndex
from services.embedding.refresh_schedule import RefreshScheduler
from services.graph.client import GraphClient
from services.ontology import Ontology
from services.policies.store import ArtifactStore

T = TypeVar("T")
API_KEY_HEADER = "X-API-Key"
_api_key_header = APIKeyHeader(name=API_KEY_HEADER, auto_error=False, description="A key from IKG_API_KEYS.")


def _from_state(attribute: str, kind: type[T]) -> Callable[[Request], Awaitable[T]]:
    """A dependency returning ``app.state.<attribute>`` (set once by the app's lifespan)."""

    async def dependency(request: Request) -> T:
        value: T = getattr(request.app.state, attribute)
        return value

    dependency.__name__ = f"get_{attribute}"
    return dependency


ClientDep = Annotated[GraphClient, Depends(_from_state("graph", GraphClient))]
CeleryDep = Annotated[Celery, Depends(_from_state("celery", Celery))]
"""Publishes tasks (the API never reads their results)."""
StoreDep = Annotated[ArtifactStore, Depends(_from_state("artifacts", ArtifactStore))]
IndexDep = Annotated[SemanticIndex, Depends(_from_state("semantic_index", SemanticIndex))]
"""The graph embeddings as the decomposition's semantic steps use them (Eqs. 2-3)."""
RefreshDep = Annotated[RefreshScheduler, Depends(_from_state("embedding_refresh", RefreshScheduler))]
"""Asks for the debounced embedding refresh after a write (``services.embedding.refresh_schedule``)."""
SettingsDep = Annotated[Settings, Depends(_from_state("settings", Settings))]
OntologyDep = Annotated[Ontology, Depends(_from_state("ontology", Ontology))]


class AuthProblem(HTTPException):
    """401 (no or unknown key) or 403 (read key on a write route)."""


def authorize(key: str | None, needed: Scope, settings: Settings) -> Scope:
    """The scope of ``key`` if it may do ``needed``; :class:`AuthProblem` otherwise."""
    if not key:
        raise AuthProblem(401, f"missing {API_KEY_HEADER} header", headers={"WWW-Authenticate": "ApiKey"})
    scope: Scope | None = None
    for known, known_scope in settings.api_key_scopes.items():
        if secrets.compare_digest(known.encode(), key.encode()):
            scope = known_scope
    if scope is None:
        raise AuthProblem(401, "unknown API key", headers={"WWW-Authenticate": "ApiKey"})
    if needed == "write" and scope != "write":
        raise AuthProblem(403, "this API key has read scope; the operation needs write")
    return scope


async def require_read(settings: SettingsDep, key: Annotated[str | None, Security(_api_key_header)]) -> Scope:
    return authorize(key, "read", settings)


async def require_write(settings: SettingsDep, key: Annotated[str | None, Security(_api_key_header)]) -> Scope:
    return authorize(key, "write", settings)


ReadScope = Depends(require_read)
WriteScope = Depends(require_write)
_SCOPE_OF: dict[Any, Scope] = {require_read: "read", require_write: "write"}


def declared_scope(route: Any) -> Scope | None:
    """The strongest scope among a route's dependencies (router ones included), or None.
    ``route`` is an ``APIRoute`` or one of FastAPI's route contexts (both have ``dependant``)."""
    found: set[Scope] = set()
    root = getattr(route, "dependant", None)
    stack = [root] if root is not None else []
    while stack:
        dependant = stack.pop()
        if dependant.call in _SCOPE_OF:
            found.add(_SCOPE_OF[dependant.call])
        stack.extend(dependant.dependencies)
    if "write" in found:
        return "write"
    return "read" if found else None


@dataclass(frozen=True)
class RouteEntry:
    """One row of the app's route table: what the auth middleware and the scope test read."""

    path: str
    methods: frozenset[str]
    regex: re.Pattern[str]
    scope: Scope | None
    is_api: bool
    """An ``APIRoute`` (an endpoint of ours) rather than a mount or the OpenAPI document."""

    def matches(self, method: str, path: str) -> bool:
        wanted = "GET" if method == "HEAD" else method
        return (not self.methods or wanted in self.methods) and self.regex.match(path) is not None


def route_table(app: FastAPI) -> list[RouteEntry]:
    """Every route of ``app`` (included routers flattened) with its declared scope."""
    table = []
    for ctx in iter_route_contexts(app.routes):
        original = ctx.original_route
        regex = getattr(ctx, "path_regex", None)
        if regex is None:
            continue
        table.append(
            RouteEntry(
                path=str(ctx.path),
                methods=frozenset(ctx.methods or ()),
                regex=regex,
                scope=declared_scope(ctx) if isinstance(original, APIRoute) else None,
                is_api=isinstance(original, APIRoute),
            )
        )
    return table
