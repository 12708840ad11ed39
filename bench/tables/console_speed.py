"""Docs table: the web console's first paint and a 1,000-node neighbourhood, in Chromium."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def _verdict(met: bool) -> str:
    return "met" if met else "**missed**"


def _task(ms: float) -> str:
    # The browser's long-task observer reports only tasks over 50 ms; 0 means none was.
    return f"{ms:.0f} ms" if ms else "< 50 ms"


def render(results_dir: Path) -> str:
    data = load(results_dir, "console")
    paint, hoods = data["first_paint"], data["neighbourhood"]
    console, docs = paint["console"], paint["docs"]
    rows = [
        ["`/console/` (task view, signed in)", f"{console['median_first_contentful_paint_ms']:.0f} ms",
         f"{console['median_view_ready_ms']:.0f} ms", "1.00×"],
        ["`/docs` (Swagger UI, same server)", f"{docs['median_first_contentful_paint_ms']:.0f} ms",
         f"{docs['median_view_ready_ms']:.0f} ms",
         f"{docs['median_first_contentful_paint_ms'] / console['median_first_contentful_paint_ms']:.2f}×"],
    ]  # fmt: skip
    draws = [
        [f"{int(n):,} neighbours", f"{h['median_render_ms']:.0f} ms", _task(h['median_longest_task_ms']),
         _task(h['max_longest_task_ms']), f"{h['median_max_frame_gap_ms']:.0f} ms", f"{h['median_frames']:.0f}"]
        for n, h in sorted(hoods.items(), key=lambda item: int(item[0]))
    ]  # fmt: skip
    load_avg = data["machine"]["load_avg_1m"]
    return (
        table(["First paint (median)", "first contentful paint", "view rendered", "FCP / console's"], rows)
        + f"\nTarget first paint ≤ {data['first_paint_target_ms']:.0f} ms: "
        f"{_verdict(data['first_paint_met'])} ({console['median_first_contentful_paint_ms']:.0f} ms).\n\n"
        + table(
            [
                "Graph browser, one hub",
                "drawn in (median)",
                "longest task (median)",
                "longest task (max)",
                "longest frame gap",
                f"frames (drawing + {data['settle_ms']} ms)",
            ],
            draws,
        )  # fmt: skip
        + f"\nTarget for 1,000 neighbours, no main-thread task over {data['longest_task_target_ms']:.0f} ms "
        f"in any run, from the start of the drawing until {data['settle_ms']} ms after it: "
        f"{_verdict(data['no_freeze_met'])} "
        f"(drawing 1,000 takes {data['draw_ratio_1000_to_10']:.1f}× the time of 10). "
        f"{data['repeats']} runs each in headless Chromium on {data['machine']['cpus']} cores at a load average "
        f"of {load_avg[0]:.1f} to {load_avg[1]:.1f}, measured {data['measured_at'][:10]}. "
        f"Reproduce: `.venv/bin/python {data['command'].removeprefix('python ')}`\n"
    )
