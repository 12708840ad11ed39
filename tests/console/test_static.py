"""``/console`` is served from the repository's files, with headers that keep the page on
its own origin, and with vendored libraries that match their recorded hashes and licences."""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

from fastapi.testclient import TestClient

from services.console.router import CONTENT_SECURITY_POLICY, STATIC_DIR
from services.console.vendor import LIBRARIES, MANIFEST
from tests.conftest import READ_KEY, WRITE_KEY

# Anything the browser would fetch from another origin: a module import, a src/href, url().
EXTERNAL = re.compile(r"""(?:\bfrom\s*|\bimport\s*\(\s*|\bsrc=|\bhref=|url\()\s*["']?(?:https?:)?//""", re.I)


def test_console_redirects_to_its_index_with_a_strict_policy(api: TestClient) -> None:
    moved = api.get("/console", follow_redirects=False, headers={"X-API-Key": ""})
    assert moved.status_code in (301, 307) and moved.headers["location"].endswith("/console/")
    page = api.get("/console/", headers={})
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert '<script type="module" src="js/app.js">' in page.text
    assert page.headers["content-security-policy"] == CONTENT_SECURITY_POLICY
    assert "default-src 'self'" in CONTENT_SECURITY_POLICY and "connect-src 'self'" in CONTENT_SECURITY_POLICY
    assert page.headers["x-content-type-options"] == "nosniff"


def test_modules_are_served_as_javascript(api: TestClient) -> None:
    for path in ("js/app.js", "js/widgets/graph_view.js", "vendor/uplot-1.6.32/uPlot.esm.js"):
        response = api.get(f"/console/{path}")
        assert response.status_code == 200, path
        assert response.headers["content-type"].split(";")[0] == "text/javascript", path


def test_only_the_console_files_are_served(api: TestClient) -> None:
    for path in ("/console/../services/core/settings.py", "/console/%2e%2e/pyproject.toml", "/console/nope.js"):
        assert api.get(path).status_code == 404, path


def test_no_file_of_the_console_reaches_another_origin() -> None:
    own = [p for p in STATIC_DIR.rglob("*") if p.suffix in {".html", ".js", ".css"} and "vendor" not in p.parts]
    assert len(own) >= 10
    for path in own:
        assert not EXTERNAL.search(path.read_text()), path


def test_vendored_files_match_the_manifest_with_their_licences() -> None:
    manifest = json.loads(MANIFEST.read_text())
    recorded = {lib["name"]: lib for lib in manifest["libraries"]}
    assert {lib.name: lib.version for lib in LIBRARIES} == {n: lib["version"] for n, lib in recorded.items()}
    vendor = MANIFEST.parent
    on_disk = {str(p.relative_to(vendor)) for p in vendor.rglob("*") if p.is_file() and p != MANIFEST}
    listed = {path for lib in recorded.values() for path in lib["files"]}
    assert on_disk == listed, "vendor/ holds files the manifest does not list (or misses some)"
    for lib in recorded.values():
        # MIT-licensed: the licence text travels with the files.
        assert lib["licence"] in lib["files"]
        assert "Permission is hereby granted" in (vendor / lib["licence"]).read_text()
        for path, digest in lib["files"].items():
            assert hashlib.sha256((vendor / path).read_bytes()).hexdigest() == digest, path
        assert Path(lib["licence"]).parent.name == f"{lib['name']}-{lib['version']}"


def test_whoami_answers_the_scope_of_the_key(api: TestClient) -> None:
    assert api.get("/v1/whoami", headers={"X-API-Key": READ_KEY}).json() == {"scope": "read"}
    assert api.get("/v1/whoami", headers={"X-API-Key": WRITE_KEY}).json() == {"scope": "write"}
    missing = api.get("/v1/whoami", headers={"X-API-Key": ""})
    assert missing.status_code == 401 and missing.headers["content-type"] == "application/problem+json"
    assert api.get("/v1/whoami", headers={"X-API-Key": "not-a-key"}).status_code == 401
    operation = api.get("/openapi.json").json()["paths"]["/v1/whoami"]["get"]
    assert set(operation["responses"]) == {"200", "401"}
    assert "application/problem+json" in operation["responses"]["401"]["content"]
