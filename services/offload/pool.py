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
- **A time bound per call.** With ``budget_s`` the call as a whole, once it has a worker,
  ends within it, however its stages add up: what bounds a request is the wait (at most
  ``queue_wait_s``) plus its budget, not the sum of its stages' bounds. A stage with its
  own bound (a cache a worker builds once) runs outside the budget.
- **Fresh workers.** A worker is replaced after ``max_tasks`` calls, so no cache (spaCy's
  string store, matcher caches) grows without bound.

``bench/bench_worst_case_latency.py`` compares this with the ``default`` Celery queue on
the same work.
"""

from __future__ import annotations

import asyncio
import logging
import math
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
WORKER_START_TIMEOUT_S = 900.0
"""How long a new worker may take to say it is ready (the fork server's first start imports
spaCy and torch, which took minutes on a machine loaded 7 times over)."""


class PoolBusy(RuntimeError):
    """Every worker is busy and the waiting room is full (or the wait ran out)."""

    def __init__(self, retry_after_s: int) -> None:
        super().__init__("the service is busy with other heavy requests; retry later")
        self.retry_after_s = retry_after_s


class WorkTimeout(RuntimeError):
    """A stage of a call, or the call as a whole, ran past its time bound; its worker was stopped."""

    def __init__(self, stage: str, timeout_s: float, *, whole: bool = False) -> None:
        what = f"the request's CPU work (in {stage})" if whole else stage
        super().__init__(f"{what} took longer than {timeout_s:g} s")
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
    """Up to ``workers`` worker processes, started on first use, with admission control and
    per-stage deadlines. Methods other than :meth:`close` run on one event loop."""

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
        self._idle: list[_Worker] = []
        self._waiters: list[asyncio.Future[_Worker]] = []
        self._live = 0
        self._workers: set[_Worker] = set()
        self._lock = threading.Lock()
        self._closed = False

    # -- lifecycle ------------------------------------------------------------------

    def warm_up(self) -> None:
        """Start the fork server now (it imports ``preload`` in its own process, which takes
        a while), so the first heavy request only forks. Blocking for a moment: call it in a
        thread. The main module is preloaded too, so no worker imports it again."""
        self._context.set_forkserver_preload(["__main__", "services.offload.pool", *self.preload])
        from multiprocessing import forkserver

        forkserver.ensure_running()

    def _spawn(self) -> _Worker:
        """A new worker, once it says it is ready (blocking: runs in a thread)."""
        self._context.set_forkserver_preload(["__main__", "services.offload.pool", *self.preload])
        ours, theirs = self._context.Pipe(duplex=True)
        process = self._context.Process(target=_serve, args=(theirs, self.preload), daemon=True, name="ikg-cpu")
        process.start()
        theirs.close()
        worker = _Worker(process, ours)
        if not ours.poll(WORKER_START_TIMEOUT_S) or ours.recv()[0] != "ready":
            worker.stop(kill=True)
            raise RuntimeError(f"a CPU worker did not start within {WORKER_START_TIMEOUT_S:g} s")
        with self._lock:
            if self._closed:
                worker.stop()
                raise RuntimeError("the CPU pool is closed")
            self._workers.add(worker)
        return worker

    def close(self) -> None:
        """Stop every worker (from any thread); a worker still starting stops when ready."""
        with self._lock:
            self._closed = True
            workers, self._workers = list(self._workers), set()
        for worker in workers:
            worker.stop()

    # -- calls --------------------------------------------------------------------

    async def _acquire(self) -> _Worker:
        """An idle worker, a new one while fewer than ``workers`` live, else a wait in line."""
        if self._idle:
            return self._idle.pop()
        if self._live < self.size:
            self._live += 1
            try:
                return await asyncio.get_running_loop().run_in_executor(None, self._spawn)
            except BaseException:
                self._live -= 1
                raise
        if len(self._waiters) >= self.queue:
            raise PoolBusy(self.retry_after_s)
        waiter: asyncio.Future[_Worker] = asyncio.get_running_loop().create_future()
        self._waiters.append(waiter)
        try:
            return await asyncio.wait_for(asyncio.shield(waiter), timeout=self.queue_wait_s)
        except TimeoutError:
            if waiter.done() and not waiter.cancelled():
                self._release(waiter.result())  # handed over just as the wait ran out
            raise PoolBusy(self.retry_after_s) from None
        finally:
            if waiter in self._waiters:
                self._waiters.remove(waiter)

    def _release(self, worker: _Worker) -> None:
        """Back to the first waiter, else to the idle list."""
        while self._waiters:
            waiter = self._waiters.pop(0)
            if not waiter.done():
                waiter.set_result(worker)
                return
        self._idle.append(worker)

    def _retire(self, worker: _Worker, *, kill: bool) -> None:
        """Stop ``worker`` in a thread and start its replacement at once (after a timeout the
        next request should not pay for a fork)."""
        self._live -= 1
        with self._lock:
            self._workers.discard(worker)
        threading.Thread(target=worker.stop, kwargs={"kill": kill}, name="ikg-cpu-stop", daemon=True).start()
        if not self._closed:
            asyncio.ensure_future(self._replacement())

    async def _replacement(self) -> None:
        self._live += 1
        try:
            worker = await asyncio.get_running_loop().run_in_executor(None, self._spawn)
        except Exception:
            self._live -= 1
            log.exception("could not start a CPU worker")
            return
        self._release(worker)

    async def run(
        self,
        fn: Callable[..., T],
        *args: Any,
        timeout_s: float,
        first_stage: str = "work",
        budget_s: float | None = None,
    ) -> T:
        """``fn(*args)`` in a worker; every stage it announces gets ``timeout_s``, and the
        whole call, from the moment it has a worker, ``budget_s``.

        ``fn`` and its arguments cross a process boundary: a module-level function and
        picklable values."""
        worker = await self._acquire()
        budget = _Budget(budget_s)
        call = asyncio.ensure_future(asyncio.to_thread(self._call, worker, fn, args, timeout_s, first_stage, budget))
        try:
            result = await asyncio.shield(call)
        except asyncio.CancelledError:
            # The request went away mid-call: stop the work rather than wait for it.
            call.add_done_callback(_consume)
            self._retire(worker, kill=True)
            raise
        except (WorkTimeout, WorkFailed, EOFError, OSError):
            self._retire(worker, kill=True)
            raise
        worker.calls += 1
        if worker.calls < self.max_tasks and worker.process.is_alive() and not self._closed:
            self._release(worker)
        else:
            self._retire(worker, kill=False)
        return result

    @staticmethod
    def _call(
        worker: _Worker, fn: Callable[..., T], args: tuple[Any, ...], timeout_s: float, first: str, budget: _Budget
    ) -> T:
        """Blocking: send the call, then read stage notices and the answer, each within its
        stage's bound and the call's budget."""
        worker.channel.send((fn, args))
        current, bound = first, timeout_s
        deadline = time.monotonic() + bound
        while True:
            wait = min(deadline, budget.deadline()) - time.monotonic()
            if not worker.channel.poll(max(0.0, wait)):
                whole = budget.deadline() < deadline
                shown = budget.total_s if whole and budget.total_s is not None else bound
                log.warning("%s exceeded its %.1f s bound in %s; stopping the worker", current, shown, fn.__name__)
                raise WorkTimeout(current, shown, whole=whole)
            kind, value = worker.channel.recv()
            if kind == "stage":
                current, own = value
                bound = own if own is not None else timeout_s
                deadline = time.monotonic() + bound
                budget.pause(own is not None)
            elif kind == "ok":
                return value  # type: ignore[no-any-return]
            else:
                log.error("%s failed in a worker: %s", fn.__name__, value)
                raise WorkFailed(value)


class _Budget:
    """The time left to one call; paused while a stage with its own bound runs."""

    def __init__(self, total_s: float | None) -> None:
        self.total_s = total_s
        self._ends = math.inf if total_s is None else time.monotonic() + total_s
        self._paused_with: float | None = None

    def deadline(self) -> float:
        return math.inf if self._paused_with is not None else self._ends

    def pause(self, paused: bool) -> None:
        """Pause (``paused``) or resume the clock at a stage boundary."""
        if paused and self._paused_with is None:
            self._paused_with = self._ends - time.monotonic()
        elif not paused and self._paused_with is not None:
            self._ends, self._paused_with = time.monotonic() + self._paused_with, None


# ----------------------------------------------------------------- the process's pool

_installed: ProcessPool | None = None


def install(pool: ProcessPool | None) -> None:
    """Make ``pool`` the one :func:`run_cpu` uses in this process (the API does at start)."""
    global _installed
    _installed = pool


def installed() -> ProcessPool | None:
    return _installed


async def run_cpu(
    fn: Callable[..., T], *args: Any, timeout_s: float, first_stage: str = "work", budget_s: float | None = None
) -> T:
    """``fn(*args)`` in this process's pool (the API), else in a thread (the CLI and the
    Celery workers, whose own processes are already off any event loop that serves requests)."""
    pool = _installed
    if pool is None:
        return await asyncio.to_thread(fn, *args)
    return await pool.run(fn, *args, timeout_s=timeout_s, first_stage=first_stage, budget_s=budget_s)
