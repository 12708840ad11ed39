"""`ikg extract eval` prints both corpus halves and resolution accuracy, and writes JSON."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from services.cli.main import app


def test_extract_eval_reports_both_halves(tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    result = CliRunner().invoke(app, ["extract", "eval", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "dev (16 documents" in result.output and "heldout (16 documents" in result.output
    assert "resolution accuracy" in result.output
    data = json.loads(out.read_text())
    held = data["halves"]["heldout"]
    assert held["entities"]["f1"] >= 0.85 and held["relations"]["f1"] >= 0.7
    assert set(data["halves"]) == {"dev", "heldout"} and data["resolution"]["variants"] >= 50
