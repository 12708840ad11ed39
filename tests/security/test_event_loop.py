"""Finding: ``POST /v1/ingest/text`` with 8,000 digits took 21-28 s, and ``/healthz`` took
20-25 s meanwhile: the work held the event loop.

The responsiveness contract, against a real uvicorn server: four concurrent worst-case
requests per endpoint (100k digits, 60k ``(``, ``"UR5. " x 20k`` as text; a 60k ``(``
header and a 100k-digit cell as a spec sheet; a quality check of a 100k-node graph) each
finish or are refused (413, 429, 504) within 2 s, with the server's default settings,
and ``/healthz``, polled every 10 ms by a separate process throughout, keeps a p99 of at
most 50 ms. The same poller runs first on the idle server: if the machine itself is so
busy that an idle ``/healthz`` has a p99 over half the budget, the loaded p99 may exceed
50 ms by no more than the idle p99 (the contract is about what our requests do, not
about the machine's other tenants). ``bench/bench_worst_case_latency.py`` records the
same figures.
"""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from typing import Any

import httpx
import neo4j
import pytest

from services.core.settings import Settings
from tests.api.conftest import LiveServer, serve
from tests.conftest import WRITE_KEY, wipe

BOUND_S = 2.0
HEALTHZ_P99_S = 0.050
CONCURRENCY = 4
SETTLE_S = 1.0
"""Pause between two endpoints' bursts: workers stopped at their time bound are replaced."""
ANSWERS = {200, 413, 422, 429, 504}
POLLER = """
import sys, time, httpx
url, seconds = sys.argv[1], float(sys.argv[2])
with httpx.Client(timeout=10) as c:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        t = time.perf_counter()
        c.get(url)
        print(time.perf_counter() - t, flush=True)
        time.sleep(0.01)
"""


def text_body(text: str) -> dict[str, Any]:
    return {"json": {"documents": [{"id": "worst", "text": text}], "dry_run": True}}


MAPPING = "label: Resource\ncolumns: {Model: model, Name: name, 'Payload (kg)': payload_kg}\n"


def sheet_body() -> dict[str, Any]:
    sheet = f"Model,Name,Payload (kg),{'(' * 60_000}\nUR5,UR5,{'1' * 100_000},x\n"
    return {"files": {"spec_sheet": ("s.csv", sheet, "text/csv"), "mapping": ("m.yaml", MAPPING)}}


WORST: dict[str, tuple[str, str, dict[str, Any]]] = {
    "text: 100k digits": ("POST", "/v1/ingest/text", text_body("1" * 100_000)),
    "text: 60k (": ("POST", "/v1/ingest/text", text_body("(" * 60_000)),
    "text: UR5. x 20k": ("POST", "/v1/ingest/text", text_body("UR5. " * 20_000)),
    "spec sheet: 60k ( header, 100k-digit cell": ("POST", "/v1/ingest/csv", sheet_body()),
}


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


class Poller:
    """``/healthz`` latencies from a separate process (the test's own threads cannot skew them)."""

    def __init__(self, server: LiveServer, seconds: float) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-c", POLLER, f"{server.url}/healthz", str(seconds)], stdout=subprocess.PIPE, text=True
        )

    def latencies(self, *, stop: bool = False) -> list[float]:
        """Every latency measured (one line each); ``stop`` ends the poller first."""
        if stop:
            self.proc.terminate()
        out, _ = self.proc.communicate(timeout=300)
        return [float(line) for line in out.split()]


def burst(server: LiveServer, method: str, path: str, body: dict[str, Any]) -> list[tuple[int, float]]:
    """``CONCURRENCY`` identical requests at once: (status, seconds) each."""
    results: list[tuple[int, float]] = []
    barrier = threading.Barrier(CONCURRENCY)

    def one() -> None:
        with httpx.Client(base_url=server.url, headers={"X-API-Key": WRITE_KEY}, timeout=60) as client:
            barrier.wait()
            started = time.perf_counter()
            response = client.request(method, path, **body)
            results.append((response.status_code, time.perf_counter() - started))

    threads = [threading.Thread(target=one) for _ in range(CONCURRENCY)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


@pytest.fixture(scope="module")
def server(neo4j_settings: Settings, sync_driver: neo4j.Driver) -> Iterator[LiveServer]:
    wipe(sync_driver, neo4j_settings.neo4j_database)
    with serve(neo4j_settings) as live:
        with httpx.Client(base_url=live.url, headers={"X-API-Key": WRITE_KEY}, timeout=300) as client:
            # The CPU workers start on first use: the first heavy request of the server pays for it.
            warm = client.post("/v1/ingest/text", json={"documents": [{"id": "w", "text": "UR5."}], "dry_run": True})
            assert warm.status_code == 200, warm.text
        yield live


def test_worst_case_requests_finish_or_are_refused_in_2_s_and_healthz_stays_fast(
    server: LiveServer, sync_driver: neo4j.Driver
) -> None:
    idle = Poller(server, 3.0).latencies()
    outcomes: dict[str, list[tuple[int, float]]] = {}
    poller = Poller(server, 1_000.0)  # stopped below, once every burst is done
    try:
        time.sleep(0.5)
        for name, (method, path, body) in WORST.items():
            outcomes[name] = burst(server, method, path, body)
            time.sleep(SETTLE_S)
        sync_driver.execute_query(
            "UNWIND range(1, 100000) AS i CREATE (:IkgNode:Resource {id: 'resource:q' + i, name: 'arm ' + i})"
        )
        outcomes["quality: 100k nodes"] = burst(server, "GET", "/v1/quality", {})
    finally:
        loaded = poller.latencies(stop=True)
        wipe(sync_driver, "neo4j")
    report = json.dumps({name: [(status, round(s, 3)) for status, s in got] for name, got in outcomes.items()})
    for name, got in outcomes.items():
        assert {status for status, _ in got} <= ANSWERS, (name, report)
        assert max(seconds for _, seconds in got) <= BOUND_S, (name, report)
    for name in WORST:
        assert any(status != 429 for status, _ in outcomes[name]), (name, "every request refused", report)
    assert {status for status, _ in outcomes["quality: 100k nodes"]} <= {413, 429}, report
    idle_p99, loaded_p99 = percentile(idle, 0.99), percentile(loaded, 0.99)
    budget = HEALTHZ_P99_S if idle_p99 <= HEALTHZ_P99_S / 2 else HEALTHZ_P99_S + idle_p99
    assert len(loaded) > 100, len(loaded)
    assert loaded_p99 <= budget, (f"healthz p99 {loaded_p99 * 1e3:.0f} ms (idle {idle_p99 * 1e3:.0f} ms)", report)
