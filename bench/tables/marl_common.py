"""Formatting shared by the tables of docs/marl.md."""

from __future__ import annotations

import json
import statistics
from pathlib import Path
from typing import Any

LEARNING_SCRIPT = ".venv/bin/python bench/bench_learning.py"
HEADLINE_GLOB = "learning_contested_s*.json"
"""One JSON per training seed of the 4-arm contested headline (``bench/bench_learning.py``)."""
SEEDS_GLOB = "learning_contested_30min_s*.json"
"""One JSON per training seed of the headline recipe stopped by a 30 CPU-min budget."""


def baseline_label(controller: str) -> str:
    """Privileged kinds (they look ahead in the simulator or see every arm: references and
    demonstrators, not decentralised controllers) are labelled as such."""
    from services.marl.registry import CENTRALISED, PRIVILEGED

    if controller in PRIVILEGED:
        kind = "centralised, privileged" if controller in CENTRALISED else "privileged"
        return f"{controller}, a {kind} planner"
    return controller


def headline_runs(results_dir: Path, pattern: str = HEADLINE_GLOB) -> list[dict[str, Any]]:
    """Every run of one recipe found (``pattern``), by seed, each with its file's ``_name``."""
    runs = [{**json.loads(p.read_text(encoding="utf-8")), "_name": p.stem} for p in sorted(results_dir.glob(pattern))]
    return sorted(runs, key=lambda r: int(r["seed"]))


def stop_reason(run: dict[str, Any]) -> str:
    """What ended a learning run's training (``bench/bench_learning.py``)."""
    if run.get("stopped_by_sigterm"):
        return "SIGTERM"
    return "CPU budget" if run["budget_stopped"] else "step count"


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


def config_arguments(train_config: dict[str, Any], base: Any) -> list[str]:
    """The options (``"--flag value"`` each) that turn ``base`` (a ``TrainConfig``) into a
    recorded ``train_config``, generated through the CLI's own option groups; the seed and
    the run directory are left to the caller."""
    from services.cli.marl import ENV_OPTIONS, SAFETY_OPTIONS, TRAIN_OPTIONS
    from services.marl.config import TrainConfig

    recorded = TrainConfig.from_dict(train_config).to_dict()
    own = {k: v for k, v in recorded.items() if k not in {"env", "seed", "out_dir"}}
    return pairs(
        TRAIN_OPTIONS.arguments(own, base=base)
        + ENV_OPTIONS.arguments(recorded["env"], base=base.env)
        + SAFETY_OPTIONS.arguments(recorded["safety"], base=base.safety)
    )


def learning_command(run: dict[str, Any], json_name: str, *, flex: bool = False) -> str:
    """The ``bench_learning.py`` command that reproduces ``run``: every recorded setting
    that differs from today's ``TrainConfig`` / ``EnvConfig`` default, so it cannot drift
    from the data or from the defaults."""
    from services.marl.config import TrainConfig

    recorded = TrainConfig.from_dict(run["train_config"])
    args = [f"--seed {recorded.seed}", *config_arguments(run["train_config"], TrainConfig())]
    if flex:
        args.append("--flex")
    budget = run["budget"]
    args.append(f"--budget-cpu-s {budget['cpu_s']:.0f}")
    if budget.get("wall_s") is not None:
        args.append(f"--budget-wall-s {budget['wall_s']:.0f}")
    args += [f"--out {recorded.out_dir}", f"--json bench/results/{json_name}.json"]
    return " ".join([LEARNING_SCRIPT, *args])


def pairs(args: list[str]) -> list[str]:
    """``["--a", "1", "--flag"]`` -> ``["--a 1", "--flag"]``."""
    out: list[str] = []
    for arg in args:
        if out and not arg.startswith("--"):
            out[-1] += f" {arg}"
        else:
            out.append(arg)
    return out
