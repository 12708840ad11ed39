"""Training cost of GCN + TransE against graph size: seconds per epoch and peak memory
at 10k, 100k and 1M edges of generated IKGs (robot cells of 50 nodes and 150 edges,
``bench_ingest_throughput``'s deterministic generator), default config, torch threads
from ``--threads`` (default: the ``embedding_torch_threads`` setting; the target is on
2 cores, so the documented row runs ``--threads 2``).

Each size runs in its own process, so its peak resident memory (ru_maxrss) is its own.

    .venv/bin/python bench/bench_embedding_scale.py --threads 2   # var/bench/embedding_scale.json + .png
    (--update-results: bench/results/, which the docs read)
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from services.core.results import add_update_option, measured_args, results_dir
from services.core.settings import get_settings

EDGES_PER_CELL = 150
TARGET_S_PER_EPOCH_AT_100K = 1.0


def measure(edges: int, epochs: int, threads: int, overrides: dict[str, Any]) -> dict[str, Any]:
    from dataclasses import replace

    import numpy as np
    import torch

    from bench.bench_embedding_quality import load_generated_ikg
    from services.embedding.config import EmbeddingConfig
    from services.embedding.train import train

    torch.set_num_threads(threads)
    t0 = time.perf_counter()
    data = load_generated_ikg(max(1, edges // EDGES_PER_CELL))
    generate_s = time.perf_counter() - t0
    config = replace(EmbeddingConfig(epochs=epochs), **overrides)
    trained = train(data, config)
    per_epoch = trained.epoch_seconds
    baseline = pyg_transe_epoch(data)
    return {
        "epoch_cpu_seconds": trained.epoch_cpu_seconds,
        "cpu_seconds_per_epoch": float(np.median(trained.epoch_cpu_seconds)),
        "pyg_transe": baseline,
        "edges": int(data.triples.shape[0]),
        "nodes": data.num_nodes,
        "epochs": epochs,
        "seconds_per_epoch": float(np.median(per_epoch)),
        "epoch_seconds": per_epoch,
        "steps_per_epoch": -(-data.triples.shape[0] // config.batch_size),
        "setup_seconds": trained.train_seconds - sum(per_epoch),
        "generate_seconds": generate_s,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "config_overrides": overrides,
    }


def pyg_transe_epoch(data: Any, batch_size: int = 1000) -> dict[str, float]:
    """One epoch of PyG's plain TransE on the same graph (the same-run baseline)."""
    import torch
    from torch_geometric.nn.kge import TransE

    triples = torch.as_tensor(data.triples)
    model = TransE(data.num_nodes, len(data.relations), hidden_channels=64)
    loader = model.loader(
        head_index=triples[:, 0], rel_type=triples[:, 1], tail_index=triples[:, 2], batch_size=batch_size, shuffle=True
    )
    optimiser = torch.optim.Adam(model.parameters(), lr=0.01)
    wall, cpu = time.perf_counter(), time.process_time()
    for h, r, t in loader:
        optimiser.zero_grad()
        model.loss(h, r, t).backward()
        optimiser.step()
    return {"seconds_per_epoch": time.perf_counter() - wall, "cpu_seconds_per_epoch": time.process_time() - cpu}


def plot(rows: list[dict[str, Any]], path: Path, threads: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    x = [r["edges"] for r in rows]
    ax[0].loglog(x, [r["seconds_per_epoch"] for r in rows], "o-", label="GCN + TransE, wall")
    ax[0].loglog(x, [r["cpu_seconds_per_epoch"] for r in rows], "o:", label="GCN + TransE, CPU")
    ax[0].loglog(x, [r["pyg_transe"]["seconds_per_epoch"] for r in rows], "x--", label="PyG TransE, wall")
    ax[0].axhline(TARGET_S_PER_EPOCH_AT_100K, color="grey", ls="--", lw=1, label="1 s target (at 100k)")
    ax[0].set_xlabel("edges")
    ax[0].set_ylabel(f"seconds per epoch ({threads} torch threads)")
    ax[0].legend()
    ax[1].loglog(x, [r["peak_rss_mb"] for r in rows], "s-", color="C1")
    ax[1].set_xlabel("edges")
    ax[1].set_ylabel("peak resident memory (MB)")
    fig.suptitle("Embedding training cost vs graph size (generated IKG)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def write(
    rows: list[dict[str, Any]], argv: Sequence[str] | None, planned: list[int], threads: int, out_dir: Path
) -> None:
    """Results so far (written after every size, so a long 1M run cannot lose the others)."""
    at_100k = next((r for r in rows if abs(r["edges"] - 100_000) < 1000), None)
    payload = {
        "benchmark": "embedding_scale",
        "command": "python bench/bench_embedding_scale.py " + " ".join(measured_args(list(argv or sys.argv[1:]))),
        "threads": threads,
        "rows": rows,
        "planned_edges": planned,
        "target": {
            "seconds_per_epoch_at_100k": TARGET_S_PER_EPOCH_AT_100K,
            "met_wall": bool(at_100k and at_100k["seconds_per_epoch"] <= TARGET_S_PER_EPOCH_AT_100K),
            "met_cpu": bool(at_100k and at_100k["cpu_seconds_per_epoch"] <= TARGET_S_PER_EPOCH_AT_100K),
        },
    }
    out_dir.mkdir(parents=True, exist_ok=True)
    path, png = out_dir / "embedding_scale.json", out_dir / "embedding_scale.png"
    path.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    plot(rows, png, threads)
    print(f"wrote {path} and {png}", flush=True)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--edges", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--epochs", type=int, default=3, help="Epochs timed per size (the median is reported).")
    parser.add_argument("--threads", type=int, default=get_settings().embedding_torch_threads, help="torch threads.")
    parser.add_argument(
        "--config",
        type=json.loads,
        default={},
        help='EmbeddingConfig fields over the defaults, as JSON, e.g. \'{"encoder": "compgcn"}\'.',
    )
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)
    add_update_option(parser)
    args = parser.parse_args(argv)
    if args.one is not None:
        print(json.dumps(measure(args.one, args.epochs, args.threads, args.config)))
        return 0
    rows = []
    for edges in args.edges:
        epochs = args.epochs if edges < 1_000_000 else 1
        out = subprocess.run(
            [
                *(sys.executable, __file__, "--one", str(edges), "--epochs", str(epochs)),
                *("--threads", str(args.threads), "--config", json.dumps(args.config)),
            ],
            check=True,
            capture_output=True,
            text=True,
        )
        rows.append(json.loads(out.stdout.strip().splitlines()[-1]))
        r = rows[-1]
        print(
            f"{r['edges']} edges: {r['seconds_per_epoch']:.2f} s/epoch wall, {r['cpu_seconds_per_epoch']:.2f} CPU, "
            f"{r['peak_rss_mb']:.0f} MB",
            flush=True,
        )
        write(rows, argv, args.edges, args.threads, results_dir(update_results=args.update_results))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
