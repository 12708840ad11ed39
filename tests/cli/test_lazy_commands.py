"""`ikg --help` lists every command without importing any command module (so it starts
fast: bench/bench_cli_startup.py measures it), and each command still loads and runs."""

from __future__ import annotations

import json
import subprocess
import sys

from typer.testing import CliRunner

from services.cli.commands import COMMANDS
from services.cli.main import app, load

HEAVY = ("torch", "neo4j", "mujoco", "spacy", "celery", "services.core.settings", "services.cli.marl")


def test_top_level_help_imports_no_command_module() -> None:
    probe = (
        "import sys\n"
        "from services.cli.main import app\n"
        "try:\n    app(['--help'])\nexcept SystemExit:\n    pass\n"
        f"print('JSON', __import__('json').dumps([m for m in {HEAVY!r} if m in sys.modules]))"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=120)
    for name in COMMANDS:
        assert name in done.stdout
    loaded = json.loads(done.stdout.rsplit("JSON", 1)[1])
    assert loaded == []


def test_every_command_loads_with_its_one_line_help() -> None:
    for name, entry in COMMANDS.items():
        command = load(name)
        assert command.name == name
        assert command.short_help == entry.summary
        assert command.help


def test_a_lazily_loaded_command_runs_and_an_unknown_one_is_refused() -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["marl", "baseline", "--help"])
    assert result.exit_code == 0, result.output
    assert "--kind" in result.output
    result = runner.invoke(app, ["no-such-command"])
    assert result.exit_code == 2
    assert "No such command" in result.output
