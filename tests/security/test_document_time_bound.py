"""Finding: one request could hold the service for an hour; no document had a time bound.

Each document's extraction (and a spec sheet's parsing) now runs in a CPU worker under
``IKG_EXTRACTION_DOCUMENT_TIMEOUT_S``: past it the worker is stopped, the answer is a 504
naming the document, and nothing is written. The bound here is tiny so that an ordinary
document exceeds it on any machine.
"""

from __future__ import annotations

from collections.abc import Iterator

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from tests.conftest import WRITE_KEY, count_graph

DENSE = "The UR5 has a payload of 5 kg and a reach of 850 mm. " * 1_500


@pytest.fixture
def bounded_api(neo4j_settings: Settings, clean_graph: neo4j.Driver) -> Iterator[TestClient]:
    from services.api.app import create_app

    settings = neo4j_settings.model_copy(update={"extraction_document_timeout_s": 0.01})
    with TestClient(create_app(settings), headers={"X-API-Key": WRITE_KEY}) as client:
        yield client


def test_a_document_past_its_time_bound_is_a_504_naming_it_and_nothing_is_written(
    bounded_api: TestClient, clean_graph: neo4j.Driver
) -> None:
    documents = [{"id": "short", "text": "UR5."}, {"id": "long", "text": DENSE}]
    response = bounded_api.post("/v1/ingest/text", json={"documents": documents})
    assert response.status_code == 504, response.text
    assert response.headers["content-type"].startswith("application/problem+json")
    detail = response.json()["detail"]
    assert "0.01 s" in detail and "nothing was written" in detail
    assert any(stage in detail for stage in ("documents[0]", "documents[1]", "term corpus", "the request"))
    assert count_graph(clean_graph) == (0, 0)


def test_a_spec_sheet_past_its_time_bound_is_a_504_and_nothing_is_written(
    bounded_api: TestClient, clean_graph: neo4j.Driver
) -> None:
    rows = "".join(f"UR{i},UR{i},{i}\n" for i in range(5_000))
    files = {
        "spec_sheet": ("sheet.csv", "Model,Name,Payload (kg)\n" + rows, "text/csv"),
        "mapping": ("m.yaml", "label: Resource\ncolumns: {Model: model, Name: name, 'Payload (kg)': payload_kg}\n"),
    }
    response = bounded_api.post("/v1/ingest/csv", files=files)
    assert response.status_code == 504, response.text
    assert "spec_sheet" in response.json()["detail"]
    assert count_graph(clean_graph) == (0, 0)
