"""Finding 6 of the trust-boundary review: schemathesis with every check, run from
outside, found 18 unique failures the suite's own run hid: a 500 on
``/v1/ingest/text``, undocumented statuses, schema-valid bodies rejected and
schema-invalid bodies accepted. The whole contract is tests/api/test_openapi_fuzz.py;
these are the reported kinds, each checked against the published document."""

from __future__ import annotations

import asyncio
from typing import Any

import jsonschema_rs
import pytest
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.seed.loader import seed_files


def _body_schema(spec: dict[str, Any], path: str) -> dict[str, Any]:
    body = spec["paths"][path]["post"]["requestBody"]["content"]["application/json"]["schema"]
    return {**body, "components": spec["components"]}


def schema_valid(spec: dict[str, Any], path: str, body: Any) -> bool:
    return bool(jsonschema_rs.validator_for(_body_schema(spec, path)).is_valid(body))


@pytest.fixture
def seeded(store_api: TestClient, store_settings: Settings) -> TestClient:
    asyncio.run(seed_files(default_seed_files(), settings=store_settings))
    return store_api


def test_text_ingest_of_a_known_relation_answers_200(seeded: TestClient) -> None:
    """The reported 500: the seed holds `component:ur5:gripper -HAS_PROPERTY-> task:pick`;
    the text states it again, with provenance the stored edge does not have. The writer
    counted such an edge as neither updated nor unchanged, took it for a vanished endpoint,
    retried, and answered 500."""
    text = "The UR5 has a payload of 5 kg. The gripper picks the battery module."
    response = seeded.post("/v1/ingest/text", json={"documents": [{"id": "doc-1", "text": text}], "dry_run": False})
    assert response.status_code == 200, response.text
    assert response.json()["result"]["edges"]["updated"] >= 1


# Bodies the old service answered against its own schema, each now refused or accepted
# exactly as the published document says.
SCHEMA_INVALID = [
    ("/v1/jobs", {"kind": "noop", "seed": False}),  # a bool for an integer: was 202
    ("/v1/configure", {"name": "Multi-robot reaching", "min_success_rate": False}),  # was 200
    ("/v1/decompose", {"name": "Multi-robot reaching", "thresholds": {"reuse_min_success": False}}),  # was 200
    ("/v1/ingest/text", {"documents": [{"id": "d", "text": "UR5"}], "dry_run": 0}),  # was the 500
    ("/v1/ingest", {"nodes": [{"id": "job:x", "label": "Job", "properties": {"name": "x"}}]}),  # was 200
    ("/v1/query/semantic", {"source": {"id": "task:pick"}, "target_label": "Task", "top_k": 9999}),
    ("/v1/ingest/text", {"documents": []}),
]
SCHEMA_VALID = [
    # An integral number is an integer in JSON Schema: was refused as int_type.
    ("/v1/ingest", {"nodes": [{"id": "task:t", "label": "Task", "properties": {"name": "t", "n_agents": 4.0}}]}),
    # Not white space in JSON Schema's (ECMA-262's) reading: was refused as empty.
    ("/v1/ingest/text", {"documents": [{"id": "d", "text": "\x1d"}], "dry_run": True}),
]


@pytest.mark.parametrize(("path", "body"), SCHEMA_INVALID, ids=[f"{p} #{i}" for i, (p, _) in enumerate(SCHEMA_INVALID)])
def test_a_schema_invalid_body_is_refused(seeded: TestClient, path: str, body: Any) -> None:
    assert not schema_valid(seeded.get("/openapi.json").json(), path, body)
    response = seeded.post(path, json=body)
    assert response.status_code == 422, response.text


@pytest.mark.parametrize(("path", "body"), SCHEMA_VALID, ids=[f"{p} #{i}" for i, (p, _) in enumerate(SCHEMA_VALID)])
def test_a_schema_valid_body_is_accepted(seeded: TestClient, path: str, body: Any) -> None:
    assert schema_valid(seeded.get("/openapi.json").json(), path, body)
    response = seeded.post(path, json=body)
    assert response.status_code == 200, response.text


def test_query_parameters_and_methods_are_as_documented(seeded: TestClient) -> None:
    spec = seeded.get("/openapi.json").json()
    types = next(p for p in spec["paths"]["/v1/nodes/{node_id}/neighbors"]["get"]["parameters"] if p["name"] == "types")
    pattern = jsonschema_rs.validator_for(types["schema"])
    for value, status in (("HAS_COMPONENT, HAS_PROPERTY", 200), ("", 200), ("0000", 422), ("HAS_COMPONENT,,", 422)):
        assert pattern.is_valid(value) == (status == 200), value
        assert seeded.get("/v1/nodes/resource:ur5/neighbors", params={"types": value}).status_code == status, value
    # A 405 names every method of the path, not those of the one route Starlette tried.
    response = seeded.request("OPTIONS", "/v1/jobs/job:x")
    assert response.status_code == 405 and response.headers["allow"] == "DELETE, GET"
