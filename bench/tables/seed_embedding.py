"""Docs table: what training the embedding model adds to `ikg seed`."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "seed_embedding")
    a, b = data["no_embed"], data["embed"]
    rows = [
        ["`ikg seed --reset --no-embed`", f"{a['wall_s']:.1f}", f"{a['cpu_s']:.1f}", ""],
        ["`ikg seed --reset` (trains the model)", f"{b['wall_s']:.1f}", f"{b['cpu_s']:.1f}",
         f"{b['training_line_s']:.1f}"],
    ]  # fmt: skip
    config = data["embedding_config"]
    load_average = data["load_average"][0]
    command = data["command"].removeprefix("python ")
    cache = "cached" if data.get("bytecode_cached") else "not cached (PYTHONDONTWRITEBYTECODE)"
    return (
        table(["command", "wall (s)", "CPU (s)", "embedding step as printed (s)"], rows)
        + f"\nMedians of {data['reps']} alternating runs, each a fresh process (imports included, bytecode "
        + f"{cache}). Training adds {data['added_cpu_s']:.1f} CPU-seconds ({data['ratio_cpu']:.1f}x the plain "
        + f"seed), with the configuration the JSON records ({config.get('encoder', 'gcn')} encoder, "
        + f"{config.get('loss', 'margin')} loss, {config['epochs']} epochs, dim {config['dim']}) on 1 torch "
        + f"thread. Load average {load_average:.1f} on {data['cpu_count']} cores while measuring, so the wall "
        + f"times are longer than on an idle machine. Reproduce: `.venv/bin/python {command}`\n"
    )
