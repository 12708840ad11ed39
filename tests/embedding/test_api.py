"""``POST /v1/query/semantic`` and ``GET /v1/embeddings`` over the real Neo4j."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient

from services.api.app import create_app
from tests.conftest import READ_KEY
from tests.embedding.conftest import Trained


@pytest.fixture
def trained_api(trained_seed: Trained) -> Iterator[TestClient]:
    with TestClient(create_app(trained_seed.settings), headers={"X-API-Key": READ_KEY}) as client:
        yield client


def test_before_any_model_semantic_search_is_409_and_rule_search_works(api: TestClient) -> None:
    response = api.post("/v1/query/semantic", json={"source": {"text": "screw"}, "target_label": "Task"})
    assert response.status_code == 409
    assert response.headers["content-type"].startswith("application/problem+json")
    assert "ikg embed train" in response.json()["detail"]
    status = api.get("/v1/embeddings")
    assert status.status_code == 200 and status.json()["model"] is None
    assert api.post("/v1/query", json={"start": {"label": "Task"}}).status_code == 200


def test_translation_search_reports_method_and_version(trained_api: TestClient, trained_seed: Trained) -> None:
    body = {"source": {"id": "component:tool:nutrunner"}, "relation": "HAS_PROPERTY", "target_label": "Task"}
    response = trained_api.post("/v1/query/semantic", json={**body, "top_k": 3})
    assert response.status_code == 200, response.text
    data = response.json()
    assert data["method"] == "translation" and data["embedding_version"] == trained_seed.model.version
    assert data["features"] == "embedding"
    assert len(data["results"]) == 3 and data["results"][0]["id"] == "task:unscrew"
    assert all(0.0 <= r["score"] <= 1.0 and r["distance"] is not None for r in data["results"])
    exact = trained_api.post("/v1/query/semantic", json={**body, "top_k": 3, "exact": True}).json()
    assert [r["id"] for r in exact["results"]] == [r["id"] for r in data["results"]]


def test_cosine_search_from_text_with_threshold(trained_api: TestClient) -> None:
    body = {"source": {"text": "battery module", "label": "ObjectEntity"}, "target_label": "ObjectEntity", "top_k": 2}
    response = trained_api.post("/v1/query/semantic", json={**body, "threshold": -1.0})
    assert response.status_code == 200, response.text
    data = response.json()
    assert data["method"] == "cosine" and data["matched"] is True and data["source_inductive"] is True
    assert data["features"] == "text", "a bare text is ranked on the text blocks (IKG_SEMANTIC_TEXT_FEATURES)"
    best = data["results"][0]
    assert best["cosine"] == pytest.approx(2 * best["score"] - 1)
    at_best = trained_api.post("/v1/query/semantic", json={**body, "threshold": round(best["cosine"], 6) - 1e-6})
    above = trained_api.post("/v1/query/semantic", json={**body, "threshold": min(1.0, best["cosine"] + 1e-4)})
    assert at_best.json()["matched"] is True and above.json()["matched"] is False, "lambda is on the raw cosine"
    default = trained_api.post("/v1/query/semantic", json=body).json()
    assert default["threshold"] == 0.2, "IKG_SEMANTIC_LAMBDA, the lambda of /v1/decompose"
    assert data["results"][0]["id"] == "object:battery_module" and data["results"][0]["distance"] is None
    empty = trained_api.post("/v1/query/semantic", json={**body, "target_label": "Job"})
    assert empty.status_code == 200 and empty.json()["results"] == []  # a label with no nodes yet
    for unembedded in ({**body, "target_label": "EmbeddingModel"}, {**body, "relation": "HAS_PROPERTY"}):
        # The model's own node is never embedded and has no vector index.
        response = trained_api.post("/v1/query/semantic", json={**unembedded, "target_label": "EmbeddingModel"})
        assert response.status_code == 200 and response.json()["results"] == [], response.text
    strict = trained_api.post("/v1/query/semantic", json={**body, "threshold": 1.0}).json()
    assert strict["matched"] is False and strict["threshold"] == 1.0


def test_bad_inputs(trained_api: TestClient, trained_seed: Trained) -> None:
    def post(body: dict[str, object]) -> tuple[int, dict[str, object]]:
        response = trained_api.post("/v1/query/semantic", json=body)
        assert response.status_code < 500
        return response.status_code, response.json()

    code, data = post({"source": {"id": "task:nope"}, "target_label": "Task"})
    assert code == 404
    code, data = post({"source": {"id": "task:unscrew"}, "target_label": "Nope", "relation": "NOPE", "top_k": 10**6})
    assert code == 422
    paths = {v["path"] for v in data["violations"]}  # type: ignore[attr-defined]
    assert "body.top_k" in paths  # the schema's hard cap, before any work
    code, data = post({"source": {"id": "task:unscrew"}, "target_label": "Nope", "relation": "NOPE", "top_k": 500})
    assert code == 422
    assert {v["path"] for v in data["violations"]} == {  # type: ignore[attr-defined]
        "body.top_k",
        "body.target_label",
        "body.relation",
    }
    too_long = "x" * (trained_seed.settings.embedding_max_text_length + 1)
    code, data = post({"source": {"text": too_long}, "target_label": "Task"})
    assert code == 422 and data["violations"][0]["path"] == "body.source.text"  # type: ignore[index]
    code, data = post({"source": {"id": "a", "text": "b"}, "target_label": "Task"})
    assert code == 422
    code, data = post({"source": {"id": "task:unscrew"}, "relation": "PRODUCED", "target_label": "Task"})
    assert code == 422 and data["violations"][0]["path"] == "body.relation"  # type: ignore[index]


def test_status_reports_model_and_stale_nodes(trained_api: TestClient, trained_seed: Trained) -> None:
    data = trained_api.get("/v1/embeddings").json()
    assert data["model"]["version"] == trained_seed.model.version and data["stale_nodes"] == 0
    assert data["model"]["params"]["seed"] == 0 and data["model"]["trained_at"]
    assert trained_api.get("/v1/embeddings", headers={"X-API-Key": "wrong"}).status_code == 401
