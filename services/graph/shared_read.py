"""One run of an expensive read for everyone who asks at the same time.

A read that scans the whole graph (the count of stale embeddings walks every node and its
edges) costs the database the same for each caller. While one run is in flight, a second
caller waits for that run's answer instead of starting another scan, so a burst of status
requests costs one scan, not one per request. Nothing is kept once the run ends: the next
caller after it starts a fresh one, so a caller never sees an answer older than the moment
it asked by more than the run it joined.
"""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable, Hashable
from typing import Any, TypeVar

T = TypeVar("T")


class SharedReads:
    """The reads in flight of one process, by key (on the event loop that runs them)."""

    def __init__(self) -> None:
        self._running: dict[tuple[asyncio.AbstractEventLoop, Hashable], asyncio.Future[Any]] = {}

    def in_flight(self) -> int:
        return len(self._running)

    async def run(self, key: Hashable, read: Callable[[], Awaitable[T]]) -> T:
        """``read()``'s answer: a fresh run, or the one already in flight for ``key``."""
        slot = (asyncio.get_running_loop(), key)
        future = self._running.get(slot)
        if future is None:
            future = asyncio.ensure_future(read())
            self._running[slot] = future
            future.add_done_callback(lambda done: self._ended(slot, done))
        # A caller that goes away does not stop the run the others wait for.
        result: T = await asyncio.shield(future)
        return result

    def _ended(self, slot: tuple[asyncio.AbstractEventLoop, Hashable], done: asyncio.Future[Any]) -> None:
        if self._running.get(slot) is done:
            del self._running[slot]
        if not done.cancelled():
            done.exception()  # retrieved: every waiter has it, or nobody is left to


SHARED_READS = SharedReads()
"""The process's shared reads (the API serves one event loop per process)."""
