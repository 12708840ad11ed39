"""`ikg seed` as a real process (what `make run` runs): the seed graph, the committed
policies, an embedding model trained on them, so Algorithm 1's semantic steps are on, and
the analytics (PageRank, Louvain) that conflict fusion reads."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import neo4j
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.core.settings import Settings
from services.decomposition.models import PAPER_EXAMPLE
from tests.conftest import READ_KEY

IKG = [sys.executable, "-m", "services.cli.main"]


def _seed(settings: Settings, *args: str) -> str:
    env = {
        **os.environ,
        "IKG_ENV": "test",
        "IKG_NEO4J_URI": settings.neo4j_uri,
        "IKG_NEO4J_PASSWORD": settings.neo4j_auth()[1],
        "IKG_VAR_DIR": str(settings.var_dir),
    }
    done = subprocess.run([*IKG, "seed", *args], env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


def test_seed_trains_the_embedding_model_once_and_semantic_steps_are_on(
    neo4j_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Path
) -> None:
    settings = neo4j_settings.model_copy(update={"var_dir": tmp_path})
    first = _seed(settings)
    assert "embedding model v1: trained on the graph in" in first
    records, _, _ = clean_graph.execute_query(
        "MATCH (m:EmbeddingModel {status: 'ready'}) RETURN m.version AS v, m.sha256 AS sha"
    )
    assert [r["v"] for r in records] == [1]
    assert (tmp_path / "embeddings" / f"{records[0]['sha']}.pt").is_file()
    assert "analytics: PageRank and" in first
    ranked, _, _ = clean_graph.execute_query(
        "MATCH (n:IkgNode) RETURN count(n) AS nodes, count(n.pagerank) AS ranked, count(n.community) AS grouped"
    )
    assert ranked[0]["nodes"] == ranked[0]["ranked"] == ranked[0]["grouped"] > 0

    again = _seed(settings)  # idempotent: nothing changed, nothing retrained
    assert "embedding model v1: current" in again

    with TestClient(create_app(settings), headers={"X-API-Key": READ_KEY}) as api:
        assert api.get("/v1/embeddings").json()["usable"] is True
        body = api.post("/v1/decompose", json=PAPER_EXAMPLE).json()
    assert body["semantic_available"] is True

    skipped = _seed(settings, "--no-embed", "--no-analytics", "--reset")
    assert "embedding model" not in skipped and "analytics" not in skipped
