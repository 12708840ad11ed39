"""Docs table: embedding training cost against graph size."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "embedding_scale")
    rows = []
    for r in data["rows"]:
        base = r["pyg_transe"]
        rows.append([
            f"{r['edges']:,} edges, {r['nodes']:,} nodes", f"{r['seconds_per_epoch']:.2f}",
            f"{r['cpu_seconds_per_epoch']:.2f}",
            f"{r['steps_per_epoch']}", f"{r['peak_rss_mb']:,.0f}", f"{base['seconds_per_epoch']:.2f}",
            f"{r['seconds_per_epoch'] / base['seconds_per_epoch']:.2f}",
        ])  # fmt: skip
    measured = {r["edges"] // 1000 for r in data["rows"]}
    missing = [
        e for e in data.get("planned_edges", []) if e // 1000 not in measured and (e - 100) // 1000 not in measured
    ]
    target = data["target"]
    verdict = "met" if target["met_wall"] else ("met in CPU time only" if target["met_cpu"] else "**missed**")
    header = ["generated IKG", "s/epoch (wall)", "s/epoch (CPU)", "steps/epoch", "peak RSS (MB)",
              "PyG TransE s/epoch (wall)", "ours / PyG TransE"]  # fmt: skip
    return (
        table(header, rows)
        + f"\nTarget ≤ {target['seconds_per_epoch_at_100k']:.0f} s per epoch at 100k edges: {verdict}. "
        + (f"Not measured in the time available: {', '.join(f'{e:,}' for e in missing)} edges. " if missing else "")
        + f"{data.get('threads', 1)} torch thread(s) on 2 cores; an epoch above "
        + "`batch_size` edges takes several steps, each encoding the whole graph, hence the jump to 1M. "
        + "Curve in [bench/results/embedding_scale.png](../bench/results/embedding_scale.png). "
        + f"Reproduce: `.venv/bin/python {data['command'].removeprefix('python ').strip()}`\n"
    )
