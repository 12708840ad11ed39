"""Docs table: start-up of the ``ikg`` CLI against the interpreter and the eager imports."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "cli_startup")
    median = data["median"]
    help_ = median["ikg --help"]
    eager = median["import every command module (eager CLI)"]
    rows = [
        [f"`{name}`" if name.startswith("ikg") else name, f"{m['wall_s']:.2f} s", f"{m['cpu_s']:.2f} s",
         f"{m['wall_s'] / help_['wall_s']:.1f}×"]
        for name, m in median.items()
    ]  # fmt: skip
    cpu_verdict = "met" if help_["cpu_s"] <= data["target_s"] else "**missed**"
    wall_verdict = "met" if help_["wall_s"] <= data["target_s"] else "**missed**"
    load_avg = data["loadavg_at_start"][0]
    return (
        table(["Start-up (median of each)", "wall", "CPU (user + sys)", "wall / `ikg --help`"], rows)
        + f"\nTarget `ikg --help` ≤ {data['target_s']:.0f} s: {cpu_verdict} in CPU time "
        f"({help_['cpu_s']:.2f} s), {wall_verdict} in wall time ({help_['wall_s']:.2f} s) at a load average of "
        f"{load_avg:.1f} on {data['nproc']} cores, where every process waits for a core "
        f"(the interpreter alone takes {median['python -c pass (interpreter alone)']['wall_s']:.2f} s of wall "
        f"for its {median['python -c pass (interpreter alone)']['cpu_s']:.2f} s of CPU). The lazy command table "
        f"saves {eager['cpu_s'] - help_['cpu_s']:.2f} CPU-s per start against importing every command module. "
        f"{data['repeats']} runs each, interleaved, with `PYTHONDONTWRITEBYTECODE=1` and the bytecode of "
        f"`uv sync --compile-bytecode`. Reproduce: `.venv/bin/python {data['command'].removeprefix('python ')}`\n"
    )
