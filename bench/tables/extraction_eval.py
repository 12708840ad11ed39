"""Docs table: entity/relation/attribute P/R/F1 on every corpus set, attribute accuracy, resolution accuracy."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table

SET_NAMES = {
    "dev": "development (rules written from it)",
    "heldout": "held-out (never used for the rules)",
    "open_vocab_dev": "open-vocabulary development (tuned on)",
    "open_vocab": "open vocabulary (frozen before its rules)",
}


def render(results_dir: Path) -> str:
    data = load(results_dir, "extraction_eval")
    rows = []
    runs = [("term list", data["halves"])]
    if data.get("open_vocabulary"):
        runs.append(("term list + open vocabulary", data["open_vocabulary"]["halves"]))
    for pipeline, half, figures in ((p, h, f) for p, halves in runs for h, f in halves.items()):
        name = f"{SET_NAMES.get(half, half)}; {pipeline}"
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
    out = table(["Corpus set", "Items", "Precision", "Recall", "F1", "TP / FP / FN"], rows)
    out += (
        "\nAttribute accuracy (gold attributes with entity, property and value right): "
        + ", ".join(
            f"{SET_NAMES.get(half, half).split(' (')[0]} **{figures['attribute_accuracy']:.3f}**"
            for half, figures in data["halves"].items()
        )
        + ".\n"
    )
    if data.get("open_vocabulary"):
        ov = data["open_vocabulary"]
        out += "With open vocabulary: " + ", ".join(
            f"{SET_NAMES.get(half, half).split(' (')[0]} **{figures['attribute_accuracy']:.3f}**"
            for half, figures in ov["halves"].items()
        )
        out += f" (`{ov['extractor']}`, accept similarity {ov['accept_similarity']}).\n"
    res = data["resolution"]
    out += (
        f"\nEntity resolution on {res['variants']} gold name variants (against the seed graph, merge threshold "
        f"{res['merge_threshold']}): accuracy **{res['accuracy']:.3f}** ({res['correct']}/{res['variants']}).\n"
    )
    if res["errors"]:
        out += "Misses: " + "; ".join(f"`{e}`" for e in res["errors"]) + ".\n"
    out += f"\nPipeline: `{data['pipeline']}`. Reproduce: `.venv/bin/ikg extract eval` (add `--show-errors`).\n"
    return out
