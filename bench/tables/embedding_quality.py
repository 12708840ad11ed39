"""Docs table: link prediction of GCN + TransE against PyG's TransE on the same splits."""

from __future__ import annotations

from pathlib import Path

from bench.tables.common import load, table

NAMES = {
    "nations": "Nations (pykeen's files)",
    "ikg_seed": "seed IKG, 10% edges held out",
    "ikg_generated": "generated IKG, 10% edges held out",
}


def _cell(result: dict) -> str:  # type: ignore[type-arg]
    return (
        f"{result['mrr']:.3f} ± {result['mrr_std']:.3f} | {result['hits_at_1']:.3f} | "
        f"{result['hits_at_3']:.3f} | {result['hits_at_10']:.3f}"
    )


def render(results_dir: Path) -> str:
    data = load(results_dir, "embedding_quality")
    rows = []
    for name, d in data["datasets"].items():
        size = f"{d['n_nodes']:,} nodes, {d['n_relations']} relations, {d['n_train']:,} train / {d['n_test']:,} test"
        ours, base = d["gcn_transe"], d["pyg_transe"]
        verdict = "≥ baseline" if ours["mrr"] >= base["mrr"] else "**below baseline**"
        for model, result in (("GCN + TransE (ours)", ours), ("PyG `TransE` baseline", base)):
            rows.append([NAMES.get(name, name) + f" ({size})", model, *_cell(result).split(" | "),
                         f"{result['steps']}", verdict if result is ours else ""])  # fmt: skip
    cfg = data["config"]
    header = ["dataset", "model", "MRR (mean ± sd)", "Hits@1", "Hits@3", "Hits@10", "steps", "MRR vs baseline"]
    return (
        table(header, rows)
        + f"\n{data['metric']}; seeds {cfg['seeds']}, dim {cfg['dim']}, {cfg['epochs']} epochs for both models. "
        + f"Reproduce: `.venv/bin/python {data['command'].removeprefix('python ').strip()}` "
        + "(after `uv sync --group bench`, which installs the package that ships Nations).\n"
    )
