"""Property-based fuzzing of every endpoint from the app's own OpenAPI document
(schemathesis, all checks, stateless and stateful), against a real server and the real
Neo4j, with a bounded number of examples so it stays part of `make test` (about 1.5 min).

Stateless: the schema's examples and generated valid and invalid requests; stateful:
sequences that follow the document's links (an ingest, then reading the node it wrote).
Schemathesis' boundary-value "coverage" phase is left out for time (it builds bodies of
100+ MB); run it by adding `coverage` to `--phases`."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import neo4j

from tests.api.conftest import LiveServer
from tests.conftest import WRITE_KEY

CONFIG = Path(__file__).with_name("schemathesis.toml")
MAX_EXAMPLES = 20


def test_schemathesis_finds_no_failure(live_server: LiveServer, clean_graph: neo4j.Driver, tmp_path: Path) -> None:
    cmd = [
        str(Path(sys.executable).with_name("schemathesis")),
        "--config-file",
        str(CONFIG),
        "run",
        f"{live_server.url}/openapi.json",
        "--checks",
        "all",
        # The only DELETE (/v1/jobs/{id}) cancels; the cancelled job stays readable.
        "--exclude-checks",
        "use_after_free",
        "--phases",
        "examples,fuzzing,stateful",
        "--max-examples",
        str(MAX_EXAMPLES),
        "--seed",
        "20260101",
        "--workers",
        "1",
        "--header",
        f"X-API-Key: {WRITE_KEY}",
        "--generation-database",
        "none",
        "--request-timeout",
        "30",
        "--no-color",
        "--report",
        "junit",
        "--report-dir",
        str(tmp_path),
    ]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False, cwd=tmp_path)
    assert done.returncode == 0, done.stdout[-8000:] + done.stderr[-2000:]
