"""Where a benchmark or an evaluation writes its JSON: under ``var/bench/`` by default.

The committed ``bench/results/*.json`` feed the documentation's tables, so a run only
replaces one when asked to: ``--update-results`` (or an explicit ``--json PATH``).

    parser = argparse.ArgumentParser()
    add_output_options(parser, "queue_overhead")
    args = parser.parse_args()
    path = output_path(args, "queue_overhead")   # var/bench/queue_overhead.json
"""

from __future__ import annotations

import argparse
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
RESULTS_DIR = REPO_ROOT / "bench" / "results"
SCRATCH_DIR = REPO_ROOT / "var" / "bench"


def default_path(name: str, *, update_results: bool) -> Path:
    return (RESULTS_DIR if update_results else SCRATCH_DIR) / f"{name}.json"


def add_output_options(parser: argparse.ArgumentParser, name: str) -> None:
    parser.add_argument(
        "--json",
        type=Path,
        default=None,
        dest="json_path",
        help=f"Where to write the result (default {default_path(name, update_results=False).relative_to(REPO_ROOT)}).",
    )
    parser.add_argument(
        "--update-results",
        action="store_true",
        help=f"Write {default_path(name, update_results=True).relative_to(REPO_ROOT)}, which the docs tables read.",
    )


def output_path(args: argparse.Namespace, name: str) -> Path:
    path: Path = args.json_path or default_path(name, update_results=args.update_results)
    path.parent.mkdir(parents=True, exist_ok=True)
    return path
