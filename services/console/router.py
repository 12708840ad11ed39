"""Serving ``/console``: files from ``static/`` with headers that keep the page on this origin.

The console is plain ES modules with vendored, version-pinned libraries (see
``static/vendor/VENDORED.json``), so there is no build step and nothing comes from a CDN.
The Content-Security-Policy makes the browser refuse any script, style, image or
connection from another origin, so the page works, and can only work, air-gapped.
"""

from __future__ import annotations

import mimetypes
from pathlib import Path

from fastapi import FastAPI
from starlette.responses import Response
from starlette.staticfiles import StaticFiles
from starlette.types import Scope

STATIC_DIR = Path(__file__).with_name("static")
MOUNT_PATH = "/console"
CONTENT_SECURITY_POLICY = "; ".join(
    (
        "default-src 'self'",
        "script-src 'self'",
        # uPlot sizes its elements, and a label chip takes its colour, through inline style attributes.
        "style-src 'self' 'unsafe-inline'",
        # Episodes, curves and downloads are fetched with the key, then shown from blob: URLs.
        "img-src 'self' blob: data:",
        "media-src 'self' blob:",
        "connect-src 'self'",
        "object-src 'none'",
        "base-uri 'none'",
        "form-action 'none'",
        "frame-ancestors 'none'",
    )
)
HEADERS = {
    "Content-Security-Policy": CONTENT_SECURITY_POLICY,
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    # Revalidate every time (ETag): an upgraded service never runs yesterday's modules.
    "Cache-Control": "no-cache",
}
# Python's table does not know .mjs everywhere; a module script must be served as JavaScript.
mimetypes.add_type("text/javascript", ".mjs")
mimetypes.add_type("text/javascript", ".js")


class ConsoleFiles(StaticFiles):
    async def get_response(self, path: str, scope: Scope) -> Response:
        response = await super().get_response(path, scope)
        response.headers.update(HEADERS)
        return response


def mount_console(app: FastAPI) -> None:
    """``/console/`` serves ``index.html``; ``/console`` redirects there."""
    app.mount(MOUNT_PATH, ConsoleFiles(directory=STATIC_DIR, html=True), name="console")
