"""The contract: schemathesis over every operation of the app's own OpenAPI document,
with every check and every phase (examples, coverage, fuzzing, stateful), against a real
server and the real Neo4j, finds no failure.

As strict as ``schemathesis run --checks all --max-examples 30`` from outside, with the
departures written down in tests/api/schemathesis.toml: ``use_after_free`` is off (the
one DELETE cancels a job, which stays readable), a 413 counts as rejecting an invalid
body, and a schema-valid request may get a 422 only for a rule JSON Schema cannot state,
which its operation names (the check in tests/api/schemathesis_hooks.py fails any other).
"""

from __future__ import annotations

import asyncio
import os
import subprocess
import sys
from pathlib import Path

import httpx
import neo4j
import pytest

from services.cli.graph_commands import default_seed_files
from services.core.settings import REPO_ROOT, Settings
from services.seed.loader import seed_files
from tests.api.conftest import LiveServer
from tests.conftest import WRITE_KEY

CONFIG = Path(__file__).with_name("schemathesis.toml")
HOOKS = "tests.api.schemathesis_hooks"
MAX_EXAMPLES = 30
WORKERS = 1
"""One client thread: on Python 3.11, two threads building ASTs at once (hypothesis does,
while generating) can raise a spurious ``SystemError: AST constructor recursion depth
mismatch`` (CPython gh-106905), which schemathesis reports as an error of the run."""
WARM_UP = {
    "/v1/configure": {"name": "Multi-robot reaching", "resources": [{"name": "UR5", "count": 2}]},
    "/v1/ingest/text": {"documents": [{"id": "warm-up", "text": "The UR5 picks the cover."}], "dry_run": True},
    "/v1/query/semantic": {"source": {"text": "cover"}, "target_label": "Task"},
}
"""One request to each route that imports a library on first use (torch, igraph, spaCy),
so the import, a start-up cost, is not timed against schemathesis' 10 s per response."""
RUN_TIMEOUT_S = 1800
"""The whole run's bound; on a loaded 2-core machine it takes well over the suite's 900 s default."""


@pytest.mark.timeout(RUN_TIMEOUT_S + 300)
def test_schemathesis_finds_no_failure(
    live_server: LiveServer, neo4j_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Path
) -> None:
    # The paper's examples, so requests reach decomposition, reuse and resolution.
    asyncio.run(seed_files(default_seed_files(), settings=neo4j_settings))
    with httpx.Client(base_url=live_server.url, headers={"X-API-Key": WRITE_KEY}, timeout=300) as client:
        for path, body in WARM_UP.items():
            assert client.post(path, json=body).status_code < 500, path
    cmd = [
        str(Path(sys.executable).with_name("schemathesis")),
        "--config-file",
        str(CONFIG),
        "run",
        f"{live_server.url}/openapi.json",
        "--checks",
        "all",
        "--exclude-checks",
        "use_after_free",
        "--max-examples",
        str(MAX_EXAMPLES),
        "--seed",
        "20260101",
        "--workers",
        str(WORKERS),
        "--header",
        f"X-API-Key: {WRITE_KEY}",
        "--generation-database",
        "none",
        "--request-timeout",
        "60",
        "--no-color",
        "--report",
        "junit",
        "--report-dir",
        str(tmp_path),
    ]
    env = {**os.environ, "SCHEMATHESIS_HOOKS": HOOKS, "PYTHONPATH": str(REPO_ROOT)}
    done = subprocess.run(
        cmd, capture_output=True, text=True, timeout=RUN_TIMEOUT_S, check=False, cwd=tmp_path, env=env
    )
    assert done.returncode == 0, done.stdout[-12000:] + done.stderr[-2000:]
