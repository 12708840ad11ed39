"""Finding 2 of the trust-boundary review (OWASP API3, mass assignment): a client holding
a write key could ingest Policy and Job nodes. A forged Policy naming an existing
artifact's sha256 with ``success_rate: 1.0`` was reused for any task with its config
hash, and a forged queued Job was picked up by the reconciler and trained. The
ontology's ``owned`` section now reserves these for the service, and every ingest path
refuses them with a 422 that names each one, writing nothing."""

from __future__ import annotations

import asyncio
import time
from pathlib import Path

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.reuse import stored_policies
from services.graph.client import GraphClient
from services.graph.sync_client import SyncGraph
from services.ontology import get_ontology
from services.policies.seed import register_committed
from services.seed.loader import SeedError, seed_files
from tests.conftest import count_graph

FORGED_HASH = "e" * 64


def _paths(response: object) -> list[tuple[str, str]]:
    body = response.json()  # type: ignore[attr-defined]
    return [(v["path"], v["type"]) for v in body["violations"]]


def test_a_forged_policy_is_refused_and_never_reused(
    store_api: TestClient, store_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=store_settings))
    register_committed(store_settings)  # a real artifact in the store, through the service's own code
    committed = store_api.get("/v1/policies/policy:ur5x4").json()
    assert committed["artifact_available"] is True
    forged = {
        "nodes": [
            {
                "id": "policy:forged",
                "label": "Policy",
                "properties": {
                    "name": "forged",
                    "sha256": committed["sha256"],
                    "artifact_uri": f"sha256:{committed['sha256']}",
                    "success_rate": 1.0,
                    "config_hash": FORGED_HASH,
                },
            }
        ],
        "edges": [{"source": "resource:ur5", "target": "policy:ur5x4", "type": "SOLVED_BY"}],
    }
    before = count_graph(clean_graph)
    response = store_api.post("/v1/ingest", json=forged)
    assert response.status_code == 422, response.text
    assert _paths(response) == [("nodes[0].label", "service_owned"), ("edges[0].target", "service_owned")]
    assert count_graph(clean_graph) == before
    assert store_api.get("/v1/nodes/policy:forged").status_code == 404

    async def candidates() -> list[dict[str, object]]:  # what reuse (/v1/configure) considers
        client = GraphClient(store_settings)
        try:
            return await stored_policies(client)
        finally:
            await client.close()

    assert FORGED_HASH not in {row["config_hash"] for row in asyncio.run(candidates())}
    # Reads still return what the service wrote.
    node = store_api.get("/v1/nodes/policy:ur5x4").json()
    assert node["label"] == "Policy" and node["properties"]["sha256"] == committed["sha256"]


def test_every_stored_file_hash_is_service_owned() -> None:
    """A Policy names its zip, curve, episode GIF and ONNX export by sha256; a client that
    could set one could point a policy at other bytes. All of them are the service's."""
    ontology = get_ontology()
    hashes = {
        (label.name, name)
        for label in ontology.labels.values()
        for name in label.properties
        if name == "sha256" or name.endswith("_sha256")
    }
    assert {("Policy", "episode_sha256"), ("Policy", "onnx_sha256"), ("Policy", "curve_sha256")} <= hashes
    assert [h for h in sorted(hashes) if not ontology.label(h[0]).properties[h[1]].owned] == []


def test_a_forged_media_hash_is_refused(store_api: TestClient, clean_graph: neo4j.Driver) -> None:
    forged = {
        "nodes": [
            {
                "id": "policy:forged",
                "label": "Policy",
                "properties": {"name": "forged", "episode_sha256": FORGED_HASH, "onnx_sha256": FORGED_HASH},
            }
        ]
    }
    response = store_api.post("/v1/ingest", json=forged)
    assert response.status_code == 422, response.text
    assert _paths(response) == [("nodes[0].label", "service_owned")]
    assert count_graph(clean_graph) == (0, 0)


def test_a_forged_queued_job_is_refused_and_never_trained(store_api: TestClient, store_settings: Settings) -> None:
    forged = {
        "nodes": [
            {
                "id": "job:forged",
                "label": "Job",
                "properties": {
                    "name": "forged",
                    "status": "queued",
                    "kind": "noop",
                    "created_ts": 0.0,
                    "config_hash": FORGED_HASH,
                },
            }
        ]
    }
    response = store_api.post("/v1/ingest", json=forged)
    assert response.status_code == 422, response.text
    assert _paths(response) == [("nodes[0].label", "service_owned")]
    assert store_api.get("/v1/jobs/job:forged").status_code == 404
    # What the reconciler re-enqueues: queued jobs it has not enqueued recently. Empty.
    graph = SyncGraph(store_settings)
    try:
        assert graph.read_named("jobs/queued_jobs", before=time.time() + 3600) == []
    finally:
        graph.close()


def test_csv_and_spec_sheets_refuse_owned_state(store_api: TestClient, clean_graph: neo4j.Driver) -> None:
    nodes = (
        "id,label,name,config_hash,pagerank\n"
        "policy:forged,Policy,forged,,\n"
        f"configuration:c,Configuration,c,{FORGED_HASH},\n"
        "task:t,Task,t,,0.5\n"
    )
    edges = "source,target,type\npolicy:forged,configuration:c,TRAINED_WITH\n"
    files = {"nodes": ("nodes.csv", nodes.encode(), "text/csv"), "edges": ("edges.csv", edges.encode(), "text/csv")}
    response = store_api.post("/v1/ingest/csv", files=files)
    assert response.status_code == 422, response.text
    assert _paths(response) == [
        ("nodes.csv[1].label", "service_owned"),
        ("nodes.csv[2].config_hash", "service_owned"),
        ("nodes.csv[3].pagerank", "service_owned"),
        ("edges.csv[1].type", "service_owned"),
    ]
    sheet = "Model,Hash\nX1,abc\n"
    mappings = {
        "label: Policy\ncolumns: {Model: name}\n": [("mapping.label", "service_owned")],
        "label: Configuration\ncolumns: {Model: name, Hash: config_hash}\ndefaults: {community: 3}\n": [
            ("mapping.columns.Hash", "service_owned"),
            ("mapping.defaults.community", "service_owned"),
        ],
    }
    for mapping, expected in mappings.items():
        files = {
            "spec_sheet": ("sheet.csv", sheet.encode(), "text/csv"),
            "mapping": ("mapping.yaml", mapping.encode(), "application/yaml"),
        }
        response = store_api.post("/v1/ingest/csv", files=files)
        assert response.status_code == 422, response.text
        assert _paths(response) == expected
    assert count_graph(clean_graph) == (0, 0)


@pytest.mark.parametrize("dry_run", [True, False])
def test_text_never_extracts_into_owned_nodes(
    store_api: TestClient, store_settings: Settings, clean_graph: neo4j.Driver, dry_run: bool
) -> None:
    """A Job's kind ("training") and a stored policy's name are no extraction targets: the
    text can neither create a Job nor add provenance to the service's Policy."""
    register_committed(store_settings)
    policy = store_api.get("/v1/nodes/policy:ur5x4").json()
    text = f"Before training, the operator checks {policy['properties']['name']}. The UR5 picks the cover."
    body = {"documents": [{"id": "doc-1", "text": text}], "dry_run": dry_run}
    response = store_api.post("/v1/ingest/text", json=body)
    assert response.status_code == 200, response.text
    owned = {"Job", "Policy", "EmbeddingModel"}
    assert [n for n in response.json()["batch"]["nodes"] if n["label"] in owned] == []
    assert store_api.get("/v1/nodes/policy:ur5x4").json() == policy


def test_the_cli_seed_refuses_owned_state(neo4j_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Path) -> None:
    """``ikg seed FILE`` goes through the same ingest; the committed seed files hold nothing owned."""
    batch = tmp_path / "forged.yaml"
    batch.write_text(
        "nodes:\n  - {id: 'job:forged', label: Job, properties: {name: forged, status: queued}}\n", encoding="utf-8"
    )
    with pytest.raises(SeedError, match=r"nodes\[0\]\.label: Job nodes are managed by the service"):
        asyncio.run(seed_files([batch], settings=neo4j_settings))
    assert count_graph(clean_graph) == (0, 0)
    asyncio.run(seed_files(default_seed_files(), settings=neo4j_settings))
