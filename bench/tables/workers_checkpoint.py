"""Docs table: size and time of a resumable checkpoint against SB3's own save (``checkpoint.json``)."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "checkpoint")
    rows = [
        [
            f"{r['transitions']:,}",
            f"{r['checkpoint_bytes'] / 1e6:.0f} MB",
            f"{r['write_s']:.1f} s",
            f"{r['verify_and_restore_s']:.1f} s",
            f"{r['sb3_bytes'] / 1e6:.0f} MB, {r['sb3_write_s']:.1f} s, {r['sb3_load_s']:.1f} s",
            f"{r['sb3_write_s'] / r['write_s']:.2f}x",
        ]
        for r in data["rows"]
    ]
    header = [
        "transitions in D",
        "checkpoint",
        "write",
        "verify + restore",
        "SB3 save + save_replay_buffer (size, write, load)",
        "write speed vs SB3",
    ]
    m = data["machine"]
    return (
        table(header, rows)
        + f"\n{data['n_arms']} arms, buffer of {data['buffer_size']:,} transitions "
        f"({data['replay_buffer_bytes'] / 1e6:.0f} MB allocated). Machine: {m['cpu_model']}, "
        f"load average {m['load_average'][0]}. Reproduce: `.venv/bin/{data['command']}`\n"
    )
