"""Where evaluations and benchmarks write their JSON.

``bench/results/*.json`` are committed: the documentation's tables are generated from
them. A run writes under ``<var_dir>/bench/`` unless it is asked to update them
(``--update-results``) or given a path (``--json``). Benchmarks share the two options:

    parser = argparse.ArgumentParser()
    add_output_options(parser, "queue_overhead")
    args = parser.parse_args()
    path = output_path(args, "queue_overhead")   # var/bench/queue_overhead.json
"""

from __future__ import annotations

import argparse
from pathlib import Path

from services.core.settings import REPO_ROOT

RESULTS_DIR = REPO_ROOT / "bench" / "results"
DEFAULT_VAR_DIR = REPO_ROOT / "var"


def results_dir(*, update_results: bool, var_dir: Path = DEFAULT_VAR_DIR) -> Path:
    """``bench/results/`` when updating the committed results, else ``<var_dir>/bench/``."""
    return RESULTS_DIR if update_results else var_dir / "bench"


def result_path(name: str, *, update_results: bool, var_dir: Path = DEFAULT_VAR_DIR) -> Path:
    return results_dir(update_results=update_results, var_dir=var_dir) / f"{name}.json"


def describe(name: str) -> str:
    """The help text of an output option, naming both places."""
    scratch = result_path(name, update_results=False).relative_to(REPO_ROOT)
    committed = result_path(name, update_results=True).relative_to(REPO_ROOT)
    return f"default {scratch}; --update-results writes {committed}, which the docs tables read"


def add_update_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--update-results", action="store_true", help="Replace the committed results the docs read (bench/results/)."
    )


def add_output_options(parser: argparse.ArgumentParser, name: str, *, flag: str = "--json") -> None:
    parser.add_argument(flag, type=Path, default=None, dest="json_path", help=f"Result JSON; {describe(name)}.")
    add_update_option(parser)


def measured_args(argv: list[str]) -> list[str]:
    """The arguments that change what is measured: without the output options."""
    return [arg for arg in argv if arg != "--update-results"]


def output_flag(args: argparse.Namespace) -> str:
    """The output option of a run, for the command a result records."""
    if args.update_results:
        return "--update-results"
    return "" if args.json_path is None else f"--json {args.json_path}"


def output_path(args: argparse.Namespace, name: str) -> Path:
    path: Path = args.json_path or result_path(name, update_results=args.update_results)
    path.parent.mkdir(parents=True, exist_ok=True)
    return path
