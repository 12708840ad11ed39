"""The web console in a real headless Chromium (Playwright, the system browser), and the
two measurements of its speed: first paint, and drawing a large neighbourhood.

Shared by ``bench/bench_console.py`` (which records the figures) and the browser tests in
``tests/console/`` (which drive the flows and check the figures against generous bounds).
Playwright never downloads a browser here: it launches ``/usr/bin/chromium`` through
``executable_path``, with an empty profile and no background networking.
"""

from __future__ import annotations

import contextlib
import json
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from playwright.sync_api import BrowserContext, Page, sync_playwright

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or "/usr/bin/chromium"
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)
AIR_GAPPED = "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1"
"""Every host name except the server's fails to resolve."""
VIEWPORT = {"width": 1280, "height": 900}
NO_FREEZE_MS = 200.0
"""The longest main-thread task allowed while the graph draws: web.dev's bound for a "good"
Interaction to Next Paint, so input that arrives meanwhile is answered within it."""
SETTLE_MS = 500
"""How long after the draw the page is still watched, so a late stall counts too."""
KEY_ITEM, SCOPE_ITEM = "ikg.apiKey", "ikg.scope"
"""The console's sessionStorage items (services/console/static/js/api.js)."""

MONITOR = """
(() => {
  // Main-thread responsiveness while the page works: every long task (> 50 ms) and the
  // longest gap between animation frames.
  window.__ikgPerf = { longTasks: [], frameGaps: [] };
  try {
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) {
        window.__ikgPerf.longTasks.push({ start: entry.startTime, duration: entry.duration });
      }
    }).observe({ type: "longtask", buffered: true });
  } catch (e) {}
  let last = performance.now();
  const tick = (now) => {
    window.__ikgPerf.frameGaps.push({ start: last, duration: now - last });
    last = now;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
})();
"""


@contextlib.contextmanager
def chromium(*, air_gapped: bool = True, profile: Path | None = None) -> Iterator[BrowserContext]:
    """A fresh browser with an empty user-data-dir (removed afterwards unless given)."""
    with contextlib.ExitStack() as stack:
        if profile is None:
            profile = Path(stack.enter_context(tempfile.TemporaryDirectory(prefix="ikg-chromium-")))
        playwright = stack.enter_context(sync_playwright())
        context = playwright.chromium.launch_persistent_context(
            str(profile),
            executable_path=CHROMIUM,
            headless=True,
            args=[*FLAGS, *((AIR_GAPPED,) if air_gapped else ())],
            viewport=VIEWPORT,
            accept_downloads=True,
        )
        # Generous: on a busy machine a page may take long to load; slow is not broken.
        context.set_default_timeout(120_000)
        context.set_default_navigation_timeout(240_000)
        try:
            yield context
        finally:
            context.close()


def with_key(page: Page, key: str, scope: str) -> Page:
    """Open the console already signed in, as after entering the key (sessionStorage)."""
    items = {KEY_ITEM: key, SCOPE_ITEM: scope}
    script = f"for (const [k, v] of Object.entries({json.dumps(items)})) sessionStorage.setItem(k, v);"
    page.add_init_script(f"try {{ {script} }} catch (e) {{}}")  # about:blank has no storage
    return page


def first_paint(
    context: BrowserContext, url: str, *, key: str, scope: str = "read", ready: str = "body[data-ready]"
) -> dict[str, float]:
    """First contentful paint of ``url`` and the time until ``ready`` shows (its view rendered), ms."""
    page = with_key(context.new_page(), key, scope)
    page.goto(url)
    page.wait_for_selector(ready)
    timing: dict[str, float] = page.evaluate(
        """() => {
          const fcp = performance.getEntriesByName("first-contentful-paint")[0];
          const nav = performance.getEntriesByType("navigation")[0];
          return {
            first_contentful_paint_ms: fcp ? fcp.startTime : null,
            dom_content_loaded_ms: nav ? nav.domContentLoadedEventEnd : null,
            view_ready_ms: performance.now(),
          };
        }"""
    )
    page.close()
    return timing


def neighbourhood_render(
    context: BrowserContext, console_url: str, node_id: str, *, key: str, limit: int, scope: str = "read"
) -> dict[str, Any]:
    """Open the graph browser on ``node_id`` with ``limit`` neighbours; how long drawing took
    and how responsive the page stayed while it drew and for SETTLE_MS after (longest task,
    longest gap between frames)."""
    page = with_key(context.new_page(), key, scope)
    page.add_init_script(MONITOR)
    page.goto(f"{console_url}#/graph/{node_id.replace(':', '%3A')}?limit={limit}")
    canvas = page.wait_for_selector("#graph-canvas[data-render-ms]", timeout=120_000)
    assert canvas is not None
    page.wait_for_timeout(SETTLE_MS)
    perf: dict[str, Any] = page.evaluate(
        """() => {
          // What overlaps the drawing and the settling time after it, not loading the page.
          const start = performance.getEntriesByName("ikg:draw-start")[0].startTime;
          const end = performance.now();
          const overlaps = (x) => x.start + x.duration >= start && x.start <= end;
          const during = (xs) => xs.filter(overlaps).map((x) => x.duration);
          return { tasks: during(window.__ikgPerf.longTasks), gaps: during(window.__ikgPerf.frameGaps) };
        }"""
    )
    tasks = perf["tasks"]
    result = {
        "nodes_drawn": int(canvas.get_attribute("data-nodes") or 0),
        "render_ms": float(canvas.get_attribute("data-render-ms") or "nan"),
        "longest_task_ms": max(tasks, default=0.0),
        "blocking_ms": sum(max(0.0, t - 50.0) for t in tasks),
        "long_tasks": len(tasks),
        "max_frame_gap_ms": max(perf["gaps"], default=0.0),
        "frames": len(perf["gaps"]),
    }
    page.close()
    return result


def hub_batch(hub_id: str, n: int) -> dict[str, Any]:
    """An ingest batch: one Resource with ``n`` Components (a neighbourhood of n + 1 nodes)."""
    nodes = [{"id": hub_id, "label": "Resource", "properties": {"name": f"Hub with {n} parts"}}]
    edges = []
    for i in range(n):
        part = f"{hub_id}:part_{i:04d}"
        nodes.append({"id": part, "label": "Component", "properties": {"name": f"part {i:04d}"}})
        edges.append({"source": hub_id, "target": part, "type": "HAS_COMPONENT"})
    return {"nodes": nodes, "edges": edges}
