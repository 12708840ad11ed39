"""Nothing is deserialised from a path the graph names (trust-boundary finding: a forged
``EmbeddingModel`` made the API unpickle a file and answer 500 until a restart).

The forged model nodes are written straight into Neo4j with the driver, as someone who
got past ingest would: whatever such a node says, the API runs no code, answers a clear
409 on semantic search, keeps Algorithm 1 working on rules alone, and picks up the real
model again once the node is gone. The pickle is a real one that would write a marker
file if anything unpickled it.
"""

from __future__ import annotations

import asyncio
import hashlib
import io
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import neo4j
import pytest
import torch
from fastapi.testclient import TestClient

from services.api.app import create_app
from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition import analytics
from services.decomposition.models import PAPER_EXAMPLE
from services.decomposition.semantic_index import ensure_embeddings
from services.embedding import artifacts
from services.graph.client import GraphClient
from services.seed.loader import seed_files
from tests.conftest import WRITE_KEY, wipe

FORGED_ID = "embedding-model-v9999"
TEXT_QUERY = {"source": {"text": "battery module", "label": "ObjectEntity"}, "target_label": "ObjectEntity"}


class _Boom:
    """Unpickling this object writes ``marker``: proof that code ran."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return (self.marker.write_text, ("code ran",))


def evil_model(path: Path, marker: Path) -> str:
    """A torch checkpoint whose state carries the pickle; its sha256."""
    buffer = io.BytesIO()
    torch.save({"config": {}, "state_dict": _Boom(marker)}, buffer)
    path.write_bytes(buffer.getvalue())
    return hashlib.sha256(path.read_bytes()).hexdigest()


async def _seed(settings: Settings) -> None:
    await seed_files(default_seed_files(), settings=settings)
    client = GraphClient(settings)
    try:
        await ensure_embeddings(client, settings)
        await analytics.refresh(client, damping=settings.decomposition_damping)
    finally:
        await client.close()


@pytest.fixture(scope="module")
def seeded(neo4j_settings: Settings, sync_driver: neo4j.Driver, tmp_path_factory: pytest.TempPathFactory) -> Settings:
    """The seed IKG with a real model the service trained; a forged node is noticed at once."""
    torch.set_num_threads(1)
    settings = neo4j_settings.model_copy(
        update={
            "var_dir": tmp_path_factory.mktemp("embedding_security_var"),
            "embedding_model_recheck_s": 0.0,
            "decomposition_cache_ttl_s": 0.0,
        }
    )
    wipe(sync_driver, settings.neo4j_database)
    asyncio.run(_seed(settings))
    return settings


@pytest.fixture
def api(seeded: Settings) -> Iterator[TestClient]:
    with TestClient(create_app(seeded), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


@pytest.fixture
def forge(sync_driver: neo4j.Driver) -> Iterator[Any]:
    """Write an EmbeddingModel node directly (no ingest); removed after the test."""

    def write(**props: Any) -> None:
        sync_driver.execute_query(
            "CREATE (m:IkgNode:EmbeddingModel {id: $id}) SET m += $props", id=FORGED_ID, props=props
        )

    yield write
    sync_driver.execute_query("MATCH (m:EmbeddingModel {id: $id}) DETACH DELETE m", id=FORGED_ID)


def _forged_props(sha256: str, **extra: Any) -> dict[str, Any]:
    return {"version": 9999, "status": "ready", "name": "forged", "dim": 64, "sha256": sha256, **extra}


def _assert_unusable_409(response: Any) -> None:
    assert response.status_code == 409, response.text
    assert response.headers["content-type"].startswith("application/problem+json")
    assert response.json()["type"] == "/problems/embedding-model-unusable"
    assert "ikg embed train" in response.json()["detail"]


def _assert_rules_alone(api: TestClient) -> None:
    for path in ("/v1/decompose", "/v1/configure"):
        response = api.post(path, json=PAPER_EXAMPLE)
        assert response.status_code == 200, response.text
        body = response.json()
        decomposition = body.get("decomposition", body)
        assert decomposition["semantic_available"] is False
        assert {"task:rotate", "task:reach"} <= {s["task"]["id"] for s in decomposition["subtasks"]}


def _assert_real_model_serves(api: TestClient) -> None:
    response = api.post("/v1/query/semantic", json=TEXT_QUERY)
    assert response.status_code == 200, response.text
    assert response.json()["embedding_version"] == 1
    assert api.post("/v1/decompose", json=PAPER_EXAMPLE).json()["semantic_available"] is True


def test_a_forged_model_naming_a_pickle_runs_no_code_and_is_dropped_when_deleted(
    api: TestClient, forge: Any, sync_driver: neo4j.Driver, tmp_path: Path
) -> None:
    marker = tmp_path / "pwned"
    evil = tmp_path / "model.pt"
    forge(**_forged_props(evil_model(evil, marker), artifact_uri=str(evil)))

    _assert_unusable_409(api.post("/v1/query/semantic", json=TEXT_QUERY))
    _assert_unusable_409(
        api.post(
            "/v1/query/semantic",
            json={"source": {"id": "component:tool:nutrunner"}, "relation": "HAS_PROPERTY", "target_label": "Task"},
        )
    )
    _assert_rules_alone(api)
    status = api.get("/v1/embeddings").json()
    assert (
        status["model"]["version"] == 9999
        and status["usable"] is False
        and "not in the embedding store" in (status["detail"])
    )
    assert not marker.exists(), "the forged model's pickle ran"

    sync_driver.execute_query("MATCH (m:EmbeddingModel {id: $id}) DETACH DELETE m", id=FORGED_ID)
    _assert_real_model_serves(api)
    assert not marker.exists()


def test_a_pickle_inside_the_store_is_refused_by_the_weights_only_loader(
    api: TestClient, forge: Any, seeded: Settings, tmp_path: Path
) -> None:
    """Defence in depth: even bytes filed under their own digest in the embedding store
    (which only the service writes) are loaded with weights_only=True, so they cannot run."""
    marker = tmp_path / "pwned"
    digest = evil_model(tmp_path / "model.pt", marker)
    assert artifacts.model_store(seeded).put_file(tmp_path / "model.pt", "pt") == digest
    forge(**_forged_props(digest))

    _assert_unusable_409(api.post("/v1/query/semantic", json=TEXT_QUERY))
    _assert_rules_alone(api)
    assert "not a model this service saved" in api.get("/v1/embeddings").json()["detail"]
    assert not marker.exists(), "the pickle in the store ran"


@pytest.mark.parametrize(
    "props",
    [
        {"version": 9999, "status": "ready", "sha256": "../../etc/passwd"},
        {"version": 9999, "status": "ready", "sha256": "0" * 64, "params_json": "[1, 2"},
        {"version": 9999, "status": "ready", "sha256": "0" * 64, "n_nodes": "many"},
        {"version": 9999, "status": "ready"},
    ],
    ids=["path-as-digest", "bad-json", "bad-types", "no-digest"],
)
def test_a_malformed_model_node_is_a_409_never_a_500(api: TestClient, forge: Any, props: dict[str, Any]) -> None:
    forge(**props)
    _assert_unusable_409(api.post("/v1/query/semantic", json=TEXT_QUERY))
    assert api.get("/v1/embeddings").status_code == 200
    _assert_rules_alone(api)


def test_a_model_node_whose_version_is_not_an_integer_is_never_current(api: TestClient, forge: Any) -> None:
    forge(version="99999", status="ready", sha256="0" * 64)
    _assert_real_model_serves(api)


def test_bytes_that_do_not_match_their_digest_are_a_409(
    api: TestClient, forge: Any, seeded: Settings, tmp_path: Path
) -> None:
    """A file in the store whose bytes changed after they were filed is refused."""
    digest = evil_model(tmp_path / "model.pt", tmp_path / "pwned")
    store = artifacts.model_store(seeded)
    store.root.mkdir(parents=True, exist_ok=True)
    store.path_for(digest, "pt").write_bytes(b"not what was filed")
    try:
        forge(**_forged_props(digest))
        _assert_unusable_409(api.post("/v1/query/semantic", json=TEXT_QUERY))
        assert "does not match its sha256" in api.get("/v1/embeddings").json()["detail"]
        _assert_rules_alone(api)
    finally:
        store.path_for(digest, "pt").unlink()
    assert not (tmp_path / "pwned").exists()


def test_no_pickle_loader_in_the_service_code() -> None:
    """The loader the finding was about is gone for good: no unrestricted unpickling anywhere."""
    root = Path(__file__).resolve().parents[2]
    offenders = [
        f"{path.relative_to(root)}:{number}"
        for folder in ("services", "workers")
        for path in sorted((root / folder).rglob("*.py"))
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if "weights_only=False" in line.replace(" ", "") or "pickle.load" in line
    ]
    assert offenders == []
