"""Worst-case requests against a real server, the two ways of taking CPU work off the event
loop, and the hub neighbourhood statement, each measured in one run.

(a) responsiveness: uvicorn with the default settings; four concurrent requests per
    worst case (100k digits, 60k ``(``, ``"UR5. " x 20k`` as text, a spec sheet with a 60k
    ``(`` header and a 100k-digit cell, a quality check of a 100k-node graph): the
    scenario of tests/security/worst_case.py, which test_event_loop.py asserts. Status and
    seconds of every request; ``/healthz`` p50/p99/max from a separate process polling
    every 10 ms, idle and during the bursts; the load average before and after.
(b) process pool vs Celery: the same function (``plan_text``, one document, dry run) in
    the service's :class:`ProcessPool` and as a task on the ``default`` Celery queue
    (Redis broker and result backend, a prefork worker of the same size). Latency p50 of
    sequential calls per document, and the event loop's worst lag (a 5 ms ticker) while
    four calls run at once. Baseline in the same run: the old way, ``asyncio.to_thread``.
(c) hub neighbourhood: 25k-edge hub at depth 3, limit 1000, the ``ANY SHORTEST``
    statement the service used to run vs its level-by-level expansion (one statement per
    level in one read transaction), median seconds and database hits from the hub and
    from a leaf.

Usage:  .venv/bin/python bench/bench_worst_case_latency.py [--calls 5] [--only SECTION ...]
Writes var/bench/worst_case_latency.json; --update-results writes the committed
bench/results/worst_case_latency.json, which docs/performance.md is generated from.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Awaitable, Callable, Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import neo4j

# Only light imports here: the CPU pool's fork server imports this module (as its main) once.
from bench.bench_ingest_throughput import BENCH_VAR, bench_neo4j, install_sigterm, machine_info
from bench.helpers import REPO_ROOT
from bench.worker_stack import redis_server
from services.core.results import add_output_options, output_path
from services.core.settings import Settings
from services.graph.queries import get_queries

NAME = "worst_case_latency"
DOCUMENTS = {
    "typical (a 300-character manual paragraph)": "The UR5 has a payload of 5 kg and a reach of 850 mm. "
    "The gripper picks the battery module from the tray and places it in the fixture; the robot "
    "then tightens four screws with the nutrunner. Keep the temperature below 40 °C.",
    "100k digits": "1" * 100_000,
    "60k (": "(" * 60_000,
    "UR5. x 20k": "UR5. " * 20_000,
}
HUB_GRAPH = "bench/hub"
ANY_SHORTEST = "bench/neighbors_any_shortest"
HUB_LEAVES = 25_000
HUB_LIMIT = 1000


def ms(values: list[float]) -> dict[str, float]:
    from tests.security.worst_case import percentile

    if not values:
        return {"samples": 0}
    return {
        "p50_ms": round(percentile(values, 0.5) * 1e3, 1),
        "p99_ms": round(percentile(values, 0.99) * 1e3, 1),
        "max_ms": round(max(values) * 1e3, 1),
        "samples": len(values),
    }


# ------------------------------------------------------------------ (a) responsiveness


def delete_all(driver: neo4j.Driver) -> None:
    with driver.session() as session:  # batched deletes need an implicit transaction
        session.run(get_queries().get("maintenance/delete_all")).consume()


def responsiveness(settings: Settings, driver: neo4j.Driver) -> dict[str, Any]:
    from tests.api.conftest import serve
    from tests.security import worst_case

    delete_all(driver)
    with serve(settings) as server:
        worst_case.warm(server)
        outcome = worst_case.run(server, driver)
    delete_all(driver)
    return {
        "requests": {
            name: {
                "statuses": sorted(status for status, _ in got),
                "max_s": round(max(s for _, s in got), 3),
                "seconds": sorted(round(s, 3) for _, s in got),
                "healthz_meanwhile": ms(outcome.during(name)),
            }
            for name, got in outcome.requests.items()
        },
        "targets": {"bound_s": worst_case.BOUND_S, "healthz_p99_ms": worst_case.HEALTHZ_P99_S * 1e3},
        "healthz_idle": ms(outcome.idle),
        "healthz_during": ms(outcome.loaded),
        "loadavg": outcome.loadavg,
    }


# ------------------------------------------------------------------ (b) pool vs Celery


async def _loop_lag(work: Callable[[], Awaitable[Any]]) -> float:
    """The event loop's worst lateness (s) of a 5 ms ticker while ``work`` runs."""
    worst = 0.0
    done = asyncio.Event()

    async def tick() -> None:
        nonlocal worst
        while not done.is_set():
            started = time.perf_counter()
            await asyncio.sleep(0.005)
            worst = max(worst, time.perf_counter() - started - 0.005)

    ticker = asyncio.ensure_future(tick())
    try:
        await work()
    finally:
        done.set()
        await ticker
    return worst


@contextlib.contextmanager
def celery_worker(redis_url: str, log: Path, concurrency: int) -> Iterator[Any]:
    env = {**os.environ, "IKG_REDIS_URL": redis_url, "OMP_NUM_THREADS": "1", "PYTHONPATH": str(REPO_ROOT)}
    cmd = [
        sys.executable, "-m", "celery", "-A", "offload_celery", "worker", "-Q", "default",
        f"--concurrency={concurrency}", "--pool=prefork", "--loglevel=INFO", "--hostname=offload@%h",
    ]  # fmt: skip
    with log.open("wb") as fh:
        proc = subprocess.Popen(cmd, cwd=REPO_ROOT / "bench", env=env, stdout=fh, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 600
        while " ready." not in log.read_text(errors="replace"):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"celery worker did not start: {log.read_text(errors='replace')[-2000:]}")
            time.sleep(0.3)
        os.environ["IKG_REDIS_URL"] = redis_url
        from bench import offload_celery

        offload_celery.app.conf.broker_url = redis_url
        offload_celery.app.conf.result_backend = redis_url
        yield offload_celery
    finally:
        proc.terminate()
        proc.wait(timeout=60)


def compare_offload(settings: Settings, calls: int) -> dict[str, Any]:
    from services.api.app import cpu_pool
    from services.extraction.models import TextDocument
    from services.extraction.service import plan_text
    from tests.security.worst_case import CONCURRENCY

    workdir = Path(tempfile.mkdtemp(prefix="offload-", dir=BENCH_VAR))
    out: dict[str, Any] = {}
    log = workdir / "celery.log"
    with redis_server(workdir) as redis_url, celery_worker(redis_url, log, settings.cpu_workers) as oc:
        # The service's pool (same workers), but calls wait in line as Celery's do: the
        # comparison is of the work's path, not of admission.
        pool = cpu_pool(settings.model_copy(update={"cpu_queue": 4 * CONCURRENCY, "cpu_queue_wait_s": 600.0}))

        def via_celery(text: str) -> Awaitable[int]:
            return asyncio.to_thread(lambda: oc.plan_text_task.delay(text).get(timeout=120))

        def via_pool(text: str) -> Awaitable[Any]:
            docs = [TextDocument(id="doc", text=text)]
            return pool.run(plan_text, docs, [], settings, True, timeout_s=120)

        def via_thread(text: str) -> Awaitable[Any]:
            return asyncio.to_thread(plan_text, [TextDocument(id="doc", text=text)], [], settings, True)

        backends = {"process pool": via_pool, "celery default queue": via_celery, "thread (old)": via_thread}

        async def run() -> None:
            for backend, submit in backends.items():
                await submit("UR5 5 kg.")  # warm: workers started, caches filled
                rows: dict[str, Any] = {}
                for doc, text in DOCUMENTS.items():
                    latencies = []
                    for _ in range(calls):
                        started = time.perf_counter()
                        await submit(text)
                        latencies.append(time.perf_counter() - started)

                    async def concurrent(text: str = text, submit: Callable[[str], Awaitable[Any]] = submit) -> None:
                        await asyncio.gather(*(submit(text) for _ in range(CONCURRENCY)))

                    lag = await _loop_lag(concurrent)
                    rows[doc] = {
                        "p50_ms": round(statistics.median(latencies) * 1e3, 1),
                        "loop_lag_max_ms_4_concurrent": round(lag * 1e3, 1),
                    }
                    print(f"[offload] {backend:<22} {doc:<45} {rows[doc]}", flush=True)
                out[backend] = rows

        try:
            asyncio.run(run())
        finally:
            pool.close()
    return out


# ------------------------------------------------------------------ (c) hub neighbourhood


class ProfiledTransaction:
    """A read transaction whose statements run under ``PROFILE``, adding up their database hits."""

    def __init__(self, tx: Any) -> None:
        self.tx = tx
        self.db_hits = 0

    async def run(self, statement: str, params: dict[str, Any]) -> Any:
        result = await self.tx.run("PROFILE " + statement, params)
        records = [record async for record in result]
        self.db_hits += plan_hits((await result.consume()).profile)

        async def replay() -> Any:
            for record in records:
                yield record

        return replay()


def plan_hits(plan: Any) -> int:
    hits, stack = 0, [plan]
    while stack:
        step = stack.pop()
        hits += int(step.get("dbHits", 0))
        stack.extend(step.get("children", []))
    return hits


def hub(settings: Settings, driver: neo4j.Driver, runs: int) -> dict[str, Any]:
    """The service's level-by-level neighbourhood against the ``ANY SHORTEST`` statement it
    replaced, on the same 25k-edge hub, both through the service's client."""
    from services.graph.client import GraphClient
    from services.nodes.service import NEIGHBOR_LEVEL, breadth_first

    queries = get_queries()
    delete_all(driver)
    driver.execute_query(queries.get(HUB_GRAPH), leaves=HUB_LEAVES)
    any_shortest = queries.get(ANY_SHORTEST)
    level = queries.render(NEIGHBOR_LEVEL, rel_types=[], direction="both")
    out: dict[str, Any] = {}

    async def measure() -> None:
        client = GraphClient(settings)
        try:
            for start in ("task:hub", "task:7"):

                async def old(start: str = start) -> int:
                    return len(await client.read_cypher(any_shortest, id=start, limit=HUB_LIMIT))

                async def new(start: str = start, profiled: bool = False) -> int:
                    async def work(tx: Any) -> int:
                        proxy = ProfiledTransaction(tx) if profiled else tx
                        found, _ = await breadth_first(proxy, level, start=start, depth=3, limit=HUB_LIMIT)
                        return proxy.db_hits if profiled else len(found)

                    return await client.read(work)

                for name, once in (("any_shortest", old), ("level_by_level", new)):
                    seconds = []
                    for _ in range(runs):
                        started = time.perf_counter()
                        rows = await once()
                        seconds.append(time.perf_counter() - started)
                    assert rows == HUB_LIMIT, (name, start, rows)
                    if name == "any_shortest":
                        _, summary, _ = driver.execute_query("PROFILE " + any_shortest, id=start, limit=HUB_LIMIT)
                        hits = plan_hits(summary.profile)
                    else:
                        hits = await new(profiled=True)
                    row = {"median_s": round(statistics.median(seconds), 3), "db_hits": hits}
                    out[f"{name} from {start}"] = row
                    print(f"[hub] {name} from {start}: {row}", flush=True)
        finally:
            await client.close()

    asyncio.run(measure())
    delete_all(driver)
    for start in ("task:hub", "task:7"):
        old_row, new_row = out[f"any_shortest from {start}"], out[f"level_by_level from {start}"]
        out[f"speed-up from {start}"] = round(old_row["median_s"] / max(new_row["median_s"], 1e-6), 2)
    return out


SECTIONS = ("responsiveness", "offload", "hub")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--calls", type=int, default=5, help="sequential calls per document and backend")
    parser.add_argument(
        "--only",
        choices=SECTIONS,
        nargs="+",
        default=list(SECTIONS),
        help="sections to (re)measure; the others are kept from the output file",
    )
    add_output_options(parser, NAME)
    args = parser.parse_args()
    install_sigterm()
    BENCH_VAR.mkdir(parents=True, exist_ok=True)
    out = output_path(args, NAME)
    partial = len(args.only) < len(SECTIONS)
    result: dict[str, Any] = json.loads(out.read_text()) if out.is_file() and partial else {}
    result.update(
        command="python bench/bench_worst_case_latency.py"
        + (f" --calls {args.calls}" if args.calls != 5 else "")
        + (f" --only {' '.join(args.only)}" if partial else ""),
        started=datetime.now(UTC).isoformat(),
        machine=machine_info(),
    )
    from tests.conftest import WRITE_KEY

    with bench_neo4j("worst-case") as (neo4j_settings, how):
        settings = neo4j_settings.model_copy(update={"env": "test", "api_keys": f"{WRITE_KEY}:write"})
        result["neo4j"] = how
        result["defaults"] = {
            k: getattr(settings, k)
            for k in (
                "cpu_workers",
                "cpu_queue",
                "cpu_queue_wait_s",
                "extraction_document_timeout_s",
                "quality_max_items",
                "quality_concurrency",
            )
        }
        driver = neo4j.GraphDatabase.driver(settings.neo4j_uri, auth=settings.neo4j_auth())
        try:
            from services.graph.client import GraphClient

            async def schema() -> None:
                client = GraphClient(settings)
                await client.ensure_schema()
                await client.close()

            asyncio.run(schema())
            work = {
                "responsiveness": lambda: responsiveness(settings, driver),
                "offload": lambda: compare_offload(settings, args.calls),
                "hub": lambda: hub(settings, driver, args.calls),
            }
            for section in args.only:
                result[section] = work[section]()
                result["machine"][f"loadavg_after_{section}"] = [round(x, 2) for x in os.getloadavg()]
                out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")  # each section as it ends
        finally:
            driver.close()
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
