"""Docs table: entity/relation/attribute P/R/F1 on both corpus halves, resolution accuracy."""

from __future__ import annotations

from pathlib import Path

try:  # run as bench/readme_tables.py (bench/ on sys.path) or imported from the repo root
    from tables.common import load, table
except ImportError:
    from bench.tables.common import load, table


def render(results_dir: Path) -> str:
    data = load(results_dir, "extraction_eval")
    rows = []
    for half, figures in data["halves"].items():
        name = "development (rules written from it)" if half == "dev" else "held-out (never used for the rules)"
        for part in ("entities", "relations", "attributes"):
            s = figures[part]
            rows.append(
                [
                    f"{name}, {figures['documents']} docs",
                    part,
                    f"{s['precision']:.3f}",
                    f"{s['recall']:.3f}",
                    f"{s['f1']:.3f}",
                    f"{s['tp']} / {s['fp']} / {s['fn']}",
                ]
            )
    out = table(["Corpus half", "Items", "Precision", "Recall", "F1", "TP / FP / FN"], rows)
    res = data["resolution"]
    out += (
        f"\nEntity resolution on {res['variants']} gold name variants (against the seed graph, merge threshold "
        f"{res['merge_threshold']}): accuracy **{res['accuracy']:.3f}** ({res['correct']}/{res['variants']}).\n"
    )
    if res["errors"]:
        out += "Misses: " + "; ".join(f"`{e}`" for e in res["errors"]) + ".\n"
    out += f"\nPipeline: `{data['pipeline']}`. Reproduce: `.venv/bin/ikg extract eval` (add `--show-errors`).\n"
    return out
