"""Formatting shared by the MARL README tables."""

from __future__ import annotations

import json
import statistics
from pathlib import Path
from typing import Any

HEADLINE_GLOB = "learning_contested_s*.json"
"""One JSON per training seed of the 4-arm contested headline (``bench/bench_learning.py``)."""


def headline_runs(results_dir: Path) -> list[dict[str, Any]]:
    """Every headline seed found, by seed."""
    runs = [json.loads(p.read_text(encoding="utf-8")) for p in sorted(results_dir.glob(HEADLINE_GLOB))]
    return sorted(runs, key=lambda r: int(r["seed"]))


def pct(value: float | None) -> str:
    return "n/a" if value is None else f"{100 * value:.0f} %"


def num(value: float | None, fmt: str = ".2f") -> str:
    return "n/a" if value is None else format(value, fmt)


def mean_spread(values: list[float]) -> str:
    """``mean +- sample standard deviation`` in percent (``+- 0`` for one value)."""
    if not values:
        return "n/a"
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{100 * statistics.mean(values):.0f} +- {100 * spread:.0f} %"
