"""Node look-ups. Keyword-only verbs: ``get``, ``search``, ``neighbors``."""

from __future__ import annotations

import base64
import binascii
import json
import re
from typing import Any, Literal

from neo4j import AsyncManagedTransaction

from services.graph.client import GraphClient
from services.graph.queries import MAX_DEPTH, named
from services.nodes.models import EdgeOut, Neighbor, Neighborhood, NodeHit, NodeOut, NodePage

Direction = Literal["out", "in", "both"]
_TERM = re.compile(r"\w+", re.UNICODE)
GET_NODE = named("nodes/get_node")
SEARCH_NODES = named("nodes/search_nodes")
LIST_NODES = named("nodes/list_nodes")
NEIGHBOR_LEVEL = named("nodes/neighbor_level")
NEIGHBOR_EDGES = named("nodes/neighbor_edges")
MAX_SKIP = 10_000
"""Deepest relevance page a cursor may ask for (full-text hits are ranked, not keyed)."""


class NodeNotFound(LookupError):
    def __init__(self, node_id: str) -> None:
        super().__init__(f"no node with id {node_id!r}")
        self.node_id = node_id


class BadCursor(ValueError):
    """A cursor this service did not issue, or one issued for another query."""


async def get(client: GraphClient, *, node_id: str) -> NodeOut:
    rows = await client.read_point(GET_NODE, id=node_id)
    if not rows:
        raise NodeNotFound(node_id)
    return NodeOut(**rows[0])


def lucene_query(q: str) -> str | None:
    """A fuzzy Lucene query from free text. Only word characters survive, so no
    Lucene syntax (``: * ~ ( )`` or ``AND``) from the user reaches the parser."""
    terms = [t.lower() for t in _TERM.findall(q)][:16]
    if not terms:
        return None
    return " ".join(f"({t}~1 OR {t}*)" if len(t) > 2 else t for t in terms)


def encode_cursor(payload: dict[str, str | int]) -> str:
    return base64.urlsafe_b64encode(json.dumps(payload, sort_keys=True).encode()).decode()


_CURSOR_FIELDS: dict[str, type] = {"after": str, "skip": int, "q": str}


def decode_cursor(cursor: str) -> dict[str, str | int]:
    """The payload of a cursor from :func:`encode_cursor`; :class:`BadCursor` for anything
    else, including a well-formed payload with the wrong types or a negative offset."""
    try:
        payload = json.loads(base64.urlsafe_b64decode(cursor.encode()))
    except (binascii.Error, ValueError, UnicodeDecodeError) as exc:
        raise BadCursor("cursor is not one this service issued") from exc
    if not isinstance(payload, dict) or not payload.keys() <= _CURSOR_FIELDS.keys():
        raise BadCursor("cursor is not one this service issued")
    for key, value in payload.items():
        if type(value) is not _CURSOR_FIELDS[key]:
            raise BadCursor("cursor is not one this service issued")
    skip = payload.get("skip", 0)
    if not 0 <= skip <= MAX_SKIP:
        raise BadCursor(f"cursor offset outside 0..{MAX_SKIP}")
    return payload


async def search(client: GraphClient, *, label: str | None, q: str | None, limit: int, cursor: str | None) -> NodePage:
    """Fuzzy search by name/description through the full-text index, or list by id.

    Cursors are opaque: keyset (``after`` the last id) when listing, an offset when
    ranking by relevance (scores have no stable key). A cursor is tied to its query."""
    state = decode_cursor(cursor) if cursor else {}
    lucene = lucene_query(q) if q else None
    if q and lucene is None:
        return NodePage(items=[], next_cursor=None)
    if lucene is not None:
        if state and state.get("q") != lucene:
            raise BadCursor("cursor belongs to another query")
        skip = int(state.get("skip", 0))
        rows = await client.read_named(SEARCH_NODES, lucene=lucene, label=label, skip=skip, limit=limit + 1)
        more = len(rows) > limit
        next_cursor = encode_cursor({"q": lucene, "skip": skip + limit}) if more else None
    else:
        if "skip" in state:
            raise BadCursor("cursor belongs to another query")
        rows = await client.read_named(LIST_NODES, label=label, after=state.get("after"), limit=limit + 1)
        more = len(rows) > limit
        next_cursor = encode_cursor({"after": rows[limit - 1]["id"]}) if more else None
    return NodePage(items=[NodeHit(**row) for row in rows[:limit]], next_cursor=next_cursor)


async def neighbors(
    client: GraphClient,
    *,
    node_id: str,
    types: list[str],
    direction: Direction,
    depth: int,
    limit: int,
    edge_limit: int,
) -> Neighborhood:
    """The ``limit`` nearest nodes within ``depth`` hops (breadth-first, ties by id) and the
    edges among them, all read in one transaction. Each level is one statement over the
    frontier the level before found, so the work is linear in the relationships the levels
    touch, and no level starts once ``limit`` nodes are known (one row more tells whether
    the limit cut the answer)."""
    if not 1 <= depth <= MAX_DEPTH:
        raise ValueError(f"depth must be an integer in 1..{MAX_DEPTH}")
    queries = client.queries
    node_statement = queries.get(GET_NODE)
    level_statement = queries.render(NEIGHBOR_LEVEL, rel_types=types, direction=direction)
    edge_statement = queries.get(NEIGHBOR_EDGES)
    edge_types = types or sorted(queries.ontology.relationships)

    async def work(tx: AsyncManagedTransaction) -> Neighborhood | None:
        nodes = await _rows(tx, node_statement, id=node_id)
        if not nodes:
            return None
        found, truncated = await breadth_first(tx, level_statement, start=node_id, depth=depth, limit=limit)
        ids = [node_id] + [n.id for n in found]
        edge_rows = await _rows(tx, edge_statement, ids=ids, types=edge_types, limit=edge_limit + 1)
        return Neighborhood(
            node=NodeOut(**nodes[0]),
            neighbors=found,
            neighbors_truncated=truncated,
            edges=[EdgeOut(**row) for row in edge_rows[:edge_limit]],
            edges_truncated=len(edge_rows) > edge_limit,
        )

    hood = await client.read(work)
    if hood is None:
        raise NodeNotFound(node_id)
    return hood


async def breadth_first(
    tx: AsyncManagedTransaction, level_statement: str, *, start: str, depth: int, limit: int
) -> tuple[list[Neighbor], bool]:
    """The nearest ``limit`` nodes, level by level, and whether more lie within ``depth``.
    A node a level returns was not reached by any level before, so its distance is exact."""
    found: list[Neighbor] = []
    visited, frontier = [start], [start]
    for distance in range(1, depth + 1):
        budget = limit - len(found)
        rows = await _rows(tx, level_statement, frontier=frontier, visited=visited, limit=budget + 1)
        found += [Neighbor(**row, distance=distance) for row in rows[:budget]]
        if len(rows) > budget:
            return found, True
        if not rows:
            break
        frontier = [row["id"] for row in rows]
        visited += frontier
    return found, False


async def _rows(tx: AsyncManagedTransaction, statement: str, **params: Any) -> list[dict[str, Any]]:
    result = await tx.run(statement, params)
    return [record.data() async for record in result]
