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
about the machine's other tenants). The scenario lives in ``worst_case.py``;
``bench/bench_worst_case_latency.py`` records its figures.
"""

from __future__ import annotations

import json
from collections.abc import Iterator

import neo4j
import pytest

from services.core.settings import Settings
from tests.api.conftest import LiveServer, serve
from tests.conftest import wipe
from tests.security import worst_case
from tests.security.worst_case import ANSWERS, BOUND_S, HEALTHZ_P99_S, QUALITY, WORST, percentile


@pytest.fixture(scope="module")
def server(neo4j_settings: Settings, sync_driver: neo4j.Driver) -> Iterator[LiveServer]:
    wipe(sync_driver, neo4j_settings.neo4j_database)
    with serve(neo4j_settings) as live:
        worst_case.warm(live)
        yield live


def test_worst_case_requests_finish_or_are_refused_in_2_s_and_healthz_stays_fast(
    server: LiveServer, sync_driver: neo4j.Driver, neo4j_settings: Settings
) -> None:
    try:
        outcome = worst_case.run(server, sync_driver)
    finally:
        wipe(sync_driver, neo4j_settings.neo4j_database)
    requests = outcome.requests
    report = json.dumps({name: [(status, round(s, 3)) for status, s in got] for name, got in requests.items()})
    for name, got in requests.items():
        assert {status for status, _ in got} <= ANSWERS, (name, report)
        assert max(seconds for _, seconds in got) <= BOUND_S, (name, report)
    for name in WORST:
        assert any(status != 429 for status, _ in requests[name]), (name, "every request refused", report)
    assert {status for status, _ in requests[QUALITY]} <= {413, 429}, report
    idle_p99, loaded_p99 = percentile(outcome.idle, 0.99), percentile(outcome.loaded, 0.99)
    budget = HEALTHZ_P99_S if idle_p99 <= HEALTHZ_P99_S / 2 else HEALTHZ_P99_S + idle_p99
    assert len(outcome.loaded) > 100, len(outcome.loaded)
    assert loaded_p99 <= budget, (f"healthz p99 {loaded_p99 * 1e3:.0f} ms (idle {idle_p99 * 1e3:.0f} ms)", report)
