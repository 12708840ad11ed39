"""Every documented "reproduce" command of a learning run parses, through the benchmark's own
options, back to the training configuration that the run recorded."""

from __future__ import annotations

import importlib.util
import json
import shlex
from pathlib import Path
from typing import Any

import pytest
import typer
from typer.testing import CliRunner

from bench.tables.marl_common import LEARNING_SCRIPT, learning_command
from services.cli.dataclass_options import with_options
from services.cli.marl import train_config_from
from services.marl.config import TrainConfig

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "bench" / "results"
# The archived team-success headline is documented as history whose commands still reproduce.
RUNS = sorted(RESULTS.glob("learning_*.json")) + sorted(
    (RESULTS / "marl_archive" / "headline_team_success_curriculum").glob("learning_*.json")
)


def _bench_learning() -> Any:
    spec = importlib.util.spec_from_file_location("bench_learning", ROOT / "bench" / "bench_learning.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("path", RUNS, ids=[str(p.relative_to(RESULTS)) for p in RUNS])
def test_the_generated_command_rebuilds_the_recorded_config(path: Path) -> None:
    bench = _bench_learning()
    run = json.loads(path.read_text(encoding="utf-8"))
    command = learning_command(run, path.stem, flex="flexibility" in run)
    assert command.startswith(LEARNING_SCRIPT)
    seen: dict[str, Any] = {}
    app = typer.Typer()
    app.command()(
        with_options(
            bench.TRAIN_OPTIONS, bench.ENV_OPTIONS, bench.SAFETY_OPTIONS, bench.FINAL_EVAL_OPTIONS, extra=bench.EXTRA
        )(lambda **values: seen.update(values))
    )
    result = CliRunner().invoke(app, shlex.split(command.removeprefix(LEARNING_SCRIPT)))
    assert result.exit_code == 0, result.output
    assert train_config_from(seen).to_dict() == TrainConfig.from_dict(run["train_config"]).to_dict()
    assert seen["budget_cpu_s"] == run["budget"]["cpu_s"]
