"""Which text encoder serves semantic search better: hashed n-grams or packaged MiniLM.

The same encoder + TransE model (Eq. 1-2) is trained on the seed IKG (``schema/seed``, 10% of
the edges held out, the split of ``bench_embedding_quality``) once per text encoder of
``EmbeddingConfig.text_encoder``, with every other field, the seed and the split equal.
Each model then answers the bare-text queries of ``bench/data/semantic_queries.yaml`` the
way ``POST /v1/query/semantic`` with a text source and no relation does
(*Find_maxprob_task*, Eq. 3): the text is embedded inductively as a new node of the
query's label with no neighbours (``embed_text`` -> ``encode_subgraph``), and the nodes of
that label are ranked by cosine to it. Reported per encoder: MRR and Hits@1/3 of the
intended node (realistic ties), per query kind, on three features: the trained embedding,
the text block alone (no encoder) and their fusion (``search_ranks``);
link-prediction MRR on the held-out edges; training time (features included) and
feature-encoding time of the graph and per 1k texts.

MiniLM needs the ``bench`` dependency group (``uv sync --group bench``); its weights ship
in the wheel and load offline.

    .venv/bin/python bench/bench_embedding_text_features.py   # var/bench/; --update-results: bench/results/
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from bench.bench_embedding_quality import ikg_split, load_seed_ikg
from bench.helpers import REPO_ROOT
from services.core.results import add_output_options, measured_args, output_path
from services.embedding.config import EmbeddingConfig
from services.embedding.evaluate import filtered_ranks, realistic_rank, summarise, translation_scorers
from services.embedding.features import TEXT_ENCODERS, minilm_dim
from services.embedding.store import NodeRow
from services.embedding.train import GraphData, TrainedEmbedding, encode_subgraph, train

QUERIES = REPO_ROOT / "bench" / "data" / "semantic_queries.yaml"
SEARCH_METRICS = ("mrr", "hits_at_1", "hits_at_3")
SEARCH_FEATURES = {"embedding": "search", "text": "search_text_block_only", "fusion": "search_fusion"}
"""The features a bare-text query is ranked on -> its section of the results."""


def load_queries(path: Path) -> list[dict[str, str]]:
    queries: list[dict[str, str]] = yaml.safe_load(path.read_text(encoding="utf-8"))["queries"]
    return queries


def vocabulary() -> list[str]:
    from services.ontology import get_ontology

    return [label for label in get_ontology().labels if label != "EmbeddingModel"]


def query_vector(trained: TrainedEmbedding, text: str, label: str) -> np.ndarray:
    """The service's text source: a new node ``{name: text}`` of ``label``, no neighbours."""
    row = NodeRow("", label, {"name": text})
    vectors = encode_subgraph(
        trained, labels=[label], texts=[row.text], numerics=[row.numeric], node_ids=[None], edges=[]
    )
    return np.asarray(vectors[0])


def cosine_rank(vector: np.ndarray, candidates: np.ndarray, true_row: int) -> float:
    """Realistic rank of candidate ``true_row`` by cosine to ``vector`` (Eq. 3)."""
    norms = np.linalg.norm(candidates, axis=1) * max(float(np.linalg.norm(vector)), 1e-12)
    return realistic_rank(candidates @ vector / np.where(norms > 0, norms, 1.0), true_row)


def search_ranks(
    trained: TrainedEmbedding, data: GraphData, queries: Sequence[dict[str, str]], features: str
) -> list[float]:
    """Rank of each query's node among the nodes of its label by cosine (Eq. 3) on
    ``features``: ``"embedding"``, the trained embeddings (the query embedded inductively);
    ``"text"``, the text block alone (no encoder); ``"fusion"``, the mean of the two
    cosines (both vectors unit-normalised and concatenated, equal weight, untuned)."""
    node_block = trained.features.encode_texts(data.texts)
    row_of = {node_id: i for i, node_id in enumerate(data.node_ids)}
    ranks = []
    for query in queries:
        rows = [i for i, label in enumerate(data.labels) if label == query["label"]]
        true_row = rows.index(row_of[query["id"]])
        learned = unit(query_vector(trained, query["text"], query["label"])), unit(trained.embeddings[rows])
        text = trained.features.encode_texts([NodeRow("", query["label"], {"name": query["text"]}).text])[0]
        lexical = unit(text), unit(node_block[rows])
        vector, candidates = {
            "embedding": learned,
            "text": lexical,
            "fusion": (np.concatenate([learned[0], lexical[0]]), np.concatenate([learned[1], lexical[1]], axis=1)),
        }[features]
        ranks.append(cosine_rank(vector, candidates, true_row))
    return ranks


def unit(vectors: np.ndarray) -> np.ndarray:
    norms = np.linalg.norm(vectors, axis=-1, keepdims=True)
    return np.asarray(vectors / np.where(norms > 0, norms, 1.0))


def by_kind(ranks: Sequence[float], queries: Sequence[dict[str, str]]) -> dict[str, Any]:
    out: dict[str, Any] = {"all": summarise(ranks)}
    for kind in sorted({q["kind"] for q in queries}):
        out[kind] = summarise([r for r, q in zip(ranks, queries, strict=True) if q["kind"] == kind])
    return out


def link_prediction(trained: TrainedEmbedding, test: np.ndarray, known: np.ndarray) -> dict[str, float]:
    ent = torch.as_tensor(trained.embeddings)
    rel = torch.as_tensor(trained.relation_vectors)
    tails, heads = translation_scorers(ent, rel, trained.config.p_norm)
    return summarise(filtered_ranks(tails, heads, test, known))


def feature_seconds_per_1k(trained: TrainedEmbedding, texts: Sequence[str], count: int = 1000) -> float:
    """Wall seconds to encode ``count`` node texts (the graph's, cycled) with the model's
    encoder, model already loaded (hashed: token hashes cached, as in a serving process)."""
    batch = [texts[i % len(texts)] for i in range(count)]
    started = time.perf_counter()
    trained.features.encode_texts(batch)
    return (time.perf_counter() - started) * 1000.0 / count


def run_encoder(
    data: GraphData, test: np.ndarray, known: np.ndarray, queries: Sequence[dict[str, str]], config: EmbeddingConfig
) -> dict[str, Any]:
    trained = train(data, config, label_vocabulary=vocabulary())
    started = time.perf_counter()
    trained.features.transform(data.labels, data.texts, data.numerics)
    graph_feature_seconds = time.perf_counter() - started
    return {
        **{
            section: by_kind(search_ranks(trained, data, queries, f), queries) for f, section in SEARCH_FEATURES.items()
        },
        "link_prediction": link_prediction(trained, test, known),
        "train_seconds": trained.train_seconds,
        "graph_feature_seconds": graph_feature_seconds,
        "train_cpu_seconds": float(sum(trained.epoch_cpu_seconds)),
        "feature_seconds_per_1k_texts": feature_seconds_per_1k(trained, data.texts),
        "feature_dim": trained.features.dim,
        "text_model": trained.features.text_model,
    }


def mean_sd(values: Sequence[float]) -> dict[str, float]:
    array = np.asarray(values, dtype=np.float64)
    return {"mean": float(array.mean()), "sd": float(array.std())}


def aggregate(runs: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Mean and sd over seeds of the headline figures."""
    out: dict[str, Any] = {}
    for section in SEARCH_FEATURES.values():
        out[section] = {
            kind: {m: mean_sd([r[section][kind][m] for r in runs]) for m in SEARCH_METRICS} for kind in runs[0][section]
        }
    out["link_prediction"] = {m: mean_sd([r["link_prediction"][m] for r in runs]) for m in SEARCH_METRICS}
    for key in ("train_seconds", "train_cpu_seconds", "graph_feature_seconds", "feature_seconds_per_1k_texts"):
        out[key] = mean_sd([r[key] for r in runs])
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--epochs", type=int, default=EmbeddingConfig().epochs)
    parser.add_argument("--encoders", nargs="+", choices=TEXT_ENCODERS, default=list(TEXT_ENCODERS))
    parser.add_argument("--queries", type=Path, default=QUERIES)
    add_output_options(parser, "embedding_text_features", flag="--out")
    args = parser.parse_args(argv)
    args.out = output_path(args, "embedding_text_features")
    torch.set_num_threads(1)
    queries = load_queries(args.queries)
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    if "minilm" in args.encoders:
        minilm_dim()  # loads the packaged model once, so no run's train time includes it
    model_load_seconds = time.perf_counter() - started
    runs: dict[str, list[dict[str, Any]]] = {encoder: [] for encoder in args.encoders}
    configs: dict[str, dict[str, Any]] = {}
    graph = load_seed_ikg()
    for seed in args.seeds:
        data, test, known = ikg_split(graph, seed)
        for encoder in args.encoders:
            config = EmbeddingConfig(seed=seed, epochs=args.epochs, text_encoder=encoder)
            configs[encoder] = {**{k: v for k, v in config.to_dict().items() if k != "seed"}, "seeds": args.seeds}
            runs[encoder].append(run_encoder(data, test, known, queries, config))
            figures = runs[encoder][-1]
            print(
                f"seed {seed} {encoder}: search MRR {figures['search']['all']['mrr']:.3f}, "
                f"link MRR {figures['link_prediction']['mrr']:.3f}, train {figures['train_seconds']:.1f} s",
                flush=True,
            )
    payload = {
        "benchmark": "embedding_text_features",
        "command": "python bench/bench_embedding_text_features.py "
        + " ".join(measured_args(list(argv or sys.argv[1:]))),
        "configs": configs,
        "dataset": {
            "name": "ikg_seed",
            "n_nodes": graph.num_nodes,
            "n_relations": len(graph.relations),
            "n_train": int(data.triples.shape[0]),
            "n_test": int(test.shape[0]),
        },
        "queries": {
            "file": str(args.queries.resolve().relative_to(REPO_ROOT)),
            "sha256": hashlib.sha256(args.queries.read_bytes()).hexdigest(),
            "n": len(queries),
            "by_kind": {k: sum(q["kind"] == k for q in queries) for k in sorted({q["kind"] for q in queries})},
            "by_label": {k: sum(q["label"] == k for q in queries) for k in sorted({q["label"] for q in queries})},
        },
        "search": "text source, no relation (Find_maxprob_task, Eq. 3): query embedded inductively as a new "
        "node of the query's label without neighbours; rank of the intended node among the trained embeddings "
        "of that label by cosine, realistic ties",
        "link_prediction": "held-out edges, filtered, both directions, realistic ties",
        "machine": {
            "python": platform.python_version(),
            "torch": torch.__version__,
            "threads": 1,
            "load_average_start": load_before,
            "load_average_end": os.getloadavg()[0],
        },
        "minilm_load_seconds": model_load_seconds if "minilm" in args.encoders else None,
        "encoders": {encoder: {**aggregate(r), "runs": r} for encoder, r in runs.items()},
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
