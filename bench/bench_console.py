"""Speed of the web console in headless Chromium, on the seed graph of ``make run``.

1. First paint: first contentful paint of ``/console/`` (signed in, the task view), and
   the time until that view has rendered; baseline in the same run: ``/docs`` (Swagger UI,
   served by the same process).
2. A 1,000-node neighbourhood in the graph browser (one Resource with 1,000 Components):
   drawing time, the longest main-thread task and the longest gap between animation
   frames from the start of the drawing until SETTLE_MS after it; baseline in the same run:
   a 10-node neighbourhood.

Targets (issue: web console): first paint <= 1 s; the 1,000-node view draws without
freezing the page, read here as: in no run is a main-thread task in that window longer
than 200 ms (console_browser.NO_FREEZE_MS), the bound web.dev gives for a "good"
Interaction to Next Paint (so input is answered within it). Wall-clock figures depend on
the machine's load, which is recorded.

    .venv/bin/python bench/bench_console.py --repeats 5
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx

from bench.bench_ingest_throughput import BENCH_VAR, bench_neo4j
from bench.console_browser import NO_FREEZE_MS, SETTLE_MS, chromium, first_paint, hub_batch, neighbourhood_render
from bench.helpers import REPO_ROOT
from bench.worker_stack import API_KEY, api_server
from services.cli.graph_commands import default_seed_files
from services.policies.seed import register_committed
from services.seed.loader import seed_files

OUT = REPO_ROOT / "bench" / "results" / "console.json"
FIRST_PAINT_TARGET_MS = 1000.0
HUBS = {"resource:console_hub_1000": 1000, "resource:console_hub_10": 10}


def median(rows: list[dict[str, Any]], key: str) -> float:
    return float(statistics.median(r[key] for r in rows))


def summary(rows: list[dict[str, Any]], keys: tuple[str, ...]) -> dict[str, Any]:
    medians = {f"median_{k}": median(rows, k) for k in keys}
    maxima = {f"max_{k}": max(r[k] for r in rows) for k in keys}
    return {"samples": rows, **medians, **maxima}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path, default=OUT)
    args = parser.parse_args(argv)
    load_before = os.getloadavg()
    with bench_neo4j("console") as (neo4j_settings, how):
        var_dir = Path(tempfile.mkdtemp(prefix="console-stack-", dir=BENCH_VAR))
        # Its own store and runs; the Neo4j's var_dir stays (its password lives there).
        stores = {"artifact_dir": var_dir / "artifacts", "runs_dir": var_dir / "runs"}
        settings = neo4j_settings.model_copy(update=stores)
        asyncio.run(seed_files(default_seed_files(), settings=settings))
        register_committed(settings)
        with api_server(settings, var_dir / "api.log") as api:
            headers = {"X-API-Key": API_KEY}
            for hub, n in HUBS.items():
                httpx.post(f"{api}/v1/ingest", json=hub_batch(hub, n), headers=headers, timeout=300).raise_for_status()
            console = f"{api}/console/"
            paints: dict[str, list[dict[str, Any]]] = {"console": [], "docs": []}
            draws: dict[str, list[dict[str, Any]]] = {hub: [] for hub in HUBS}
            with chromium() as context:
                for _ in range(args.repeats):
                    paints["console"].append(first_paint(context, console, key=API_KEY))
                    paints["docs"].append(first_paint(context, f"{api}/docs", key=API_KEY, ready=".opblock"))
                    for hub, n in HUBS.items():
                        draws[hub].append(neighbourhood_render(context, console, hub, key=API_KEY, limit=n))
    paint_keys = ("first_contentful_paint_ms", "view_ready_ms")
    draw_keys = ("render_ms", "longest_task_ms", "max_frame_gap_ms", "blocking_ms", "frames")
    first = {name: summary(rows, paint_keys) for name, rows in paints.items()}
    hoods = {str(HUBS[hub]): summary(rows, draw_keys) for hub, rows in draws.items()}
    result = {
        "command": "python bench/bench_console.py" + (f" --repeats {args.repeats}" if args.repeats != 5 else ""),
        "neo4j": how,
        "browser": "system Chromium, headless, through Playwright",
        "machine": {"cpus": os.cpu_count(), "load_avg_1m": [load_before[0], os.getloadavg()[0]]},
        "repeats": args.repeats,
        "first_paint": first,
        "first_paint_ratio_console_to_docs": first["console"]["median_first_contentful_paint_ms"]
        / first["docs"]["median_first_contentful_paint_ms"],
        "first_paint_target_ms": FIRST_PAINT_TARGET_MS,
        "first_paint_met": first["console"]["median_first_contentful_paint_ms"] <= FIRST_PAINT_TARGET_MS,
        "neighbourhood": hoods,
        "draw_ratio_1000_to_10": hoods["1000"]["median_render_ms"] / hoods["10"]["median_render_ms"],
        "longest_task_target_ms": NO_FREEZE_MS,
        "settle_ms": SETTLE_MS,
        # Not freezing holds in every run, not in a typical one.
        "no_freeze_met": hoods["1000"]["max_longest_task_ms"] <= NO_FREEZE_MS,
        "measured_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=2))
    print(json.dumps({k: v for k, v in result.items() if k not in ("first_paint", "neighbourhood")}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
