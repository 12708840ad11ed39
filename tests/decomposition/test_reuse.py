"""Reuse selection (pure): the same configuration hash, the same task, an evaluation above
both thresholds and an artifact in the store; every other policy listed with why."""

from __future__ import annotations

import asyncio

from services.core.settings import Settings
from services.decomposition.marl_spec import MarlSpec, config_hash
from services.decomposition.models import ResolvedThresholds, ReuseDecision
from services.decomposition.reuse import choose_policy
from services.decomposition.semantic import NoEmbeddings

SPEC = MarlSpec.model_validate(
    {
        "resource": "resource:ur5",
        "n_agents": 4,
        "observation": {"radius_m": 0.85},
        "action": {"dof": 6, "mode": "task", "joint_range_deg": 360.0, "max_speed_deg_s": 180.0},
        "reward": {"group": 1.0, "individual": 1.0, "penalty": 10.0},
        "targets": {"distribution": "contested"},
    }
)
TASKS = frozenset({"task:multi_robot_reaching", "task:reach_target"})
TH = ResolvedThresholds.resolve(Settings(), None)


def _row(policy_id: str, **props: object) -> dict[str, object]:
    base: dict[str, object] = {
        "id": policy_id,
        "name": policy_id,
        "config_hash": config_hash(SPEC),
        "n_agents": 4,
        "task_id": "task:multi_robot_reaching",
        "success_rate": 0.9,
        "collision_rate": 0.01,
        "sha256": "a" * 64,
    }
    return {**base, **props}


def _choose(rows: list[dict[str, object]], **kw: object) -> ReuseDecision:
    args: dict[str, object] = {"index": NoEmbeddings(), "config_id": None, "task_ids": TASKS, "thresholds": TH}
    return asyncio.run(choose_policy(rows, SPEC, **{**args, **kw}))  # type: ignore[arg-type]


def test_the_default_thresholds_are_the_settings() -> None:
    assert (TH.reuse_min_success, TH.reuse_max_collision) == (0.8, 0.02)


def test_a_policy_meeting_every_rule_is_reused_the_best_first() -> None:
    decision = _choose([_row("policy:good"), _row("policy:better", success_rate=0.97, collision_rate=0.0)])
    assert decision.policy is not None and decision.policy.id == "policy:better"
    assert (decision.success_rate, decision.collision_rate, decision.method) == (0.97, 0.0, "config_hash")
    assert [r.id for r in decision.rejected] == []


def test_every_rejected_policy_says_why() -> None:
    spread = SPEC.model_copy(update={"targets": SPEC.targets.model_copy(update={"distribution": "spread"})})
    rows = [
        _row("policy:weak", success_rate=0.41, collision_rate=0.0),
        _row("policy:reckless", collision_rate=0.05),
        _row("policy:spread", config_hash=config_hash(spread)),
        _row("policy:two_arms", n_agents=2, config_hash="f" * 64),
        _row("policy:painting", task_id="task:spray_painting"),
        _row("policy:unevaluated", success_rate=None, collision_rate=None),
    ]
    decision = _choose(rows)
    assert decision.policy is None and decision.candidates == len(rows)
    why = {r.id: " | ".join(r.reasons) for r in decision.rejected}
    assert "success_rate 0.41 < 0.8 (min_success_rate)" in why["policy:weak"]
    assert "collision_rate 0.05 > 0.02 (max_collision_rate)" in why["policy:reckless"]
    assert "config_hash differs" in why["policy:spread"]
    assert "trained for 2 arms, the task has 4" in why["policy:two_arms"]
    assert "trained for task:spray_painting" in why["policy:painting"]
    assert "no recorded evaluation" in why["policy:unevaluated"]
    assert set(why) == {str(r["id"]) for r in rows}


def test_a_policy_whose_artifact_is_not_in_the_store_is_not_reused() -> None:
    decision = _choose([_row("policy:elsewhere")], available=lambda _sha256: False)
    assert decision.policy is None
    assert decision.rejected[0].reasons == ["its artifact is not in this service's store"]


def test_request_thresholds_override_the_settings() -> None:
    lenient = TH.model_copy(update={"reuse_min_success": 0.0, "reuse_max_collision": 1.0})
    decision = _choose([_row("policy:weak", success_rate=0.0, collision_rate=0.5)], thresholds=lenient)
    assert decision.policy is not None and decision.policy.id == "policy:weak"
