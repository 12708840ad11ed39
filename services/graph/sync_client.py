"""A blocking Neo4j handle for worker processes (Celery tasks are synchronous).

Runs the same named statements from ``cypher/`` as the async :class:`GraphClient`, under
the same verbs (``read_named``, ``write_named``) and the same settings: every statement
carries the read or write transaction timeout, and transient errors are retried for at
most ``IKG_NEO4J_RETRY_TIME_S``. One driver per process, created after the fork (a
driver's sockets must not be shared across ``fork``), which :func:`process_graph`
guarantees by keying on the pid.
"""

from __future__ import annotations

import os
import threading
from typing import Any

import neo4j

from services.core.settings import Settings
from services.graph.queries import QueryLibrary, get_queries


class SyncGraph:
    def __init__(self, settings: Settings, queries: QueryLibrary | None = None) -> None:
        self.settings = settings
        self.queries = queries or get_queries()
        self.driver = neo4j.GraphDatabase.driver(
            settings.neo4j_uri,
            auth=settings.neo4j_auth(),
            connection_timeout=5.0,
            max_transaction_retry_time=settings.neo4j_retry_time_s,
            # Job properties appear over a job's life; "property does not exist" notices are noise.
            notifications_min_severity="OFF",
        )

    def close(self) -> None:
        self.driver.close()

    def write_named(self, name: str, /, **params: Any) -> list[dict[str, Any]]:
        """Run ``cypher/<name>.cypher`` in one managed write transaction; return its rows."""
        statement = neo4j.Query(self.queries.get(name), timeout=self.settings.neo4j_write_timeout_s)
        records, _, _ = self.driver.execute_query(statement, params, database_=self.settings.neo4j_database)
        return [record.data() for record in records]

    def read_named(self, name: str, /, **params: Any) -> list[dict[str, Any]]:
        """Run ``cypher/<name>.cypher`` in one managed read transaction; return its rows."""
        records, _, _ = self.driver.execute_query(
            neo4j.Query(self.queries.get(name), timeout=self.settings.neo4j_read_timeout_s),
            params,
            database_=self.settings.neo4j_database,
            routing_=neo4j.RoutingControl.READ,
        )
        return [record.data() for record in records]


_lock = threading.Lock()
_graphs: dict[tuple[int, str], SyncGraph] = {}


def process_graph(settings: Settings) -> SyncGraph:
    """The one SyncGraph of this process for these settings."""
    key = (os.getpid(), settings.neo4j_uri)
    with _lock:
        graph = _graphs.get(key)
        if graph is None:
            graph = _graphs[key] = SyncGraph(settings)
        return graph
