"""CPU-heavy request work in separate processes, each call under a time bound.

The API's event loop only waits. Extraction, spec sheets, quality checks and embedding
inference run here: a fixed set of worker processes (forked from a warmed-up fork
server, so a replacement is ready in milliseconds), each doing one call at a time at a
lower CPU priority than the API, so ``/healthz`` and the light reads keep their cores.

- **Admission before work.** A call waits for a free worker for at most
  ``queue_wait_s``, and at most ``queue`` calls wait at once; past either it is
  :class:`PoolBusy` (429 with Retry-After).
- **A time bound per stage.** A call may announce stages with :func:`stage` (one per
  document); each stage gets ``timeout_s`` of its own. A stage past its bound is
  :class:`WorkTimeout` (504): the worker is killed and replaced, so the work stops,
  whatever it was doing (a regular expression in C does not check for signals).
- **Fresh workers.** A worker is replaced after ``max_tasks`` calls, so no cache (spaCy's
  string store, matcher caches) grows without bound.

``bench/bench_worst_case_latency.py`` compares this with the ``default`` Celery queue on
the same work; the process pool answered with less overhead (docs/performance.md).
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection
from multiprocessing.context import ForkServerContext
from multiprocessing.process import BaseProcess
from typing import Any, TypeVar

log = logging.getLogger(__name__)
T = TypeVar("T")

WORKER_NICE = 10
"""How much lower the workers' CPU priority is than the API's (``os.nice`` increment)."""
WORKER_START_TIMEOUT_S = 300.0
"""How long a new worker may take to say it is ready (the fork server's first start imports
spaCy and torch, which takes a minute on a busy machine)."""


class PoolBusy(RuntimeError):
    """Every worker is busy and the waiting room is full (or the wait ran out)."""

    def __init__(self, retry_after_s: int) -> None:
        super().__init__("the service is busy with other heavy requests; retry later")
        self.retry_after_s = retry_after_s


class WorkTimeout(RuntimeError):
    """A stage of a call ran past its time bound; its worker was stopped."""

    def __init__(self, stage: str, timeout_s: float) -> None:
        super().__init__(f"{stage} took longer than {timeout_s:g} s")
        self.stage = stage
        self.timeout_s = timeout_s


class WorkFailed(RuntimeError):
    """The call raised in the worker (a bug): the message names the exception, nothing more."""


# ----------------------------------------------------------------- the worker side

_channel: Connection | None = None


def stage(name: str, timeout_s: float | None = None) -> None:
    """Start stage ``name`` of the current call: its time bound (``timeout_s``, else the
    call's) starts now. Outside a pool worker (the CLI, the tests) it does nothing."""
    if _channel is not None:
        _channel.send(("stage", (name, timeout_s)))


def _serve(channel: Connection, preload: Sequence[str]) -> None:
    """A worker's main loop: one ``(function, args)`` at a time, answered on ``channel``."""
    global _channel
    os.nice(WORKER_NICE)
    for module in preload:
        __import__(module)
    _channel = channel
    channel.send(("ready", os.getpid()))
    while True:
        try:
            message = channel.recv()
        except EOFError:
            return
        if message is None:
            return
        fn, args = message
        try:
            result = ("ok", fn(*args))
        except Exception as exc:  # a bug in the work: reported, the worker lives on
            result = ("error", f"{type(exc).__name__}: {exc}")
        channel.send(result)


# ----------------------------------------------------------------- the API side


def _consume(future: asyncio.Future[Any]) -> None:
    if not future.cancelled():
        future.exception()


@dataclass(eq=False)
class _Worker:
    process: BaseProcess
    channel: Connection
    calls: int = 0

    def stop(self, *, kill: bool = False) -> None:
        try:
            if kill:
                self.process.kill()
            else:
                self.channel.send(None)
        except (OSError, ValueError):
            pass
        self.process.join(timeout=5)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(timeout=5)
        self.channel.close()


class ProcessPool:
    """A fixed number of worker processes with admission control and per-stage deadlines."""

    def __init__(
        self,
        *,
        workers: int,
        queue: int,
        queue_wait_s: float,
        max_tasks: int,
        retry_after_s: int,
        preload: Sequence[str] = (),
    ) -> None:
        self.size = workers
        self.queue = queue
        self.queue_wait_s = queue_wait_s
        self.max_tasks = max_tasks
        self.retry_after_s = retry_after_s
        self.preload = tuple(preload)
        self._context: ForkServerContext = multiprocessing.get_context("forkserver")  # type: ignore[assignment]
        self._idle: asyncio.Queue[_Worker] | None = None
        self._starting: asyncio.Future[None] | None = None
        self._waiting = 0
        self._workers: set[_Worker] = set()
        self._lock = threading.Lock()
        self._closed = False

    # -- lifecycle ------------------------------------------------------------------

    def _spawn(self) -> _Worker:
        ours, theirs = self._context.Pipe(duplex=True)
        process = self._context.Process(target=_serve, args=(theirs, self.preload), daemon=True, name="ikg-cpu")
        process.start()
        theirs.close()
        # A new worker says when it is ready, so no call pays for its start.
        if not ours.poll(WORKER_START_TIMEOUT_S) or ours.recv()[0] != "ready":
            process.kill()
            raise RuntimeError(f"a CPU worker did not start within {WORKER_START_TIMEOUT_S:g} s")
        worker = _Worker(process, ours)
        with self._lock:
            self._workers.add(worker)
        return worker

    async def start(self) -> None:
        """Start the fork server (it imports ``preload`` once) and the workers, off the loop.
        Safe to call more than once; later callers wait for the first."""
        if self._starting is None:
            self._starting = asyncio.ensure_future(self._start())
        await asyncio.shield(self._starting)

    async def _start(self) -> None:
        idle: asyncio.Queue[_Worker] = asyncio.Queue()
        # "__main__" too: the fork server imports the main module once, not every worker.
        self._context.set_forkserver_preload(["__main__", "services.offload.pool", *self.preload])
        loop = asyncio.get_running_loop()
        for _ in range(self.size):
            idle.put_nowait(await loop.run_in_executor(None, self._spawn))
        self._idle = idle

    def close(self) -> None:
        self._closed = True
        with self._lock:
            workers, self._workers = list(self._workers), set()
        for worker in workers:
            worker.stop()

    # -- calls --------------------------------------------------------------------

    async def run(self, fn: Callable[..., T], *args: Any, timeout_s: float, first_stage: str = "work") -> T:
        """``fn(*args)`` in a worker; every stage it announces gets ``timeout_s``.

        ``fn`` and its arguments cross a process boundary: a module-level function and
        picklable values."""
        await self.start()
        assert self._idle is not None
        if self._idle.empty() and self._waiting >= self.queue:
            raise PoolBusy(self.retry_after_s)
        self._waiting += 1
        try:
            worker = await asyncio.wait_for(self._idle.get(), timeout=self.queue_wait_s)
        except TimeoutError:
            raise PoolBusy(self.retry_after_s) from None
        finally:
            self._waiting -= 1
        call = asyncio.ensure_future(asyncio.to_thread(self._call, worker, fn, args, timeout_s, first_stage))
        try:
            result = await asyncio.shield(call)
        except asyncio.CancelledError:
            # The request went away mid-call: stop the work rather than wait for it.
            call.add_done_callback(_consume)
            self._replace(worker, kill=True)
            raise
        except (WorkTimeout, WorkFailed, EOFError, OSError):
            self._replace(worker, kill=True)
            raise
        worker.calls += 1
        if worker.calls < self.max_tasks and worker.process.is_alive():
            self._idle.put_nowait(worker)
        else:
            self._replace(worker, kill=False)
        return result

    def _replace(self, worker: _Worker, *, kill: bool) -> None:
        """Retire ``worker`` and put a new one in the idle queue, in a thread (a fork
        from the server takes milliseconds, a join of a killed process a little more)."""
        idle, loop = self._idle, asyncio.get_running_loop()

        def swap() -> None:
            with self._lock:
                self._workers.discard(worker)
            worker.stop(kill=kill)
            if self._closed:
                return
            fresh = self._spawn()
            if idle is not None:
                loop.call_soon_threadsafe(idle.put_nowait, fresh)

        threading.Thread(target=swap, name="ikg-cpu-replace", daemon=True).start()

    @staticmethod
    def _call(worker: _Worker, fn: Callable[..., T], args: tuple[Any, ...], timeout_s: float, first: str) -> T:
        """Blocking: send the call, then read stage notices and the answer, each within its bound."""
        worker.channel.send((fn, args))
        current, bound = first, timeout_s
        deadline = time.monotonic() + bound
        while True:
            if not worker.channel.poll(max(0.0, deadline - time.monotonic())):
                log.warning("%s exceeded its %.1f s bound in %s; stopping the worker", current, bound, fn.__name__)
                raise WorkTimeout(current, bound)
            kind, value = worker.channel.recv()
            if kind == "stage":
                current, own = value
                bound = own if own is not None else timeout_s
                deadline = time.monotonic() + bound
            elif kind == "ok":
                return value  # type: ignore[no-any-return]
            else:
                log.error("%s failed in a worker: %s", fn.__name__, value)
                raise WorkFailed(value)


# ----------------------------------------------------------------- the process's pool

_installed: ProcessPool | None = None


def install(pool: ProcessPool | None) -> None:
    """Make ``pool`` the one :func:`run_cpu` uses in this process (the API does at start)."""
    global _installed
    _installed = pool


def installed() -> ProcessPool | None:
    return _installed


async def run_cpu(fn: Callable[..., T], *args: Any, timeout_s: float, first_stage: str = "work") -> T:
    """``fn(*args)`` in this process's pool (the API), else in a thread (the CLI and the
    Celery workers, whose own processes are already off any event loop that serves requests)."""
    pool = _installed
    if pool is None:
        return await asyncio.to_thread(fn, *args)
    return await pool.run(fn, *args, timeout_s=timeout_s, first_stage=first_stage)
