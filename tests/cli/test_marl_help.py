"""`ikg marl baseline --help` lists every baseline kind the harness knows."""

from __future__ import annotations

from typer.testing import CliRunner

from services.cli.main import app
from services.marl.registry import BASELINES


def test_kind_help_lists_every_baseline() -> None:
    result = CliRunner().invoke(app, ["marl", "baseline", "--help"], env={"COLUMNS": "400"})
    assert result.exit_code == 0, result.output
    kind_help = next(line for line in result.output.splitlines() if "--kind" in line)
    for kind in BASELINES:
        assert kind in kind_help
