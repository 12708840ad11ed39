"""`ikg extract eval|text` and `ikg quality` from the command line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import neo4j
from typer.testing import CliRunner

from services.cli.main import app
from services.core.settings import Settings
from tests.conftest import count_graph


def test_extract_eval_reports_every_set(tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    result = CliRunner().invoke(app, ["extract", "eval", "--out", str(out)])
    assert result.exit_code == 0, result.output
    for name in (
        "dev (16 documents",
        "heldout (16 documents",
        "open_vocab_dev (40 documents",
        "open_vocab (57 documents",
    ):
        assert name in result.output
    assert "resolution accuracy" in result.output
    data = json.loads(out.read_text())
    held = data["halves"]["heldout"]
    assert held["entities"]["f1"] >= 0.85 and held["relations"]["f1"] >= 0.7
    assert set(data["halves"]) == {"dev", "heldout", "open_vocab_dev", "open_vocab"}
    assert data["resolution"]["variants"] >= 50


def _run(args: list[str], settings: Settings) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "IKG_NEO4J_URI": settings.neo4j_uri, "OMP_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "services.cli.main", *args], env=env, capture_output=True, text=True,
                          timeout=300)  # fmt: skip


def test_extract_text_dry_run_and_quality_from_the_cli(
    tmp_path: Path, neo4j_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    note = tmp_path / "note-1.md"
    note.write_text("The gripper picks the battery module. The UR5 has a payload of 5 kg.", encoding="utf-8")
    dry = _run(["extract", "text", str(note), "--dry-run"], neo4j_settings)
    assert dry.returncode == 0, dry.stderr
    body = json.loads(dry.stdout)
    assert body["dry_run"] is True and {n["id"] for n in body["batch"]["nodes"]} >= {"resource:ur5", "task:pick"}
    assert count_graph(clean_graph) == (0, 0)
    wrote = _run(["extract", "text", str(note), "--write"], neo4j_settings)
    assert wrote.returncode == 0, wrote.stderr
    assert count_graph(clean_graph)[0] == len(body["batch"]["nodes"])
    report = _run(["quality", "--json"], neo4j_settings)
    assert report.returncode == 0, report.stderr
    assert json.loads(report.stdout)["nodes"] == len(body["batch"]["nodes"])


def test_a_missing_file_is_a_usage_error_not_a_traceback(tmp_path: Path) -> None:
    result = _run_plain(["extract", "text", str(tmp_path / "notes.md")])
    assert result.returncode == 2
    assert "does not exist" in result.stderr and "Traceback" not in result.stderr


def test_extract_eval_writes_under_var_unless_told_to_update_the_results(tmp_path: Path) -> None:
    committed = Path(__file__).resolve().parents[2] / "bench" / "results" / "extraction_eval.json"
    before = committed.read_bytes()
    result = _run_plain(["extract", "eval"], IKG_VAR_DIR=str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert json.loads((tmp_path / "bench" / "extraction_eval.json").read_text())["halves"]
    assert committed.read_bytes() == before


def _run_plain(args: list[str], **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "services.cli.main", *args], env={**os.environ, **env},
                          capture_output=True, text=True, timeout=300)  # fmt: skip
