"""`ikg seed` registers the committed policies with their true configuration and evaluation."""

from __future__ import annotations

import asyncio
import hashlib

import neo4j
from fastapi.testclient import TestClient

from services.cli.graph_commands import default_seed_files
from services.core.settings import Settings
from services.decomposition.marl_spec import MarlSpec
from services.policies.seed import register_committed
from services.seed.loader import seed_files
from services.sim.config import EnvConfig

PAINTING = {
    "name": "Paint a door",
    "description": "two UR5 robots spray paint a car door panel",
    "resources": [{"name": "UR5", "count": 2}],
}


def _solvers(driver: neo4j.Driver, policy_id: str) -> set[str]:
    records, _, _ = driver.execute_query("MATCH (s)-[:SOLVED_BY]->(:Policy {id: $id}) RETURN s.id AS id", id=policy_id)
    return {r["id"] for r in records}


def test_committed_policies_are_registered_with_their_true_configuration_and_evaluation(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    first = register_committed(worker_settings)
    again = register_committed(worker_settings)
    assert first == again
    assert [(r["id"], r["solves"]) for r in first] == [("policy:ur5x4", True), ("policy:ur5x4_contested", False)]

    spread = jobs_api.get("/v1/policies/policy:ur5x4").json()
    assert spread["artifact_available"] and spread["n_agents"] == 4 and spread["action_mode"] == "task"
    assert spread["evaluation"] == {
        "target_distribution": "spread",
        "n_arms": 4,
        "episodes": 100,
        "seed": 10_000,
        "success_rate": 0.95,
        "collision_rate": 0.01,
    }
    assert spread["config_hash"] == EnvConfig(target_distribution="spread").config_hash()
    records, _, _ = clean_graph.execute_query(
        "MATCH (:Policy {id: 'policy:ur5x4'})-[:TRAINED_WITH]->(c:Configuration) RETURN c.spec_json AS spec"
    )
    spec = MarlSpec.model_validate_json(records[0]["spec"])  # what it was really trained with
    assert (spec.n_agents, spec.action.mode, spec.targets.distribution) == (4, "task", "spread")
    assert {"task:multi_robot_reaching", "resource:ur5"} <= _solvers(clean_graph, "policy:ur5x4")

    contested = jobs_api.get("/v1/policies/policy:ur5x4_contested").json()
    assert contested["evaluation"]["target_distribution"] == "contested"
    assert (contested["evaluation"]["success_rate"], contested["evaluation"]["collision_rate"]) == (0.4, 0.0)
    assert contested["config_hash"] != spread["config_hash"]
    assert _solvers(clean_graph, "policy:ur5x4_contested") == set()  # below min_success_rate: stored, not solving
    assert contested["configurations"]  # TRAINED_WITH is kept

    artifact = jobs_api.get("/v1/policies/policy:ur5x4/artifact")
    assert hashlib.sha256(artifact.content).hexdigest() == spread["sha256"]
    assert jobs_api.get("/v1/policies/policy:ur5x4/curve.png").content.startswith(b"\x89PNG")
    records, _, _ = clean_graph.execute_query("MATCH (p:Policy) RETURN count(p) AS n")
    assert records[0]["n"] == 2


def test_the_paper_example_is_not_answered_by_a_policy_below_the_thresholds(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    """What a fresh `make run` does: seed files + the committed policies, then the paper's
    request (contested targets). No committed policy meets both thresholds on it, so the
    answer says training is needed and why each policy was rejected."""
    from services.decomposition.models import PAPER_EXAMPLE

    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    register_committed(worker_settings)
    response = jobs_api.post("/v1/configure", json=PAPER_EXAMPLE)
    answer = response.json()
    assert response.status_code == 200, response.text
    assert answer["reused"] is False and answer["policy_id"] is None and answer["training_needed"] is True
    assert answer["marl_spec"]["targets"]["distribution"] == "contested"
    why = {r["id"]: r["reasons"] for r in answer["reuse"]["rejected"]}
    assert set(why) == {"policy:ur5x4", "policy:ur5x4_contested"}, answer["reuse"]
    assert any("config_hash differs" in reason for reason in why["policy:ur5x4"])
    assert any("0.4 < 0.8" in reason for reason in why["policy:ur5x4_contested"])
    records, _, _ = clean_graph.execute_query("MATCH (j:Job) RETURN count(j) AS n")
    assert records[0]["n"] == 0


def test_a_two_arm_painting_task_does_not_reuse_the_four_arm_reaching_policy(
    jobs_api: TestClient, worker_settings: Settings, clean_graph: neo4j.Driver
) -> None:
    asyncio.run(seed_files(default_seed_files(), settings=worker_settings))
    register_committed(worker_settings)
    answer = jobs_api.post("/v1/configure", json={**PAINTING, "min_success_rate": 0.0, "max_collision_rate": 1.0})
    body = answer.json()
    assert answer.status_code == 200 and body["reused"] is False, body
    why = {r["id"]: " | ".join(r["reasons"]) for r in body["reuse"]["rejected"]}
    assert "trained for 4 arms, the task has 2" in why["policy:ur5x4"]
