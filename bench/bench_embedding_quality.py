"""Link-prediction quality: GCN + TransE (ours) against PyG's plain TransE baseline.

Both are trained on the same split in the same run, at the same dimension and epoch
budget, and ranked by the same metric code (filtered, both directions, realistic ties).
Datasets:

* ``nations``: the standard Nations benchmark (14 countries, 55 relations) as shipped
  in the ``pykeen`` wheel (``uv sync --group bench``); read from its files, no download;
* ``ikg_seed``: the paper's seed IKG (``schema/seed``), 10% of the edges held out;
* ``ikg_generated``: a generated IKG of robot cells (``bench_ingest_throughput``'s
  deterministic generator), 10% held out.

    .venv/bin/python bench/bench_embedding_quality.py   # var/bench/; --update-results: bench/results/
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import platform
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F

from services.core.results import add_output_options, output_path
from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import filtered_ranks, summarise, translation_scorers
from services.embedding.lifecycle import holdout_split
from services.embedding.store import NodeRow, graph_from_rows
from services.embedding.train import GraphData, train
from services.embedding.triples import graph_from_triples, index_triples, read_triples


def nations_dir() -> Path:
    spec = importlib.util.find_spec("pykeen")  # locates the package without importing it
    if spec is None or spec.origin is None:
        raise SystemExit("the Nations files come with pykeen: run `uv sync --group bench` first")
    return Path(spec.origin).parent / "datasets" / "nations"


def load_nations() -> tuple[GraphData, np.ndarray, np.ndarray]:
    folder = nations_dir()
    splits = [read_triples(folder / f"{name}.txt") for name in ("train", "valid", "test")]
    entities, relations, (train_t, valid_t, test_t) = index_triples(splits)
    known = np.concatenate([train_t, valid_t, test_t])
    return graph_from_triples(entities, relations, train_t), test_t, known


def ikg_graph(nodes: Sequence[dict[str, Any]], edges: Sequence[dict[str, Any]]) -> GraphData:
    rows = [NodeRow(n["id"], n["label"], dict(n.get("properties") or {})) for n in nodes]
    return graph_from_rows(rows, [(e["source"], e["type"], e["target"]) for e in edges])


def load_seed_ikg() -> GraphData:
    from services.cli.graph_commands import default_seed_files
    from services.seed.loader import read_batch

    nodes: dict[str, dict[str, Any]] = {}
    edges: list[dict[str, Any]] = []
    for path in default_seed_files():
        batch = read_batch(path)
        for n in batch.nodes:
            nodes[n.id] = {
                "id": n.id,
                "label": n.label,
                "properties": {**nodes.get(n.id, {}).get("properties", {}), **n.properties},
            }
        edges.extend({"source": e.source, "type": e.type, "target": e.target} for e in batch.edges)
    unique = sorted({(e["source"], e["type"], e["target"]) for e in edges})
    return ikg_graph(
        sorted(nodes.values(), key=lambda n: n["id"]), [{"source": s, "type": r, "target": t} for s, r, t in unique]
    )


def load_generated_ikg(cells: int) -> GraphData:
    from bench.bench_ingest_throughput import generate_graph

    graph = generate_graph(cells=cells)
    return ikg_graph([n for c in graph for n in c.nodes], [e for c in graph for e in c.edges])


def ikg_split(data: GraphData, seed: int) -> tuple[GraphData, np.ndarray, np.ndarray]:
    train_t, test_t = holdout_split(data, 0.1, seed)
    return data.with_triples(train_t), test_t, data.triples


def run_ours(data: GraphData, test: np.ndarray, known: np.ndarray, config: EmbeddingConfig) -> dict[str, Any]:
    from services.ontology import get_ontology

    vocabulary = [label for label in get_ontology().labels if label != "EmbeddingModel"]
    trained = train(data, config, label_vocabulary=vocabulary)
    ent = torch.as_tensor(trained.embeddings)
    rel = torch.as_tensor(trained.relation_vectors)
    tails, heads = translation_scorers(ent, rel, config.p_norm)
    metrics = summarise(filtered_ranks(tails, heads, test, known))
    steps = -(-data.triples.shape[0] // config.batch_size) * config.epochs
    return {**metrics, "train_seconds": trained.train_seconds, "steps": steps}


def run_pyg_transe(
    data: GraphData, test: np.ndarray, known: np.ndarray, *, dim: int, epochs: int, seed: int, batch_size: int
) -> dict[str, Any]:
    """PyG's ``torch_geometric.nn.kge.TransE`` with its own loss, sampling and loader
    (margin 1, L1 distance, Adam lr 0.01, as in PyG's TransE example)."""
    from torch_geometric.nn.kge import TransE

    torch.manual_seed(seed)
    triples = torch.as_tensor(data.triples)
    model = TransE(data.num_nodes, len(data.relations), hidden_channels=dim)
    loader = model.loader(
        head_index=triples[:, 0], rel_type=triples[:, 1], tail_index=triples[:, 2], batch_size=batch_size, shuffle=True
    )
    optimiser = torch.optim.Adam(model.parameters(), lr=0.01)
    started = time.perf_counter()
    steps = 0
    for _ in range(epochs):
        for h, r, t in loader:
            optimiser.zero_grad()
            loss = model.loss(h, r, t)
            loss.backward()
            optimiser.step()
            steps += 1
    seconds = time.perf_counter() - started
    with torch.no_grad():
        ent = F.normalize(model.node_emb.weight, p=model.p_norm, dim=-1)
        rel = model.rel_emb.weight
    tails, heads = translation_scorers(ent, rel, model.p_norm)
    return {**summarise(filtered_ranks(tails, heads, test, known)), "train_seconds": seconds, "steps": steps}


def aggregate(runs: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {"runs": runs}
    for key in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10", "train_seconds"):
        values = np.array([r[key] for r in runs])
        out[key] = float(values.mean())
        out[f"{key}_std"] = float(values.std())
    out["steps"] = runs[0]["steps"]
    return out


def write(results: dict[str, Any], args: argparse.Namespace, argv: Sequence[str] | None) -> None:
    """The results so far (after every dataset, so a slow one cannot lose the others)."""
    payload = {
        "benchmark": "embedding_quality",
        "command": "python bench/bench_embedding_quality.py " + " ".join(argv or sys.argv[1:]),
        "config": {
            **EmbeddingConfig(epochs=args.epochs, dim=args.dim, batch_size=args.batch_size).to_dict(),
            "seeds": args.seeds,
        },
        "baseline": {
            "model": "torch_geometric.nn.kge.TransE",
            "margin": 1.0,
            "p_norm": 1.0,
            "lr": 0.01,
            "batch_size": args.batch_size,
        },
        "metric": "filtered, both directions, realistic tie rank; mean over seeds",
        "machine": {"python": platform.python_version(), "torch": torch.__version__, "threads": 1},
        "datasets": results,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {args.out}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    defaults = EmbeddingConfig()
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--epochs", type=int, default=defaults.epochs)
    parser.add_argument("--dim", type=int, default=defaults.dim)
    parser.add_argument(
        "--batch-size", type=int, default=1000, help="Triples per step, both models (PyG TransE example: 1000)."
    )
    parser.add_argument("--cells", type=int, default=40, help="Robot cells of the generated IKG (150 edges each).")
    parser.add_argument("--datasets", nargs="+", default=["nations", "ikg_seed", "ikg_generated"])
    add_output_options(parser, "embedding_quality", flag="--out")
    args = parser.parse_args(argv)
    args.out = output_path(args, "embedding_quality")
    torch.set_num_threads(1)
    results: dict[str, Any] = {}
    for name in args.datasets:
        ours, base = [], []
        for seed in args.seeds:
            if name == "nations":
                data, test, known = load_nations()
            elif name == "ikg_seed":
                data, test, known = ikg_split(load_seed_ikg(), seed)
            else:
                data, test, known = ikg_split(load_generated_ikg(args.cells), seed)
            config = EmbeddingConfig(seed=seed, epochs=args.epochs, dim=args.dim, batch_size=args.batch_size)
            ours.append(run_ours(data, test, known, config))
            base.append(
                run_pyg_transe(
                    data, test, known, dim=args.dim, epochs=args.epochs, seed=seed, batch_size=args.batch_size
                )
            )
            print(
                f"{name} seed {seed}: ours MRR {ours[-1]['mrr']:.3f}  PyG TransE MRR {base[-1]['mrr']:.3f}", flush=True
            )
        results[name] = {
            "n_nodes": data.num_nodes,
            "n_relations": len(data.relations),
            "n_train": int(data.triples.shape[0]),
            "n_test": int(test.shape[0]),
            "gcn_transe": aggregate(ours),
            "pyg_transe": aggregate(base),
        }
        write(results, args, argv)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
