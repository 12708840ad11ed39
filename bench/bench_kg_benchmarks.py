"""Link prediction on the three small KG benchmarks PyKEEN ships in its wheel (Nations,
Kinships, UMLS): our encoder + TransE head against PyKEEN's TransE and RotatE, on the same
split in the same run, ranked by the same metric code.

* ``ours``: ``ikg embed eval --train --valid --test`` with the relation-aware encoder
  (``OURS["ours"]`` over :class:`EmbeddingConfig`'s defaults: TransE's margin ranking
  over one corruption per triple and the L1 distance), one configuration for every
  dataset;
* ``ours_gcn``: the same with ``encoder=gcn``, Eq. 1 as written (relation-blind), the
  ablation of the relation-aware layer;
* ``pykeen_transe`` / ``pykeen_rotate``: PyKEEN's ``pipeline`` with its defaults
  (sLCWA, margin ranking or its model's default loss, Adam), 128-d, 200 epochs, on the
  dataset's own factories.

Every model is ranked by :func:`services.embedding.evaluate.filtered_ranks` (filtered by
train + valid + test, both directions, realistic ties); PyKEEN's own test MRR is kept
beside it as a cross-check of the metric. The files are read from the installed wheel
(``uv sync --group bench``), so nothing is downloaded.

    .venv/bin/python bench/bench_kg_benchmarks.py   # var/bench/; --update-results: bench/results/
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import replace
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np
import torch

from services.core.results import add_output_options, measured_args, output_path
from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import filtered_ranks, summarise
from services.embedding.triples import evaluate_triple_files, index_triples, read_triples

DATASETS = {"nations": "Nations", "kinships": "Kinships", "umls": "UMLS"}
"""Folder of the wheel's files -> PyKEEN dataset class."""
BASELINES = {"pykeen_transe": "TransE", "pykeen_rotate": "RotatE"}
OURS: dict[str, dict[str, Any]] = {
    "ours": {"encoder": "compgcn", "loss": "margin", "negatives": 1, "p_norm": 1.0},
    "ours_gcn": {"encoder": "gcn", "loss": "margin", "negatives": 1, "p_norm": 1.0},
}
"""Our configurations: the fields set over :class:`EmbeddingConfig`'s defaults."""
BASELINE_DIM = 128
BASELINE_EPOCHS = 200
SPLITS = ("train", "valid", "test")


def dataset_dir(name: str) -> Path:
    spec = importlib.util.find_spec("pykeen")  # locates the package without importing it
    if spec is None or spec.origin is None:
        raise SystemExit("the benchmark files come with pykeen: run `uv sync --group bench` first")
    return Path(spec.origin).parent / "datasets" / name


def run_ours(name: str, config: EmbeddingConfig) -> dict[str, Any]:
    """What ``ikg embed eval`` reports for the dataset's files."""
    folder = dataset_dir(name)
    started = time.process_time()
    train, valid, test = (folder / f"{split}.txt" for split in SPLITS)
    result = evaluate_triple_files(train, valid, test, config)
    return {
        **{k: result[k] for k in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10", "train_seconds")},
        "cpu_seconds": time.process_time() - started,
        "seconds_per_epoch": result["train_seconds"] / config.epochs,
    }


def pykeen_scorers(
    model: Any, factory: Any, entities: Sequence[str], relations: Sequence[str]
) -> tuple[Callable[[torch.Tensor, torch.Tensor], torch.Tensor], Callable[[torch.Tensor, torch.Tensor], torch.Tensor]]:
    """Score functions in our index space (sorted names) over a PyKEEN model's ids."""
    ent = torch.tensor([factory.entity_to_id[e] for e in entities])
    rel = torch.tensor([factory.relation_to_id[r] for r in relations])

    def tails(h: torch.Tensor, r: torch.Tensor) -> torch.Tensor:
        scores: torch.Tensor = model.score_t(torch.stack([ent[h], rel[r]], dim=1))[:, ent]
        return scores.detach()

    def heads(t: torch.Tensor, r: torch.Tensor) -> torch.Tensor:
        scores: torch.Tensor = model.score_h(torch.stack([rel[r], ent[t]], dim=1))[:, ent]
        return scores.detach()

    return tails, heads


def run_pykeen(name: str, model_name: str, seed: int) -> dict[str, Any]:
    import pykeen.datasets
    from pykeen.pipeline import pipeline

    dataset = getattr(pykeen.datasets, DATASETS[name])()
    started = time.process_time()
    result = pipeline(
        dataset=dataset,
        model=model_name,
        model_kwargs={"embedding_dim": BASELINE_DIM},
        training_kwargs={"num_epochs": BASELINE_EPOCHS, "use_tqdm": False},
        evaluation_kwargs={"use_tqdm": False},
        random_seed=seed,
        device="cpu",
    )
    cpu_seconds = time.process_time() - started
    folder = dataset_dir(name)
    entities, relations, (train_t, valid_t, test_t) = index_triples([read_triples(folder / f"{s}.txt") for s in SPLITS])
    model = result.model.eval()
    tails, heads = pykeen_scorers(model, dataset.training, entities, relations)
    with torch.no_grad():
        metrics = summarise(filtered_ranks(tails, heads, test_t, np.concatenate([train_t, valid_t, test_t])))
    own = result.metric_results.to_flat_dict()
    return {
        **{k: metrics[k] for k in ("mrr", "hits_at_1", "hits_at_3", "hits_at_10")},
        "pykeen_reported_mrr": float(own["both.realistic.inverse_harmonic_mean_rank"]),
        "train_seconds": float(result.train_seconds),
        "cpu_seconds": cpu_seconds,
        "seconds_per_epoch": float(result.train_seconds) / BASELINE_EPOCHS,
    }


def aggregate(runs: list[dict[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {"runs": runs}
    for key in runs[0]:
        if key == "seed":
            continue
        values = np.array([r[key] for r in runs], dtype=np.float64)
        out[key] = float(values.mean())
        out[f"{key}_std"] = float(values.std())
    return out


def run_cell(name: str, model: str, seed: int) -> dict[str, Any]:
    """One (dataset, model, seed) cell, in a worker process of its own."""
    torch.set_num_threads(1)
    if model in OURS:
        return run_ours(name, replace(EmbeddingConfig(), seed=seed, **OURS[model]))
    return run_pykeen(name, BASELINES[model], seed)


def dataset_sizes(name: str) -> dict[str, int]:
    folder = dataset_dir(name)
    splits = [read_triples(folder / f"{split}.txt") for split in SPLITS]
    entities, relations, _ = index_triples(splits)
    sizes = {f"n_{split}": len(rows) for split, rows in zip(SPLITS, splits, strict=True)}
    return {"n_entities": len(entities), "n_relations": len(relations), **sizes}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    parser.add_argument("--datasets", nargs="+", choices=sorted(DATASETS), default=list(DATASETS))
    parser.add_argument("--models", nargs="+", choices=[*OURS, *BASELINES], default=[*OURS, *BASELINES])
    parser.add_argument("--jobs", type=int, default=1, help="Cells run in this many processes (1 torch thread each).")
    add_output_options(parser, "embedding_benchmarks")
    args = parser.parse_args(argv)
    out = output_path(args, "embedding_benchmarks")
    cells = [(name, model, seed) for model in args.models for name in args.datasets for seed in args.seeds]
    runs: dict[tuple[str, str], list[dict[str, Any]]] = {}
    with ProcessPoolExecutor(max_workers=max(1, args.jobs), mp_context=get_context("spawn")) as pool:
        futures = {pool.submit(run_cell, *cell): cell for cell in cells}
        for future in as_completed(futures):
            name, model, seed = futures[future]
            runs.setdefault((name, model), []).append({"seed": seed, **future.result()})
            print(f"{name} {model} seed {seed}: MRR {runs[(name, model)][-1]['mrr']:.3f}", flush=True)
            write(out, collect(runs, args), args, argv)
    return 0


def collect(runs: dict[tuple[str, str], list[dict[str, Any]]], args: argparse.Namespace) -> dict[str, Any]:
    """The finished cells by dataset and model (so a slow cell cannot lose the others)."""
    results: dict[str, Any] = {}
    for name in args.datasets:
        finished = [m for m in args.models if (name, m) in runs]
        done = {m: aggregate(sorted(runs[(name, m)], key=lambda r: r["seed"])) for m in finished}
        if done:
            results[name] = {**dataset_sizes(name), "models": done}
    return results


def write(out: Path, results: dict[str, Any], args: argparse.Namespace, argv: Sequence[str] | None) -> None:
    """The results so far (after every dataset, so a slow one cannot lose the others)."""
    payload = {
        "benchmark": "embedding_benchmarks",
        "command": " ".join(["python bench/bench_kg_benchmarks.py", *measured_args(list(argv or sys.argv[1:]))]),
        "config": EmbeddingConfig().to_dict(),
        "ours": OURS,
        "seeds": args.seeds,
        "baselines": {
            "library": "pykeen " + _version("pykeen"),
            "models": BASELINES,
            "embedding_dim": BASELINE_DIM,
            "epochs": BASELINE_EPOCHS,
            "other": "pykeen.pipeline defaults (sLCWA, the model's default loss, Adam)",
        },
        "metric": "filtered by train + valid + test, both directions, realistic tie rank; mean over seeds",
        "machine": {
            "python": platform.python_version(),
            "torch": torch.__version__,
            "threads": 1,
            "jobs": args.jobs,
            "load_average": os.getloadavg(),
        },
        "datasets": results,
    }
    out.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {out}", flush=True)


def _version(package: str) -> str:
    from importlib.metadata import version

    return version(package)


if __name__ == "__main__":
    raise SystemExit(main())
