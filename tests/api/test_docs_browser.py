"""The docs pages render in a real headless Chromium with no network beyond the server:
their JavaScript and CSS come from an installed package, not a CDN."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from tests.api.conftest import LiveServer

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    # Air-gapped: every host name except the server's fails to resolve.
    "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
    "--virtual-time-budget=15000",
)


def rendered_dom(url: str, profile: Path) -> str:
    assert CHROMIUM, "chromium is not installed (apt-get install chromium)"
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
