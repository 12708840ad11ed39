"""`ikg seed` registers the committed 4-arm policy: artifact in the store, metrics, SOLVED_BY."""

from __future__ import annotations

import asyncio
import hashlib

import neo4j
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.marl_spec import MarlSpec, config_hash
from services.policies.seed import register_committed
from services.seed.loader import seed_files


def test_committed_policy_is_registered_and_served(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    first = register_committed(worker_settings)
    again = register_committed(worker_settings)
    assert first == again == [{"id": "policy:ur5x4", "tasks": 1, "resources": 1}]
    policy = jobs_api.get("/v1/policies/policy:ur5x4").json()
    assert policy["artifact_available"] and policy["n_agents"] == 4 and policy["action_mode"] == "task"
    assert policy["metrics"]["success_rate"] == 0.95 and policy["metrics"]["eval_episodes"] == 100
    records, _, _ = clean_graph.execute_query(
        "MATCH (:Policy {id: 'policy:ur5x4'})-[:TRAINED_WITH]->(c:Configuration) RETURN c.spec_json AS spec"
    )
    spec = MarlSpec.model_validate_json(records[0]["spec"])  # what it was really trained with
    assert (spec.n_agents, spec.action.mode, spec.horizon, spec.tolerance_m) == (4, "task", 75, 0.02)
    assert policy["config_hash"] == config_hash(spec)
    assert {"task:multi_robot_reaching", "resource:ur5"} <= set(policy["solved_for"])
    artifact = jobs_api.get("/v1/policies/policy:ur5x4/artifact")
    assert hashlib.sha256(artifact.content).hexdigest() == policy["sha256"]
    assert jobs_api.get("/v1/policies/policy:ur5x4/curve.png").content.startswith(b"\x89PNG")
    records, _, _ = clean_graph.execute_query("MATCH (p:Policy) RETURN count(p) AS n")
    assert records[0]["n"] == 1


def test_seeded_graph_answers_the_paper_example_by_reuse(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """What a fresh `make run` does: seed files + the committed policy, then the paper's request."""
    from services.decomposition.models import PAPER_EXAMPLE

    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    register_committed(worker_settings)
    answer = jobs_api.post("/v1/configure", json=PAPER_EXAMPLE).json()
    assert answer["reused"] is True and answer["policy_id"] == "policy:ur5x4", answer["reuse"]
    assert answer["job_id"] is None and answer["training_needed"] is False
    assert answer["marl_spec"]["action"]["mode"] == "task" and answer["marl_spec"]["horizon"] == 75
    records, _, _ = clean_graph.execute_query("MATCH (j:Job) RETURN count(j) AS n")
    assert records[0]["n"] == 0
