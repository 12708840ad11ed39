"""The worst-case scenario, in one place: ``test_event_loop.py`` asserts the
responsiveness contract on it and ``bench/bench_worst_case_latency.py`` records its figures.

Against a running server: ``/healthz`` polled from a separate process on the idle server,
then again throughout a burst of :data:`CONCURRENCY` identical requests per worst case
(100k digits, 60k ``(``, ``"UR5. " x 20k`` as text; a 60k ``(`` header and a 100k-digit
cell as a spec sheet) and a burst of quality checks of a :data:`QUALITY_NODES`-node graph.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from typing import Any

import httpx
import neo4j

from services.graph.queries import get_queries
from tests.api.conftest import LiveServer
from tests.conftest import WRITE_KEY

BOUND_S = 2.0
"""Every worst-case request is answered or refused within this."""
HEALTHZ_P99_S = 0.050
"""``/healthz`` p99 during the bursts."""
CONCURRENCY = 4
IDLE_S = 5.0
"""How long ``/healthz`` is polled on the idle server first."""
SETTLE_S = 1.0
"""Pause between two endpoints' bursts: workers stopped at their time bound are replaced."""
QUALITY_NODES = 100_000
MANY_RESOURCES = "bench/many_resources"
ANSWERS = {200, 413, 422, 429, 504}
POLLER = """
import sys, time, httpx
url, seconds = sys.argv[1], float(sys.argv[2])
with httpx.Client(timeout=10) as c:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        at, t = time.monotonic(), time.perf_counter()
        c.get(url)
        print(at, time.perf_counter() - t, flush=True)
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
QUALITY = f"quality: {QUALITY_NODES // 1000}k nodes"


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


class Poller:
    """``/healthz`` latencies from a separate process (the caller's own threads cannot skew them)."""

    def __init__(self, server: LiveServer, seconds: float) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-c", POLLER, f"{server.url}/healthz", str(seconds)], stdout=subprocess.PIPE, text=True
        )
        assert self.proc.stdout is not None
        # Polling has begun once the first answer is in (a loaded machine may take seconds
        # to start an interpreter): what comes next is measured.
        self._first = self.proc.stdout.readline()

    def samples(self, *, stop: bool = False) -> list[tuple[float, float]]:
        """Every request's (monotonic start, seconds); ``stop`` ends the poller first."""
        if stop:
            self.proc.terminate()
        out, _ = self.proc.communicate(timeout=300)
        lines = (line.split() for line in (self._first + out).splitlines() if line)
        return [(float(at), float(seconds)) for at, seconds in lines]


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


def warm(server: LiveServer) -> None:
    """The CPU workers start on first use: the first heavy request of a server pays for it."""
    with httpx.Client(base_url=server.url, headers={"X-API-Key": WRITE_KEY}, timeout=300) as client:
        response = client.post("/v1/ingest/text", json={"documents": [{"id": "w", "text": "UR5."}], "dry_run": True})
    assert response.status_code == 200, response.text


@dataclass
class Outcome:
    idle: list[float]
    """``/healthz`` seconds on the idle server."""
    samples: list[tuple[float, float]]
    """``/healthz`` (monotonic start, seconds) throughout the bursts."""
    requests: dict[str, list[tuple[int, float]]]
    """(status, seconds) of every request, by worst case."""
    spans: dict[str, tuple[float, float]]
    """When each burst ran (monotonic start and end; the clock the poller uses)."""
    loadavg: dict[str, list[float]]
    """The machine's load average before and after the bursts (the machine may be shared)."""

    @property
    def loaded(self) -> list[float]:
        return [seconds for _, seconds in self.samples]

    def during(self, name: str) -> list[float]:
        """``/healthz`` seconds of the requests sent while burst ``name`` ran."""
        start, end = self.spans[name]
        return [seconds for at, seconds in self.samples if start <= at <= end]


def run(server: LiveServer, driver: neo4j.Driver) -> Outcome:
    """The scenario on a warmed server whose graph is empty; it leaves the
    :data:`QUALITY_NODES` resources behind (the caller wipes)."""
    idle = [seconds for _, seconds in Poller(server, IDLE_S).samples()]
    before = [round(x, 2) for x in os.getloadavg()]
    requests: dict[str, list[tuple[int, float]]] = {}
    spans: dict[str, tuple[float, float]] = {}

    def timed_burst(name: str, method: str, path: str, body: dict[str, Any]) -> None:
        start = time.monotonic()
        requests[name] = burst(server, method, path, body)
        spans[name] = (start, time.monotonic())

    poller = Poller(server, 1_000.0)  # stopped below, once every burst is done
    try:
        for name, (method, path, body) in WORST.items():
            timed_burst(name, method, path, body)
            time.sleep(SETTLE_S)
        driver.execute_query(get_queries().get(MANY_RESOURCES), count=QUALITY_NODES)
        timed_burst(QUALITY, "GET", "/v1/quality", {})
    finally:
        samples = poller.samples(stop=True)
    after = [round(x, 2) for x in os.getloadavg()]
    loadavg = {"before": before, "after": after}
    return Outcome(idle=idle, samples=samples, requests=requests, spans=spans, loadavg=loadavg)
