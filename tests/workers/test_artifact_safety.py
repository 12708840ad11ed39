"""Artifacts are code: a Policy with a forged ``artifact_uri`` is never loaded.

Ingest refuses Policy nodes outright (the service owns the label); the node is then
planted straight into Neo4j, as someone with database access could. The forged artifact
is a real pickle that would create a marker file if anything unpickled it; the test
shows that neither the API nor the reuse lookup nor the loader ever does, whatever the
planted node claims.
"""

from __future__ import annotations

import asyncio
import hashlib
import io
import pickle
import zipfile
from functools import partial
from pathlib import Path

import neo4j
import pytest
from fastapi.testclient import TestClient

from services.core.settings import Settings
from services.decomposition import marl_spec
from services.decomposition.models import ResolvedThresholds, ReuseDecision
from services.decomposition.reuse import choose_policy, stored_policies
from services.decomposition.semantic import NoEmbeddings
from services.graph.client import GraphClient
from services.policies.loader import load_model
from services.policies.service import artifact_available
from services.policies.store import ArtifactCorrupt, ArtifactMissing, ArtifactStore
from tests.decomposition.test_reuse import SPEC


class _Boom:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[object, tuple[str, str]]:
        # Unpickling calls open(marker, "w"): the marker file appears if anything loads it.
        return (open, (str(self.marker), "w"))


def _evil_zip(path: Path, marker: Path) -> str:
    with zipfile.ZipFile(path, "w") as zf:
        zf.writestr("data", pickle.dumps(_Boom(marker)))
        zf.writestr("policy.pth", pickle.dumps(_Boom(marker)))
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_the_forged_pickle_runs_code_when_loaded(tmp_path: Path) -> None:
    """The payload is live, so the test below would fail if anything unpickled it."""
    marker = tmp_path / "pwned"
    with pickle.Unpickler(io.BytesIO(pickle.dumps(_Boom(marker)))).load():  # the only load, on purpose
        pass
    assert marker.exists()


def test_forged_artifact_uri_is_never_loaded(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver, tmp_path: Path
) -> None:
    marker = tmp_path / "pwned"
    evil = tmp_path / "evil.zip"
    digest = _evil_zip(evil, marker)
    config_hash = marl_spec.config_hash(SPEC)
    batch = {
        "nodes": [
            {
                "id": "policy:forged",
                "label": "Policy",
                "properties": {
                    "name": "forged",
                    "artifact_uri": str(evil),
                    "sha256": digest,
                    "success_rate": 1.0,
                    "collision_rate": 0.0,
                    "n_agents": SPEC.n_agents,
                    "config_hash": config_hash,
                },
            },
            {
                "id": "policy:forged-path",
                "label": "Policy",
                "properties": {"name": "forged", "artifact_uri": f"file://{evil}", "sha256": "../../" + str(evil)},
            },
        ]
    }
    refused = jobs_api.post("/v1/ingest", json=batch)
    assert refused.status_code == 422, refused.text
    assert [v["path"] for v in refused.json()["violations"]] == ["nodes[0].label", "nodes[1].label"]
    for node in batch["nodes"]:
        clean_graph.execute_query(
            "CREATE (p:IkgNode:Policy {id: $id}) SET p += $props", id=node["id"], props=node["properties"]
        )

    for policy_id in ("policy:forged", "policy:forged-path"):
        assert jobs_api.get(f"/v1/policies/{policy_id}").json()["artifact_available"] is False
        assert jobs_api.get(f"/v1/policies/{policy_id}/artifact").status_code == 404
        assert jobs_api.get(f"/v1/policies/{policy_id}/curve.png").status_code == 404

    store = ArtifactStore(worker_settings.artifact_store_dir)

    async def reuse() -> ReuseDecision:  # what /v1/configure decides, on the planted nodes
        client = GraphClient(worker_settings)
        try:
            return await choose_policy(
                await stored_policies(client),
                SPEC,
                index=NoEmbeddings(),
                config_id=None,
                task_ids=set(),
                thresholds=ResolvedThresholds.resolve(worker_settings, None),
                available=partial(artifact_available, store),
            )
        finally:
            await client.close()

    decision = asyncio.run(reuse())
    assert decision.policy is None, "a policy whose artifact is not in the store is never reused"
    why = {r.id: r.reasons for r in decision.rejected}
    assert why["policy:forged"] == ["its artifact is not in this service's store"], why
    with pytest.raises(ArtifactMissing):
        load_model(store, digest)
    # Even a file planted in the store under someone else's digest fails the hash check unread by SB3.
    store.root.mkdir(parents=True, exist_ok=True)
    planted = "0" * 64
    store.path_for(planted, "zip").write_bytes(evil.read_bytes())
    with pytest.raises(ArtifactCorrupt):
        load_model(store, planted)
    assert jobs_api.get("/v1/policies/policy:forged/artifact").status_code == 404
    assert not marker.exists(), "the forged pickle was deserialised"
