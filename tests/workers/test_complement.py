"""Eq. 13 complement: V = concat(embedding || mean of first-order neighbours), fusion keeps
the better performer. Runs on the real graph with a real (small) embedding model."""

from __future__ import annotations

import asyncio

import neo4j
import numpy as np
from fastapi.testclient import TestClient

from services import embedding
from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.graph.client import GraphClient
from services.graph.sync_client import SyncGraph
from services.policies.complement import complement, representative
from services.policies.seed import register_committed
from services.seed.loader import seed_files

OLD = {
    "nodes": [
        {
            "id": "configuration:old4",
            "label": "Configuration",
            "properties": {"name": "4 UR5 reaching, earlier run", "n_agents": 4, "horizon": 75, "tolerance_m": 0.02},
        },
    ],
    "edges": [
        {"source": "task:multi_robot_reaching", "target": "configuration:old4", "type": "HAS_CONFIGURATION"},
        {"source": "configuration:old4", "target": "resource:ur5", "type": "USES_RESOURCE"},
    ],
}
OLD_POLICY = {"name": "earlier 4-arm policy", "success_rate": 0.5, "collision_rate": 0.1, "n_agents": 4}


def register_old_policy(settings: Settings) -> None:
    """The earlier policy through the service's own statement (ingest refuses Policy nodes)."""
    graph = SyncGraph(settings)
    try:
        graph.write_named(
            "policies/register_policy",
            policy_id="policy:old4",
            policy=OLD_POLICY,
            solves=False,
            configuration_id="configuration:old4",
            configuration={},
            task_id=None,
            resource_ids=[],
        )
    finally:
        graph.close()


def test_representative_concatenates_node_and_neighbour_mean() -> None:
    own = np.array([1.0, 0.0])
    out = representative(own, [np.array([0.0, 2.0]), np.array([2.0, 0.0])])
    assert out.tolist() == [1.0, 0.0, 1.0, 1.0]
    assert representative(own, []).tolist() == [1.0, 0.0, 0.0, 0.0]


def test_similar_configurations_are_fused_into_the_better_policy(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    jobs_api.post("/v1/ingest", json=OLD).raise_for_status()
    register_old_policy(worker_settings)
    register_committed(worker_settings)
    committed_config = jobs_api.get("/v1/policies/policy:ur5x4").json()["configurations"][0]

    async def run(threshold: float) -> dict:
        client = GraphClient(worker_settings)
        try:
            settings = worker_settings.model_copy(update={"fusion_similarity_threshold": threshold})
            if threshold > 1:  # first call: train a small embedding model on the seeded graph
                await embedding.train_model(client, settings, config=embedding.EmbeddingConfig(seed=0, epochs=30))
            report = await complement(
                client, settings, configuration_id=committed_config, new_node_ids=["policy:ur5x4", committed_config]
            )
            return report.to_dict()
        finally:
            await client.close()

    none = asyncio.run(run(1.01))  # nothing reaches a cosine above 1
    assert none["compared"] >= 1 and none["fused"] == [] and none["skipped"] is None
    fused = asyncio.run(run(-1.0))  # everything is similar enough: fuse
    kept_for = {f["fused"]: f["kept"] for f in fused["fused"]}
    assert kept_for["policy:old4"] == "policy:ur5x4", fused
    assert jobs_api.get("/v1/policies/policy:old4").json()["fused_into"] == "policy:ur5x4"
    records, _, _ = clean_graph.execute_query(
        "MATCH (:Configuration {id: 'configuration:old4'})-[s:SIMILAR_TO {fused: true}]->(c) RETURN c.id AS c"
    )
    assert [r["c"] for r in records] == [committed_config]
    from services.decomposition.models import PAPER_EXAMPLE

    answer = jobs_api.post("/v1/configure", json={**PAPER_EXAMPLE, "min_success_rate": 0.0}).json()
    rejected = {r["id"] for r in answer["reuse"]["rejected"]}
    assert "policy:ur5x4" in rejected and "policy:old4" not in rejected  # the fused-away one is no candidate
