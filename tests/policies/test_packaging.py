"""Write-back packaging (pure): a policy's evaluation on the node, and when it solves."""

from __future__ import annotations

import json

from services.core.settings import REPO_ROOT
from services.policies.models import PolicyEvaluationOut
from services.policies.packaging import PolicyEvaluation, PolicyMetrics, configuration_properties, policy_properties
from services.policies.seed import COMMITTED, recorded_evaluation
from services.sim.config import EnvConfig

EVAL = PolicyEvaluation(
    target_distribution="contested", n_arms=2, episodes=100, seed=10_000, success_rate=0.85, collision_rate=0.02
)


def _props(evaluation: PolicyEvaluation) -> dict[str, object]:
    metrics = PolicyMetrics(evaluation=evaluation, train_success_rate=0.5, trained_steps=10, wall_time_s=1.0, seed=0)
    env = EnvConfig(n_arms=2)
    return policy_properties(
        name="p",
        env=env,
        config_hash=env.config_hash(),
        sha256="a" * 64,
        metrics=metrics,
        versions={},
        curve=[],
        curve_sha256=None,
        job_id="job:x",
        task_id="task:multi_robot_reaching",
        source="test",
    )


def test_the_node_carries_the_evaluation_the_api_returns() -> None:
    props = _props(EVAL)
    assert props["task_id"] == "task:multi_robot_reaching"
    out = PolicyEvaluationOut.from_props(props)
    assert out is not None and out.model_dump() == EVAL.to_dict()


def test_solves_only_at_or_above_both_thresholds() -> None:
    assert EVAL.meets(min_success=0.8, max_collision=0.02)
    assert not EVAL.meets(min_success=0.9, max_collision=0.02)
    assert not EVAL.meets(min_success=0.8, max_collision=0.01)


def test_configuration_action_mode_in_the_graphs_vocabulary() -> None:
    for mode, term in (("joint", "joint_velocity"), ("task", "task_space"), ("cylindrical", "cylindrical")):
        env = EnvConfig(action_mode=mode)
        assert configuration_properties(env, env.config_hash(), source="t")["action_mode"] == term


def test_committed_policies_carry_their_true_evaluation() -> None:
    """ur5x4: spread targets (its training run's final evaluation); ur5x4_contested: the
    evaluation in its policy.json (contested targets, under its safety layer)."""
    found = {}
    for committed in COMMITTED:
        meta = json.loads((committed.artifact_dir / "policy.json").read_text())
        training = json.loads(committed.training_json.read_text())
        found[committed.policy_id] = recorded_evaluation(meta, training, EnvConfig.from_dict(meta["env_config"]))
    assert found["policy:ur5x4"] == PolicyEvaluation("spread", 4, 100, 10_000, 0.95, 0.01)
    assert found["policy:ur5x4_contested"] == PolicyEvaluation("contested", 4, 100, 10_000, 0.4, 0.0)
    assert all(c.artifact_dir.is_relative_to(REPO_ROOT / "bench/results/policies") for c in COMMITTED)
