"""``ikg embed``: train from Neo4j with a seed, and eval on any triple files."""

from __future__ import annotations

import json
from pathlib import Path

import neo4j
import pytest
from typer.testing import CliRunner

from services.cli.main import app
from services.core.settings import Settings, get_settings
from tests.embedding.test_train import ring_graph


def write_splits(tmp_path: Path) -> list[str]:
    data = ring_graph(30)
    rows = [f"{data.node_ids[h]}\t{data.relations[r]}\t{data.node_ids[t]}" for h, r, t in data.triples.tolist()]
    paths = []
    for name, part in (("train", rows[::3] + rows[1::3]), ("valid", rows[2::6]), ("test", rows[5::6])):
        path = tmp_path / f"{name}.tsv"
        path.write_text("\n".join(part) + "\n", encoding="utf-8")
        paths.append(str(path))
    return paths


def test_eval_on_triple_files_prints_one_json_object(tmp_path: Path) -> None:
    train, valid, test = write_splits(tmp_path)
    args = ["embed", "eval", "--train", train, "--valid", valid, "--test", test, "--json", "--epochs", "20"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert {"mrr", "hits_at_1", "hits_at_3", "hits_at_10"} <= data.keys()
    assert 0.0 < data["mrr"] <= 1.0 and data["hits_at_1"] <= data["hits_at_3"] <= data["hits_at_10"]
    again = json.loads(CliRunner().invoke(app, args).output)
    assert again["mrr"] == data["mrr"]  # seeded


def test_eval_rejects_malformed_files(tmp_path: Path) -> None:
    bad = tmp_path / "bad.tsv"
    bad.write_text("a\tb\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["embed", "eval", "--train", str(bad), "--valid", str(bad), "--test", str(bad)])
    assert result.exit_code != 0 and "expected 3 tab-separated fields" in str(result.exception)


def test_train_then_status_and_eval_ikg(
    neo4j_settings: Settings, clean_graph: neo4j.Driver, monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    from services.cli.graph_commands import default_seed_files
    from services.seed.loader import seed_files
    from tests.embedding.conftest import run

    run(seed_files(default_seed_files(), settings=neo4j_settings))
    monkeypatch.setenv("IKG_NEO4J_URI", neo4j_settings.neo4j_uri)
    monkeypatch.setenv("IKG_VAR_DIR", str(tmp_path))
    get_settings.cache_clear()
    try:
        runner = CliRunner()
        trained = runner.invoke(app, ["embed", "train", "--seed", "1", "--epochs", "30", "--no-evaluate"])
        assert trained.exit_code == 0, trained.output
        assert "embedding model v1" in trained.output
        status = runner.invoke(app, ["embed", "status"])
        assert status.exit_code == 0 and json.loads(status.output)["version"] == 1
        ikg = runner.invoke(app, ["embed", "eval-ikg", "--json", "--epochs", "30"])
        assert ikg.exit_code == 0, ikg.output
        assert json.loads(ikg.output)["n_ranks"] > 0
    finally:
        get_settings.cache_clear()
