"""What training the embedding model adds to ``ikg seed`` (and so to ``make run``).

``ikg seed --reset --no-embed`` and ``ikg seed --reset`` run alternately as fresh
processes against the same Neo4j, ``--reps`` times each, so both pay the same imports
and the same load. Reported per variant: wall and CPU seconds (the child's user + system
time, robust to a busy machine), medians over the repetitions, and the ratio of the two.
The embedding run also reports the training line it printed.

    .venv/bin/python bench/bench_seed.py              # var/bench/seed_embedding.json; --update-results: bench/results/
    IKG_NEO4J_URI=bolt://... .venv/bin/python bench/bench_seed.py   # against a running Neo4j (wiped)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import resource
import statistics
import subprocess
import sys
import time
from typing import Any

from bench.bench_ingest_throughput import bench_neo4j, install_sigterm
from services.core.results import add_output_options, output_path
from services.core.settings import Settings
from services.embedding.config import EmbeddingConfig

IKG = [sys.executable, "-m", "services.cli.main", "seed", "--reset"]
TRAINED = re.compile(r"embedding model v\d+: trained on the graph in ([0-9.]+) s")


def run_seed(settings: Settings, *, embed: bool) -> dict[str, Any]:
    env = {
        **os.environ,
        "IKG_NEO4J_URI": settings.neo4j_uri,
        "IKG_NEO4J_PASSWORD": settings.neo4j_auth()[1],
        "IKG_VAR_DIR": str(settings.var_dir),
    }
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(
        [*IKG, "--embed" if embed else "--no-embed"], env=env, capture_output=True, text=True, check=True
    )
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    row: dict[str, Any] = {"wall_s": wall, "cpu_s": cpu}
    if embed:
        match = TRAINED.search(done.stdout)
        if match is None:
            raise RuntimeError(f"no training line in:\n{done.stdout}")
        row["training_line_s"] = float(match.group(1))
    return row


def summary(rows: list[dict[str, Any]]) -> dict[str, float]:
    return {key: statistics.median(r[key] for r in rows) for key in rows[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reps", type=int, default=3)
    add_output_options(parser, "seed_embedding")
    args = parser.parse_args()
    install_sigterm()
    plain: list[dict[str, Any]] = []
    embedded: list[dict[str, Any]] = []
    with bench_neo4j("seed") as (settings, how):
        for rep in range(args.reps):
            plain.append(run_seed(settings, embed=False))
            embedded.append(run_seed(settings, embed=True))
            print(f"[rep {rep + 1}/{args.reps}] no-embed {plain[-1]} | embed {embedded[-1]}", flush=True)
    a, b = summary(plain), summary(embedded)
    result = {
        "benchmark": "seed_embedding",
        "command": "python bench/bench_seed.py" + (f" --reps {args.reps}" if args.reps != 3 else ""),
        "neo4j": how,
        "reps": args.reps,
        "embedding_config": EmbeddingConfig().to_dict(),
        "no_embed": a,
        "embed": b,
        "added_wall_s": b["wall_s"] - a["wall_s"],
        "added_cpu_s": b["cpu_s"] - a["cpu_s"],
        "ratio_wall": b["wall_s"] / a["wall_s"],
        "ratio_cpu": b["cpu_s"] / a["cpu_s"],
        "runs": {"no_embed": plain, "embed": embedded},
        "bytecode_cached": not os.environ.get("PYTHONDONTWRITEBYTECODE"),
        "load_average": os.getloadavg(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
    }
    output_path(args, "seed_embedding").write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(json.dumps({k: v for k, v in result.items() if k != "runs"}, indent=2))


if __name__ == "__main__":
    main()
