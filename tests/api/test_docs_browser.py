"""The docs pages render in a real headless Chromium with no network beyond the server:
their JavaScript and CSS come from an installed package, not a CDN."""

from __future__ import annotations

import subprocess
from pathlib import Path

from bench.console_browser import AIR_GAPPED, CHROMIUM
from bench.console_browser import FLAGS as BROWSER_FLAGS
from tests.api.conftest import LiveServer

# The console benchmark's browser, air-gapped: every host name except the server's fails
# to resolve. --dump-dom waits for the page's scripts within the virtual time budget.
FLAGS = (*BROWSER_FLAGS, AIR_GAPPED, "--virtual-time-budget=15000")


def rendered_dom(url: str, profile: Path) -> str:
    assert Path(CHROMIUM).exists(), "chromium is not installed (apt-get install chromium)"
    done = subprocess.run(
        [CHROMIUM, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_swagger_ui_renders_the_endpoint_list_offline(live_server: LiveServer, tmp_path: Path) -> None:
    dom = rendered_dom(f"{live_server.url}/docs", tmp_path / "profile")
    assert "static-offline-docs/swagger-ui-bundle.js" in dom
    assert "opblock-summary-path" in dom, dom[:2000]
    for path in ("/v1/ingest", "/v1/nodes/{node_id}", "/v1/query"):
        assert f'data-path="{path}"' in dom, path


def test_redoc_renders_the_operations_offline(live_server: LiveServer, tmp_path: Path) -> None:
    dom = rendered_dom(f"{live_server.url}/redoc", tmp_path / "profile")
    assert "static-offline-docs/redoc.standalone.js" in dom
    assert "Ingest a batch of nodes and edges" in dom and "Rule-based search" in dom, dom[:2000]
