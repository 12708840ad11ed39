"""Every shell block of the README runs as written, in a fresh shell, against a real stack.

The stack is what `make run` starts, on the test session's own ports: the test Neo4j,
redis-server, the graph seeded by `ikg seed`, and `ikg serve`. The blocks after the
two commands run in one `bash -euo pipefail` with an empty environment (as a second
terminal would), in a directory holding `var/run/api-key` as `make run` leaves it.
Two wrappers make a wrong example fail: `jq -e` (a filter that finds nothing gives null,
which fails), and `curl` reporting every response's status on stderr, which must be
2xx except where the README shows an error on purpose.
"""

from __future__ import annotations

import re
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import neo4j
import pytest

from services.core.settings import REPO_ROOT, Settings
from tests.api.conftest import free_port
from tests.conftest import WRITE_KEY
from tests.workers.fixtures import IKG, settings_env

README = REPO_ROOT / "README.md"
PRELUDE = """
curl() { command curl -w '%{stderr}HTTP %{http_code} %{url_effective}\\n' "$@"; }
jq() { command jq -e "$@"; }
"""
# The README's deliberate errors: a bad ingest batch is a 422 listing every violation.
EXPECTED_ERRORS = {("422", "/v1/ingest")}


def shell_blocks(text: str) -> list[str]:
    return re.findall(r"^```bash\n(.*?)^```", text, re.DOTALL | re.MULTILINE)


def runnable_blocks(text: str) -> list[str]:
    """Every block but the one that shows the two make commands (they start the stack itself)."""
    return [b for b in shell_blocks(text) if not re.match(r"make (run|test)\b", b.lstrip())]


@pytest.fixture
def stack(worker_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Path) -> Iterator[int]:
    """`ikg seed` then `ikg serve` over the test Neo4j and Redis; yields the API port."""
    env = settings_env(worker_settings) | {"IKG_API_KEYS": f"{WRITE_KEY}:write"}
    seeded = subprocess.run([IKG, "seed"], env=env, cwd=REPO_ROOT, capture_output=True, text=True, timeout=600)
    assert seeded.returncode == 0, seeded.stderr
    port = free_port()
    log = (tmp_path / "serve.log").open("wb")
    server = subprocess.Popen(
        [IKG, "serve", "--port", str(port)], env=env, cwd=REPO_ROOT, stdout=log, stderr=subprocess.STDOUT
    )
    try:
        deadline = time.monotonic() + 300  # the app imports torch and spaCy; the machine may be busy
        while True:
            try:
                if httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            assert server.poll() is None and time.monotonic() < deadline, (tmp_path / "serve.log").read_text()
            time.sleep(0.5)
        yield port
    finally:
        server.terminate()
        server.wait(timeout=30)
        log.close()


def test_the_readme_has_the_blocks_this_test_runs() -> None:
    blocks = shell_blocks(README.read_text(encoding="utf-8"))
    assert any(b.startswith("make run") for b in blocks)
    assert len(runnable_blocks(README.read_text(encoding="utf-8"))) >= 3


def test_every_readme_command_works_as_written(stack: int, tmp_path: Path) -> None:
    home = tmp_path / "home"
    (home / "var" / "run").mkdir(parents=True)
    (home / "var" / "run" / "api-key").write_text(WRITE_KEY + "\n", encoding="utf-8")
    curve = Path("/tmp/ur5x4_curve.png")  # where the README's example writes it
    curve.unlink(missing_ok=True)
    script = PRELUDE + "\n".join(runnable_blocks(README.read_text(encoding="utf-8")))
    done = subprocess.run(
        ["bash", "-euo", "pipefail", "-c", script],
        cwd=home,
        env={"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": str(home), "IKG_API_PORT": str(stack)},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, f"stdout:\n{done.stdout[-3000:]}\nstderr:\n{done.stderr[-3000:]}"
    statuses = re.findall(r"^HTTP (\d{3}) http://127\.0\.0\.1:\d+([^?\s]*)", done.stderr, re.MULTILINE)
    assert len(statuses) >= 10
    unexpected = [(code, path) for code, path in statuses if not code.startswith("2")]
    assert set(unexpected) == EXPECTED_ERRORS, done.stderr
    # the first request needs training and says why each committed policy was rejected, as the README says
    assert '"reused": false' in done.stdout and '"training_needed": true' in done.stdout
    assert '"policy:ur5x4_contested"' in done.stdout and "0.4 < 0.8" in done.stdout
    assert curve.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
