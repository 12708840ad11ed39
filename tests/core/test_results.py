"""Benchmarks and evaluations write under var/ unless asked to update bench/results/."""

from __future__ import annotations

import argparse
from pathlib import Path

from services.core.results import RESULTS_DIR, add_output_options, measured_args, output_path, result_path
from services.core.settings import REPO_ROOT


def _parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_output_options(parser, "demo")
    return parser.parse_args(list(argv))


def test_the_default_is_var_and_update_results_is_the_committed_file(tmp_path: Path) -> None:
    assert result_path("demo", update_results=False) == REPO_ROOT / "var" / "bench" / "demo.json"
    assert result_path("demo", update_results=False, var_dir=tmp_path) == tmp_path / "bench" / "demo.json"
    assert result_path("demo", update_results=True) == RESULTS_DIR / "demo.json"
    assert _parse().json_path is None and not _parse().update_results
    assert _parse("--update-results").update_results


def test_an_explicit_path_wins(tmp_path: Path) -> None:
    target = tmp_path / "x" / "mine.json"
    assert output_path(_parse("--json", str(target)), "demo") == target
    assert target.parent.is_dir()


def test_the_recorded_command_leaves_out_where_the_result_went() -> None:
    assert measured_args(["--repeats", "3", "--update-results"]) == ["--repeats", "3"]
