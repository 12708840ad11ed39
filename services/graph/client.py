"""Driver lifecycle and the few primitives every repository uses.

The service always talks to Neo4j through the official async ``neo4j`` driver
(with its Rust extension installed). Errors leave this module as one of four kinds,
which the API maps to problems:

- :class:`GraphUnavailable` (503 + Retry-After): Neo4j cannot be reached or refuses our
  credentials; the driver reconnects by itself once it is back, and the schema is
  checked again then.
- :class:`GraphTimeout` (504): the transaction ran past its timeout
  (``IKG_NEO4J_READ_TIMEOUT_S`` / ``IKG_NEO4J_WRITE_TIMEOUT_S``) and Neo4j stopped it.
- :class:`GraphBusy` (503 + Retry-After): a transient error (deadlock, memory pool full)
  that was still failing after the driver's bounded retries with back-off.
- ``neo4j.exceptions.ConstraintError`` (409): a concurrent write won a uniqueness race
  that the caller's own retries could not resolve.

Anything else (a Cypher error, a driver misuse) is a bug and stays a 500.
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Awaitable, Callable
from typing import Any, TypeVar

import neo4j
from neo4j import AsyncDriver, AsyncGraphDatabase, AsyncManagedTransaction
from neo4j.auth_management import AsyncAuthManagers
from neo4j.exceptions import (
    AuthError,
    ClientError,
    ConnectionAcquisitionTimeoutError,
    ConnectionPoolError,
    DatabaseUnavailable,
    ServiceUnavailable,
    SessionExpired,
    TransientError,
)

from services.core.settings import Settings
from services.graph.queries import QueryLibrary, get_queries, named
from services.graph.schema_setup import schema_statements

log = logging.getLogger(__name__)
T = TypeVar("T")

# "The database is not reachable (or not usable with our credentials) right now", not
# "the query is wrong". OSError is deliberately absent: a missing file is a bug, not an outage.
_UNAVAILABLE = (
    ServiceUnavailable,
    SessionExpired,
    ConnectionPoolError,
    ConnectionAcquisitionTimeoutError,
    DatabaseUnavailable,
    AuthError,
    ConnectionError,
)
_CLIENT_GRACE_S = 5.0
"""How long past a call's own timeout and retries the client still waits for an answer. The
server's transaction timeout fires first; this bound catches a Neo4j that stopped answering
at all, since the driver's sockets carry no read timeout (see the launcher's keep-alive)."""
_POINT_READ_FIRST_BACKOFF_S = 0.05
PING = named("system/ping")
STORE_ID = named("system/store_id")
_TIMEOUT_CODES = ("Neo.ClientError.Transaction.TransactionTimedOut",)
_ENTITY_NOT_FOUND = "Neo.ClientError.Statement.EntityNotFound"
_VANISHED_ATTEMPTS = 3


async def _retry_vanished(work: Callable[[], Awaitable[T]]) -> T:
    """``work``, again if it saw a node that then vanished: one a concurrent transaction
    created and rolled back (an ingest that failed its edge checks). Neo4j reports that as
    a client error that asks for a retry, which the driver does not do itself."""
    for attempt in range(1, _VANISHED_ATTEMPTS + 1):
        try:
            return await work()
        except ClientError as exc:
            if exc.code != _ENTITY_NOT_FOUND or attempt == _VANISHED_ATTEMPTS:
                raise
    raise AssertionError("unreachable")


class GraphUnavailable(RuntimeError):
    """Neo4j cannot be reached; retry later."""


class GraphTimeout(RuntimeError):
    """The transaction ran past its timeout; Neo4j terminated it."""

    def __init__(self, timeout_s: float) -> None:
        super().__init__(f"the query ran past its {timeout_s:g} s timeout and was stopped")
        self.timeout_s = timeout_s


class GraphBusy(RuntimeError):
    """A transient error persisted through the bounded retries."""


def is_timeout(exc: BaseException) -> bool:
    code = getattr(exc, "code", None) or ""
    return isinstance(exc, ClientError | TransientError) and code.startswith(_TIMEOUT_CODES)


class GraphClient:
    def __init__(self, settings: Settings, queries: QueryLibrary | None = None) -> None:
        self.settings = settings
        self.queries = queries or get_queries()
        self.driver: AsyncDriver = AsyncGraphDatabase.driver(
            settings.neo4j_uri,
            # Read the password when connecting, and again after Neo4j refused it: the local
            # launcher may generate it after this client was made.
            auth=AsyncAuthManagers.basic(self._auth),
            # Short timeouts: a request should fail fast with 503 rather than hang.
            connection_timeout=3.0,
            connection_acquisition_timeout=5.0,
            # Transient errors (deadlocks, a full memory pool) are retried by the driver's
            # managed transactions with exponential back-off, for at most this long.
            max_transaction_retry_time=settings.neo4j_retry_time_s,
            max_connection_pool_size=50,
            # id() is deprecated in 5.x but the fastest endpoint handle within one ingest
            # transaction (an integer, not elementId's string); its notice on every ingest
            # statement would flood the log, and the server need not compute it.
            notifications_disabled_classifications=[neo4j.NotificationDisabledClassification.DEPRECATION],
        )
        self._schema_ready = False
        self._schema_checked_at = 0.0
        self._store_id: str | None = None
        self._schema_lock = asyncio.Lock()
        self._heavy_slots: asyncio.Semaphore | None = None

    async def _auth(self) -> neo4j.Auth:
        return neo4j.basic_auth(*self.settings.neo4j_auth())

    async def close(self) -> None:
        await self.driver.close()

    async def _guard(self, work: Callable[[], Awaitable[T]], timeout_s: float) -> T:
        """``work`` with Neo4j's errors translated, within the client deadline: past it the
        call is a :class:`GraphTimeout`, however the driver reacted to being cancelled
        (re-raised, turned into a connection error, or returned what it had)."""
        deadline = timeout_s + self.settings.neo4j_retry_time_s + _CLIENT_GRACE_S
        try:
            async with asyncio.timeout(deadline) as bound:
                result = await self._translated(work, timeout_s)
        except (TimeoutError, GraphUnavailable):
            if not bound.expired():
                raise
        if bound.expired():
            log.warning("Neo4j gave no answer within %.1f s", deadline)
            raise GraphTimeout(timeout_s)
        return result

    async def _translated(self, work: Callable[[], Awaitable[T]], timeout_s: float) -> T:
        try:
            return await _retry_vanished(work)
        except _UNAVAILABLE as exc:
            # After an outage the store may be a different one: check the schema again.
            self._schema_ready = False
            log.warning("Neo4j unavailable: %s", type(exc).__name__)
            raise GraphUnavailable(f"Neo4j at {self.settings.neo4j_uri} is unavailable") from exc
        except (ClientError, TransientError) as exc:
            if is_timeout(exc):
                raise GraphTimeout(timeout_s) from exc
            if isinstance(exc, TransientError):
                log.warning("transient Neo4j error after retries: %s", exc.code)
                raise GraphBusy(f"Neo4j is busy ({exc.code}); retry later") from exc
            raise

    # ------------------------------------------------------------------ schema

    async def ensure_schema(self) -> None:
        """Apply constraints and indexes (idempotent DDL) once per store.

        Re-applied after an outage, and when the store was replaced underneath us (its id
        changed), which is checked at most every ``IKG_SCHEMA_CHECK_INTERVAL_S``."""
        if self._schema_ready and time.monotonic() - self._schema_checked_at < self.settings.schema_check_interval_s:
            return
        async with self._schema_lock:
            if (
                self._schema_ready
                and time.monotonic() - self._schema_checked_at < self.settings.schema_check_interval_s
            ):
                return
            timeout = self.settings.neo4j_write_timeout_s

            async def apply() -> None:
                async with self.driver.session(database=self.settings.neo4j_database) as session:
                    result = await session.run(neo4j.Query(self.queries.get(STORE_ID), timeout=timeout))
                    record = await result.single(strict=True)
                    store_id = str(record["id"])
                    if self._schema_ready and store_id == self._store_id:
                        return
                    for statement, params in schema_statements(self.queries):
                        await (await session.run(neo4j.Query(statement, timeout=timeout), params)).consume()
                    if self._store_id is not None and store_id != self._store_id:
                        log.info("Neo4j store changed (%s -> %s); schema re-applied", self._store_id, store_id)
                    self._store_id = store_id

            await self._guard(apply, timeout)
            self._schema_ready = True
            self._schema_checked_at = time.monotonic()
            log.info("IKG schema (constraints and indexes) is in place")

    # ------------------------------------------------------------------ reads

    async def read_named(self, name: str, /, **params: Any) -> list[dict[str, Any]]:
        """Run the named statement ``cypher/<name>.cypher`` (no placeholders) and return its rows."""
        return await self._read(self.queries.get(name), params)

    async def read_point(self, name: str, /, **params: Any) -> list[dict[str, Any]]:
        """Run the named look-up by key (a few rows at most, such as one node by id) as one
        auto-commit statement: RUN and PULL go out together and come back in one round trip,
        with no BEGIN or COMMIT, about half the driver's CPU per read of a managed
        transaction (``bench/bench_read_throughput.py``). Errors the driver marks retryable
        are retried with exponential back-off for at most ``IKG_NEO4J_RETRY_TIME_S``, as a
        managed transaction would. Not for open-ended reads: those stay in
        :meth:`read_named`'s managed transaction."""
        statement = self.queries.get(name)
        timeout = self.settings.neo4j_read_timeout_s

        async def once() -> list[dict[str, Any]]:
            async with self.driver.session(
                database=self.settings.neo4j_database, default_access_mode=neo4j.READ_ACCESS
            ) as session:
                result = await session.run(neo4j.Query(statement, timeout=timeout), params)
                return [record.data() async for record in result]

        async def run() -> list[dict[str, Any]]:
            await self.ensure_schema()
            give_up = time.monotonic() + self.settings.neo4j_retry_time_s
            backoff = _POINT_READ_FIRST_BACKOFF_S
            while True:
                try:
                    return await once()
                except (neo4j.exceptions.Neo4jError, neo4j.exceptions.DriverError) as exc:
                    if is_timeout(exc) or not exc.is_retryable() or time.monotonic() + backoff > give_up:
                        raise
                await asyncio.sleep(backoff)
                backoff *= 2

        return await self._guard(run, timeout)

    async def read_cypher(self, statement: str, /, **params: Any) -> list[dict[str, Any]]:
        """Run a statement assembled from allow-listed parts (``QueryLibrary.render`` or the
        rule compiler) and return its rows. Values still go in as ``params``."""
        return await self._read(statement, params)

    async def read_heavy(self, statement: str, /, **params: Any) -> list[dict[str, Any]]:
        """Like :meth:`read_cypher`, for open-ended reads (rule queries): at most
        ``IKG_RULE_QUERY_CONCURRENCY`` run at once, so a burst of them cannot take every
        connection and core from node look-ups. Waiting for a slot counts against the
        read timeout; past it the request gets :class:`GraphTimeout` like a slow query."""
        timeout = self.settings.neo4j_read_timeout_s
        if self._heavy_slots is None:
            self._heavy_slots = asyncio.Semaphore(self.settings.rule_query_concurrency)
        slots = self._heavy_slots
        started = time.monotonic()
        try:
            await asyncio.wait_for(slots.acquire(), timeout)
        except TimeoutError:
            raise GraphTimeout(timeout) from None
        try:
            remaining = max(timeout - (time.monotonic() - started), 0.05)
            return await self._read(statement, params, timeout=remaining)
        finally:
            slots.release()

    async def read(self, work: Callable[[AsyncManagedTransaction], Awaitable[T]]) -> T:
        """Run ``work`` (several statements, each depending on the rows of the one before) in
        one read transaction, within the read timeout; transient errors retry all of it."""
        timeout = self.settings.neo4j_read_timeout_s
        bounded = neo4j.unit_of_work(timeout=timeout)(work)

        async def run() -> T:
            await self.ensure_schema()
            async with self.driver.session(
                database=self.settings.neo4j_database, default_access_mode=neo4j.READ_ACCESS
            ) as session:
                return await session.execute_read(bounded)

        return await self._guard(run, timeout)

    async def _read(self, statement: str, params: dict[str, Any], timeout: float | None = None) -> list[dict[str, Any]]:
        timeout = timeout or self.settings.neo4j_read_timeout_s

        async def rows(result: neo4j.AsyncResult) -> list[dict[str, Any]]:
            return [record.data() async for record in result]

        async def run() -> list[dict[str, Any]]:
            await self.ensure_schema()
            # The same managed read transaction (and transient-error retries) as a session's
            # execute_read, but execute_query pipelines BEGIN with RUN+PULL: one round trip
            # fewer per read. No bookmark manager: like a fresh session, no causal chaining.
            return await self.driver.execute_query(
                neo4j.Query(statement, timeout=timeout),
                params,
                database_=self.settings.neo4j_database,
                routing_=neo4j.RoutingControl.READ,
                bookmark_manager_=None,
                result_transformer_=rows,
            )

        return await self._guard(run, timeout)

    # ------------------------------------------------------------------ writes

    async def write(self, work: Callable[[AsyncManagedTransaction], Awaitable[T]]) -> T:
        """Run ``work`` in one write transaction: all or nothing, within the write timeout."""
        timeout = self.settings.neo4j_write_timeout_s
        bounded = neo4j.unit_of_work(timeout=timeout)(work)

        async def run() -> T:
            await self.ensure_schema()
            async with self.driver.session(database=self.settings.neo4j_database) as session:
                return await session.execute_write(bounded)

        return await self._guard(run, timeout)

    async def run_auto_commit(self, name: str, **params: Any) -> None:
        """Maintenance statements that manage their own transactions (``CALL {} IN TRANSACTIONS``).
        Not reachable from a request; each inner transaction is bounded by the server's
        ``db.transaction.timeout``."""

        async def run() -> None:
            await self.ensure_schema()
            async with self.driver.session(database=self.settings.neo4j_database) as session:
                await (await session.run(self.queries.get(name), params)).consume()

        await self._guard(run, self.settings.neo4j_write_timeout_s)

    async def ping(self) -> bool:
        """``RETURN 1`` on a fresh session: no schema work (``/readyz`` runs no DDL)."""
        timeout = self.settings.neo4j_read_timeout_s

        async def run() -> list[dict[str, Any]]:
            async with self.driver.session(database=self.settings.neo4j_database) as session:
                result = await session.run(neo4j.Query(self.queries.get(PING), timeout=timeout))
                return [record.data() async for record in result]

        rows = await self._guard(run, timeout)
        return bool(rows and rows[0].get("ok") == 1)
