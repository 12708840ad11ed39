"""Options generated from a config dataclass: the dataclass default is shown (or where
a left-out option comes from), and only the options the user set are applied."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import typer
from typer.testing import CliRunner

from services.cli.dataclass_options import OptionGroup, with_options


@dataclass(frozen=True)
class Demo:
    arms: int = 4
    """Number of arms."""
    horizon: int = 75
    """Steps per episode."""
    curriculum: bool = True
    """Shrink the tolerance."""
    net_arch: tuple[int, ...] = (128, 128)
    """Hidden layers."""


def _app(group: OptionGroup, seen: dict[str, Any]) -> typer.Typer:
    app = typer.Typer()

    @app.command()
    @with_options(group)
    def run(**values: Any) -> None:
        seen.update(group.changes(values))

    return app


def test_help_shows_the_dataclass_default_or_its_source() -> None:
    runner = CliRunner()
    plain = runner.invoke(_app(OptionGroup(Demo), {}), ["--help"], env={"COLUMNS": "200"})
    assert "Number of arms. (default: 4)" in plain.output
    artifact = OptionGroup(Demo, default_from="the policy artifact's")
    noted = runner.invoke(_app(artifact, {}), ["--help"], env={"COLUMNS": "200"})
    assert "(default: the policy artifact's)" in noted.output and "(default: 4)" not in noted.output


def test_changes_are_only_the_options_given() -> None:
    seen: dict[str, Any] = {}
    result = CliRunner().invoke(_app(OptionGroup(Demo), seen), ["--horizon", "50"])
    assert result.exit_code == 0, result.output
    assert seen == {"horizon": 50}


def test_arguments_reproduce_a_recorded_config_through_the_cli() -> None:
    group = OptionGroup(Demo, flags={"arms": "--n-arms"})
    recorded = {"arms": 5, "horizon": 75, "curriculum": False, "net_arch": [64, 64, 64]}
    args = group.arguments(recorded, base=Demo())
    assert args == ["--n-arms", "5", "--no-curriculum", "--net-arch", "64,64,64"]  # the default horizon is left out
    seen: dict[str, Any] = {}
    result = CliRunner().invoke(_app(group, seen), args)
    assert result.exit_code == 0, result.output
    assert seen == {"arms": 5, "curriculum": False, "net_arch": (64, 64, 64)}
