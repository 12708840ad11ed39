"""The CPU pool with real worker processes: answers, per-stage time bounds that stop the
work, admission (busy), failures, and a fresh worker after a kill."""

from __future__ import annotations

import asyncio
import os
import time

import pytest

from services.offload.pool import PoolBusy, ProcessPool, WorkFailed, WorkTimeout, stage


def pid_and_nice() -> tuple[int, int]:
    return os.getpid(), os.nice(0)


def stages(n: int, seconds: float) -> int:
    """``n`` stages of ``seconds`` each: every one fits its own bound, the sum does not."""
    for i in range(n):
        stage(f"part[{i}]")
        time.sleep(seconds)
    return n


def cached_then_stages(own_s: float, n: int, seconds: float) -> int:
    """A stage with its own bound (a worker's cache), then ``n`` budgeted stages."""
    stage("cache", 10.0)
    time.sleep(own_s)
    return stages(n, seconds)


def spin(seconds: float) -> None:
    stage("spin")
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def fail() -> None:
    raise ValueError("broken")


def pool(**overrides: float) -> ProcessPool:
    options = {"workers": 1, "queue": 1, "queue_wait_s": 30.0, "max_tasks": 100, "retry_after_s": 3, **overrides}
    return ProcessPool(**options)  # type: ignore[arg-type]


def test_calls_run_in_a_lower_priority_process_and_each_stage_has_its_own_bound() -> None:
    async def main() -> None:
        p = pool()
        try:
            pid, nice = await p.run(pid_and_nice, timeout_s=60)
            assert pid != os.getpid() and nice > os.nice(0)
            # Four stages of 0.3 s with a 1 s bound each: 1.2 s in all, no timeout.
            assert await p.run(stages, 4, 0.3, timeout_s=1.0) == 4
        finally:
            p.close()

    asyncio.run(main())


def test_a_stage_past_its_bound_stops_the_worker_and_a_fresh_one_answers_next() -> None:
    async def main() -> None:
        p = pool()
        try:
            first, _ = await p.run(pid_and_nice, timeout_s=60)
            started = time.monotonic()
            with pytest.raises(WorkTimeout) as info:
                await p.run(spin, 30.0, timeout_s=0.5)
            assert time.monotonic() - started < 10 and info.value.stage == "spin"
            second, _ = await p.run(pid_and_nice, timeout_s=60)
            assert second != first
            await asyncio.sleep(0.5)
            assert not _alive(first)  # killed, not left spinning
        finally:
            p.close()

    asyncio.run(main())


def test_the_call_s_budget_bounds_the_sum_of_its_stages_but_not_a_stage_with_its_own_bound() -> None:
    async def main() -> None:
        p = pool()
        try:
            await p.run(pid_and_nice, timeout_s=60)  # the worker exists
            started = time.monotonic()
            with pytest.raises(WorkTimeout) as info:
                # Each 0.3 s stage fits its 1 s bound; four of them do not fit a 0.8 s budget.
                await p.run(stages, 4, 0.3, timeout_s=1.0, budget_s=0.8)
            assert time.monotonic() - started < 2.0
            assert info.value.timeout_s == 0.8 and "the request's CPU work" in str(info.value)
            await p.run(pid_and_nice, timeout_s=60)  # the replacement is up
            # 1 s in a stage with its own bound, then 0.3 s budgeted: within a 0.8 s budget.
            assert await p.run(cached_then_stages, 1.0, 1, 0.3, timeout_s=1.0, budget_s=0.8) == 1
        finally:
            p.close()

    asyncio.run(main())


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except FileNotFoundError:
        return False


def test_a_full_waiting_room_is_busy_at_once_and_a_long_wait_is_busy_too() -> None:
    async def main() -> None:
        p = pool(queue=1, queue_wait_s=0.5)
        try:
            await p.run(pid_and_nice, timeout_s=60)  # the worker exists
            running = asyncio.ensure_future(p.run(stages, 1, 3.0, timeout_s=10))
            await asyncio.sleep(0.3)
            waiting = asyncio.ensure_future(p.run(pid_and_nice, timeout_s=10))
            await asyncio.sleep(0.05)
            started = time.monotonic()
            with pytest.raises(PoolBusy):
                await p.run(pid_and_nice, timeout_s=10)
            assert time.monotonic() - started < 0.2
            with pytest.raises(PoolBusy) as info:
                await waiting  # waited 0.5 s for the busy worker
            assert info.value.retry_after_s == 3
            assert await running == 1
        finally:
            p.close()

    asyncio.run(main())


def test_an_exception_in_the_work_is_a_failure_and_the_pool_goes_on() -> None:
    async def main() -> None:
        p = pool()
        try:
            with pytest.raises(WorkFailed, match="ValueError: broken"):
                await p.run(fail, timeout_s=60)
            assert (await p.run(pid_and_nice, timeout_s=60))[0] != os.getpid()
        finally:
            p.close()

    asyncio.run(main())


def test_workers_are_replaced_after_max_tasks() -> None:
    async def main() -> None:
        p = pool(max_tasks=2)
        try:
            pids = [(await p.run(pid_and_nice, timeout_s=60))[0] for _ in range(4)]
            assert pids[0] == pids[1] and pids[2] == pids[3] and pids[1] != pids[2]
        finally:
            p.close()

    asyncio.run(main())
